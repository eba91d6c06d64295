#pragma once

#include <stdexcept>
#include <string>

namespace glint {

// Bad input: a file (or command-line value) that cannot be used. The message names the file and
// the place in it (line, JSON pointer or glTF path). The CLI reports it and exits with status 2.
class InputError : public std::runtime_error {
  public:
    InputError(const std::string& file, const std::string& place, const std::string& what)
        : std::runtime_error(format(file, place, what)) {}

  private:
    static std::string format(const std::string& file, const std::string& place,
                              const std::string& what) {
        std::string out = file;
        if (!place.empty()) out += (out.empty() ? "" : ":") + place;
        return out.empty() ? what : out + ": " + what;
    }
};

}  // namespace glint
