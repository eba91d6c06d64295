#include "farm/chunking.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace glint {

ShareSet take_chunk(ShareSet& pending, int workers, uint32_t max_chunk, uint32_t min_chunk) {
    const uint64_t left = pending.count();
    const uint64_t most = std::max(max_chunk, 1u);
    const uint64_t size =
        std::clamp<uint64_t>(left / uint64_t(2 * std::max(workers, 1)),
                             std::min<uint64_t>(std::max(min_chunk, 1u), most), most);
    ShareSet chunk = pending.first(size);
    pending = pending.minus(chunk);
    return chunk;
}

void ChunkCosts::learn(double share_seconds, double collect_seconds) {
    // The first chunk sets them; later ones move them halfway (ranks and films vary).
    share_ = share_ > 0.0 ? 0.5 * (share_ + share_seconds) : share_seconds;
    collect_ = collect_ > 0.0 ? 0.5 * (collect_ + collect_seconds) : collect_seconds;
}

uint32_t ChunkCosts::min_chunk(int workers, uint64_t shares) const {
    if (!(share_ > 0.0)) return 1;
    const double fair = std::max(1.0, std::floor(double(shares) / double(std::max(workers, 1))));
    const double least = std::ceil(2.0 * double(workers) * collect_ / share_);
    return uint32_t(std::clamp(least, 1.0, fair));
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
