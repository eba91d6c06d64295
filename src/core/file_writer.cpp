#include "core/file_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace glint {

namespace fs = std::filesystem;

namespace {

// The file the bytes end up in: the target of a symbolic link, else the path itself.
fs::path destination(const std::string& path) {
    std::error_code error;
    if (fs::is_symlink(fs::symlink_status(path, error))) {
        fs::path target = fs::canonical(path, error);
        if (!error) return target;
    }
    return path;
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
    throw InputError(path, "", what + ": " + std::strerror(error));
}

}  // namespace

void check_writable(const std::string& path) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (fs::exists(status) && !fs::is_regular_file(status))
        throw InputError(path, "",
                         fs::is_directory(status)
                             ? "is a folder, not a file to write"
                             : "exists and is not a regular file (a device, FIFO or socket)");
    const fs::path folder = destination(path).parent_path();
    if (!folder.empty() && !fs::is_directory(folder, error))
        throw InputError(path, "", "the folder '" + folder.string() + "' does not exist");
}

void prepare_output(const std::string& path) {
    const fs::path folder = fs::path(path).parent_path();
    if (!folder.empty()) {
        std::error_code error;
        fs::create_directories(folder, error);
        if (error || !fs::is_directory(folder))
            throw InputError(path, "",
                             "cannot create the folder '" + folder.string() + "': " +
                                 (error ? error.message() : "a file of that name is in the way"));
    }
    check_writable(path);
}

void write_file(const std::string& path, std::string_view bytes) {
    check_writable(path);
    const fs::path target = destination(path);
    const std::string temporary = target.string() + ".tmp-" + std::to_string(long(::getpid()));
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail(path, "cannot create a file beside it", errno);
    size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int error = n < 0 ? errno : ENOSPC;
            ::close(fd);
            ::unlink(temporary.c_str());
            fail(path, "cannot write", error);
        }
        written += size_t(n);
    }
    if (::fsync(fd) != 0 && errno != EINVAL) {
        const int error = errno;
        ::close(fd);
        ::unlink(temporary.c_str());
        fail(path, "cannot flush", error);
    }
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temporary.c_str());
        fail(path, "cannot close", error);
    }
    if (::rename(temporary.c_str(), target.c_str()) != 0) {
        const int error = errno;
        ::unlink(temporary.c_str());
        fail(path, "cannot move the finished file into place", error);
    }
}

}  // namespace glint
