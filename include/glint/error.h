#pragma once

#include <stdexcept>
#include <string>

#include "glint/export.h"

namespace glint::api {

// Everything the API refuses (a file it cannot read, an option it does not know, a value out
// of range) is an Error whose message names the file or option and the place, as the command
// line's messages do.
class GLINT_API Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace glint::api
