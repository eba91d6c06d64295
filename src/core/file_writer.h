#pragma once

#include <string>
#include <string_view>

namespace glint {

// Checks, before any long work, that `path` can be written: its folder exists and is a folder,
// and the path itself, if present, is a regular file (symbolic links followed) — a device such
// as /dev/full, a FIFO or a folder in its place is refused. Throws InputError naming the path.
void check_writable(const std::string& path);

// The rule for every output glint writes: missing folders on the way are created (a file in
// the way of one is an InputError), then check_writable.
void prepare_output(const std::string& path);

// Writes `bytes` to `path` through a temporary file beside it, renamed into place once every
// write, flush and close has succeeded: a reader never sees half a file, and a full disk is an
// InputError naming the path ("no space left on device"), never a success. A symbolic link to a
// regular file keeps the link and replaces its target.
void write_file(const std::string& path, std::string_view bytes);

}  // namespace glint
