#pragma once

#include <string>

#include "glint/export.h"

namespace glint::api {

// glint's version, "major.minor.patch", of the library the program runs with.
GLINT_API std::string version();

}  // namespace glint::api
