#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "film/accumulator.h"

namespace glint {

// A progressive render's state on disk: the accumulated sums, the number of passes, and a
// fingerprint of everything the image depends on (scene, settings, seed), so that a checkpoint
// is only ever resumed by the render that wrote it. Written to a temporary file and renamed, so
// a render killed while saving keeps the previous checkpoint.
void save_checkpoint(const std::string& path, const Accumulator& film, uint64_t fingerprint);

// Throws InputError naming the file when it is missing, damaged (checksum, size, any header
// field that does not match the job), or made by another render.
Accumulator load_checkpoint(const std::string& path, uint64_t fingerprint, int width, int height);

// The file's bytes, and back: what save_checkpoint writes and load_checkpoint reads. `name`
// (the file) is for the messages; width and height are the job's, at least 1 each.
std::string checkpoint_bytes(const Accumulator& film, uint64_t fingerprint);
Accumulator parse_checkpoint(std::string_view bytes, const std::string& name, uint64_t fingerprint,
                             int width, int height);

}  // namespace glint
