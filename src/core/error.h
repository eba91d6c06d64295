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
    // One line, and a readable one: a value echoed from a hostile file (a 5 MB string) is cut.
    static std::string format(const std::string& file, const std::string& place,
                              const std::string& what) {
        constexpr size_t kLongest = 600;
        std::string out = file;
        if (!place.empty()) out += (out.empty() ? "" : ":") + place;
        out = out.empty() ? what : out + ": " + what;
        for (char& c : out)
            if (c == '\n' || c == '\r') c = ' ';
        if (out.size() > kLongest)
            out = out.substr(0, kLongest) + "… (" + std::to_string(out.size() - kLongest) +
                  " more characters)";
        return out;
    }
};

}  // namespace glint
