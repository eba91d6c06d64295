#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "support/test_support.h"

// Running the glint binary from the tests: its exit status and everything it printed.
namespace glint::test {

struct CliResult {
    int status;          // the exit status; -1 when a signal ended it
    std::string output;  // stdout and stderr together
};

inline std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// `prefix` runs in the same shell before glint (a ulimit, say).
inline CliResult run_glint(const std::string& args, const std::string& prefix = "") {
    const std::string command =
        (prefix.empty() ? "" : prefix + "; ") + quote(GLINT_EXE) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string output;
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline std::string cornell_obj() {
    return (shared_dir() / "scenes/cornell-box/cornell-box.obj").string();
}
inline constexpr const char* kCornellCamera =
    " --eye 278,273,-800 --look-at 278,273,0 --up 0,1,0 --fov 39.3077";

inline std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace glint::test
