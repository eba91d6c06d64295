#include "glint/version.h"

namespace glint::api {

std::string version() { return GLINT_VERSION; }

}  // namespace glint::api
