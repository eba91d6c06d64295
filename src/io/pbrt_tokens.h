#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace glint {

// pbrt-v4's scene description split into tokens: directive names, quoted strings, numbers and
// the brackets of parameter lists (comments dropped), each with its line for error messages.
struct PbrtToken {
    enum class Kind { kWord, kString, kNumber, kOpen, kClose };
    Kind kind;
    std::string text;  // a string's contents without the quotes
    double number = 0.0;
    int line = 0;
};

// Throws InputError naming `source` and the line on an unterminated string or a number out of
// range.
std::vector<PbrtToken> tokenize_pbrt(const std::string& text, const std::string& source);

// One parameter of a directive, "type name" [ values ]: its numbers, strings or booleans.
struct PbrtParameter {
    std::string type, name;
    std::vector<double> numbers;
    std::vector<std::string> strings;
    std::vector<bool> bools;
    int line = 0;
    mutable bool used = false;
};

// A directive's parameter list, with typed lookups that mark what they read, so that the rest
// can be warned about by name.
class PbrtParameters {
  public:
    std::vector<PbrtParameter> list;

    const PbrtParameter* find(const std::string& name) const;
    double number(const std::string& name, double fallback) const;
    // Three numbers ("rgb" or "point3", …); `fallback` when absent.
    bool triple(const std::string& name, double out[3]) const;
    std::string string(const std::string& name, const std::string& fallback) const;
    bool boolean(const std::string& name, bool fallback) const;
    // "type name" of every parameter no lookup read.
    std::vector<std::string> unused() const;
};

// Reads the parameters after a directive, from tokens[pos] on; pos ends at the next directive.
PbrtParameters read_pbrt_parameters(const std::vector<PbrtToken>& tokens, size_t& pos,
                                    const std::string& source);

}  // namespace glint
