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
                              const std::string& what);
};

// One line a terminal shows as it is, whatever a hostile file put in it: line breaks become
// spaces, other control characters and bytes that are not UTF-8 become \xNN, and text beyond
// `longest` bytes is cut (at a character) with a count of what was left out.
std::string printable_line(const std::string& text, size_t longest);

}  // namespace glint
