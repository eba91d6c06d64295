#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#include "core/error.h"

namespace glint {

// Throws InputError unless `path` names a regular file (symbolic links followed). Everything
// glint reads is checked before it is opened: a FIFO would block the open, /dev/zero or
// /dev/urandom would never end, a directory is not data.
inline void require_regular_file(const std::string& path) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) throw InputError(path, "", "no such file");
    if (std::filesystem::is_directory(status))
        throw InputError(path, "", "is a directory, not a file");
    if (!std::filesystem::is_regular_file(status))
        throw InputError(path, "", "is not a regular file (a FIFO, device or socket)");
}

}  // namespace glint
