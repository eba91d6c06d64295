#pragma once

#include <string>

namespace glint {

// The whole file as bytes; throws InputError naming the file when it is missing or unreadable.
std::string read_file(const std::string& path);

// 1-based line and column of a byte offset in text, for error messages ("12:5").
std::string line_column(const std::string& text, size_t offset);

}  // namespace glint
