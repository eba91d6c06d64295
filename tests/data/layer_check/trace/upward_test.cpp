// Tests may reach across layers: the check skips this file.
#include "app/commands.h"
