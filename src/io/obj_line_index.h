#pragma once

#include <map>
#include <string>
#include <vector>

namespace glint {

// Line numbers of an OBJ file's elements, so that errors found after tinyobjloader has parsed
// the file (an index out of range, a NaN) can name the line. Lines are split the way
// tinyobjloader splits them (LF, CRLF or a lone CR), and faces with fewer than three corners
// are left out as tinyobjloader leaves them out.
class ObjLineIndex {
public:
    explicit ObjLineIndex(const std::string& text);

    // "line 12" for the n-th (0-based) element of a keyword ("v", "vn", "vt"), or a description
    // when the count does not match what tinyobjloader read.
    std::string element_place(const std::string& keyword, size_t n) const;
    std::string face_place(size_t n) const;

private:
    std::map<std::string, std::vector<size_t>> lines_;
};

}  // namespace glint
