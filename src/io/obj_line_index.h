#pragma once

#include <map>
#include <string>
#include <vector>

namespace glint {

// A pass over an OBJ file beside tinyobjloader's, for what tinyobjloader lets through: it
// rejects numbers that do not parse or are not finite (tinyobjloader reads them as 0), too few
// coordinates, and faces with fewer than three corners (tinyobjloader drops them), naming the
// line; and it remembers each element's line so that later errors (an index out of range) can
// name it too. Lines are split as tinyobjloader splits them: LF, CRLF or a lone CR.
class ObjLineIndex {
  public:
    // Throws InputError naming `source` and the line.
    ObjLineIndex(const std::string& text, const std::string& source);

    // "line 12" for the n-th (0-based) element of a keyword ("v", "vn", "vt"), or a description
    // when the count does not match what tinyobjloader read.
    std::string element_place(const std::string& keyword, size_t n) const;
    std::string face_place(size_t n) const;

  private:
    std::map<std::string, std::vector<size_t>> lines_;
};

}  // namespace glint
