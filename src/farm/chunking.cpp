#include "farm/chunking.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace glint {

ShareSet take_chunk(ShareSet& pending, int workers, uint32_t max_chunk) {
    const uint64_t left = pending.count();
    const uint64_t size =
        std::clamp<uint64_t>(left / uint64_t(2 * std::max(workers, 1)), 1, std::max(max_chunk, 1u));
    ShareSet chunk = pending.first(size);
    pending = pending.minus(chunk);
    return chunk;
}

std::string ranges_bytes(const ShareSet& chunk) {
    std::string out;
    const uint32_t n = uint32_t(chunk.ranges().size());
    out.append(reinterpret_cast<const char*>(&n), 4);
    for (ShareSet::Range r : chunk.ranges()) {
        out.append(reinterpret_cast<const char*>(&r.first), 4);
        out.append(reinterpret_cast<const char*>(&r.last), 4);
    }
    return out;
}

ShareSet read_ranges(std::string_view& bytes) {
    uint32_t n = 0;
    if (bytes.size() < 4) throw std::runtime_error("farm: a short message");
    std::memcpy(&n, bytes.data(), 4);
    if ((bytes.size() - 4) / 8 < n) throw std::runtime_error("farm: a short message");
    std::vector<ShareSet::Range> ranges(n);
    if (n > 0) std::memcpy(ranges.data(), bytes.data() + 4, size_t(n) * 8);
    bytes.remove_prefix(4 + size_t(n) * 8);
    ShareSet out;
    if (!ShareSet::from_ranges(ranges, out)) throw std::runtime_error("farm: bad share ranges");
    return out;
}

}  // namespace glint
