#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "film/share_set.h"

namespace glint {

// Takes the next chunk off `pending`: guided (what is left over twice the workers, at least one
// share, at most max_chunk), so that the first chunks are large, the last ones small, and fast
// workers take more.
ShareSet take_chunk(ShareSet& pending, int workers, uint32_t max_chunk);

// A chunk on the wire: its ranges' count, then the ranges.
std::string ranges_bytes(const ShareSet& chunk);
// The ranges at the start of `bytes`, which is left at what follows; throws std::runtime_error
// for anything but well-formed ranges (a message between glint's own ranks).
ShareSet read_ranges(std::string_view& bytes);

}  // namespace glint
