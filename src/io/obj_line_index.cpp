#include "io/obj_line_index.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace glint {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

// The keyword of an OBJ line ("v", "vn", "f", ...), or "" for blank and comment lines.
std::string keyword_of(const std::string& line) {
    size_t i = 0;
    while (i < line.size() && is_space(line[i])) ++i;
    size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    return line.substr(start, i - start);
}

std::vector<std::string> arguments_of(const std::string& line) {
    std::istringstream words(line);
    std::string word;
    std::vector<std::string> out;
    words >> word;  // the keyword
    while (words >> word) out.push_back(word);
    return out;
}

void check_numbers(const std::vector<std::string>& args, size_t minimum, const std::string& keyword,
                   const std::string& source, size_t line) {
    if (args.size() < minimum)
        throw InputError(source, std::to_string(line),
                         "'" + keyword + "' needs " + std::to_string(minimum) + " numbers");
    for (const std::string& arg : args) {
        char* end = nullptr;
        double value = std::strtod(arg.c_str(), &end);
        if (end != arg.c_str() + arg.size())
            throw InputError(source, std::to_string(line), "'" + arg + "' is not a number");
        if (!std::isfinite(value) || std::fabs(value) > 3.4e38)
            throw InputError(source, std::to_string(line),
                             "'" + keyword + "' has a number that is not finite");
    }
}

}  // namespace

ObjLineIndex::ObjLineIndex(const std::string& text, const std::string& source) {
    size_t line_number = 1;
    size_t start = 0;
    for (size_t i = 0; i <= text.size(); ++i) {
        bool end = i == text.size() || text[i] == '\n' || text[i] == '\r';
        if (!end) continue;
        std::string line = text.substr(start, i - start);
        std::string keyword = keyword_of(line);
        if (keyword == "v" || keyword == "vn" || keyword == "vt") {
            check_numbers(arguments_of(line), keyword == "vt" ? 1 : 3, keyword, source,
                          line_number);
            lines_[keyword].push_back(line_number);
        } else if (keyword == "f") {
            if (arguments_of(line).size() < 3)
                throw InputError(source, std::to_string(line_number),
                                 "a face needs at least 3 corners");
            lines_[keyword].push_back(line_number);
        }
        if (i < text.size() && text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
        start = i + 1;
        ++line_number;
    }
}

std::string ObjLineIndex::element_place(const std::string& keyword, size_t n) const {
    auto it = lines_.find(keyword);
    if (it != lines_.end() && n < it->second.size()) return std::to_string(it->second[n]);
    return "'" + keyword + "' element " + std::to_string(n + 1);
}

std::string ObjLineIndex::face_place(size_t n) const { return element_place("f", n); }

}  // namespace glint
