#include "io/obj_line_index.h"

#include <sstream>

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

size_t corner_count(const std::string& line) {
    std::istringstream words(line);
    std::string word;
    size_t count = 0;
    words >> word;  // the keyword
    while (words >> word) ++count;
    return count;
}

}  // namespace

ObjLineIndex::ObjLineIndex(const std::string& text) {
    size_t line_number = 1;
    size_t start = 0;
    for (size_t i = 0; i <= text.size(); ++i) {
        bool end = i == text.size() || text[i] == '\n' || text[i] == '\r';
        if (!end) continue;
        std::string line = text.substr(start, i - start);
        std::string keyword = keyword_of(line);
        if (keyword == "v" || keyword == "vn" || keyword == "vt" ||
            (keyword == "f" && corner_count(line) >= 3))
            lines_[keyword].push_back(line_number);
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
