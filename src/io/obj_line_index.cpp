#include "io/obj_line_index.h"

#include <cerrno>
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

// Face corners "v", "v/vt", "v//vn" or "v/vt/vn" are checked against the elements defined:
// negative indices count back from the last one so far, positive ones from the file's first
// (they may point ahead, so the largest of each kind is checked at the end). tinyobjloader reads
// an index into an int and would wrap 4294967299 round to 3.
const char* const kElementKinds[3] = {"vertex", "texture coordinate", "normal"};

struct LargestIndex {
    long long index = 0;
    size_t line = 0;
};

// The message of the loader's own check after parsing (obj_loader.cpp), which stays as a guard
// for the indices tinyobjloader resolves.
void out_of_range(const std::string& source, size_t line, int kind, const std::string& token,
                  size_t count, bool counting_back) {
    throw InputError(source, std::to_string(line),
                     std::string(kElementKinds[kind]) + " index " + token + " is out of range (" +
                         (counting_back ? std::to_string(count) + " before this line"
                                        : "the file has " + std::to_string(count)) +
                         ")");
}

void check_corners(const std::vector<std::string>& corners, const size_t defined[3],
                   LargestIndex largest[3], const std::string& source, size_t line) {
    for (const std::string& corner : corners) {
        size_t start = 0;
        for (int kind = 0; kind < 3 && start <= corner.size(); ++kind) {
            const size_t slash = corner.find('/', start);
            const std::string token = corner.substr(
                start, slash == std::string::npos ? std::string::npos : slash - start);
            start = slash == std::string::npos ? corner.size() + 1 : slash + 1;
            if (token.empty() && kind > 0) continue;  // "v//vn": no texture coordinate
            char* end = nullptr;
            errno = 0;
            const long long index = std::strtoll(token.c_str(), &end, 10);
            if (token.empty() || end != token.c_str() + token.size())
                throw InputError(
                    source, std::to_string(line),
                    std::string(kElementKinds[kind]) + " index '" + token + "' is not a number");
            if (errno != 0 || index == 0 || (index < 0 && -index > (long long)defined[kind]))
                out_of_range(source, line, kind, token, defined[kind], index < 0);
            if (index > largest[kind].index) largest[kind] = {index, line};
        }
    }
}

}  // namespace

ObjLineIndex::ObjLineIndex(const std::string& text, const std::string& source) {
    LargestIndex largest[3];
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
            std::vector<std::string> corners = arguments_of(line);
            if (corners.size() < 3)
                throw InputError(source, std::to_string(line_number),
                                 "a face needs at least 3 corners");
            const size_t defined[3] = {lines_["v"].size(), lines_["vt"].size(),
                                       lines_["vn"].size()};
            check_corners(corners, defined, largest, source, line_number);
            lines_[keyword].push_back(line_number);
        }
        if (i < text.size() && text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
        start = i + 1;
        ++line_number;
    }
    const size_t total[3] = {lines_["v"].size(), lines_["vt"].size(), lines_["vn"].size()};
    for (int kind = 0; kind < 3; ++kind)
        if (largest[kind].index > (long long)total[kind])
            out_of_range(source, largest[kind].line, kind, std::to_string(largest[kind].index),
                         total[kind], false);
}

std::string ObjLineIndex::element_place(const std::string& keyword, size_t n) const {
    auto it = lines_.find(keyword);
    if (it != lines_.end() && n < it->second.size()) return std::to_string(it->second[n]);
    return "'" + keyword + "' element " + std::to_string(n + 1);
}

std::string ObjLineIndex::face_place(size_t n) const { return element_place("f", n); }

}  // namespace glint
