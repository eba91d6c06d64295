#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glint {

// Which shares of a job (passes, lanes or bands: film/partial_film.h) a film holds, as sorted,
// disjoint, non-adjacent half-open ranges [first, last).
class ShareSet {
  public:
    struct Range {
        uint32_t first, last;
        bool operator==(const Range&) const = default;
    };

    ShareSet() = default;
    static ShareSet all(uint32_t count) { return range(0, count); }
    static ShareSet range(uint32_t first, uint32_t last);
    // Shares first + part, first + part + parts, … below last: part K of N, interleaved so that
    // every part has shares from the start and the end (the same cost when cost drifts).
    static ShareSet interleaved(uint32_t first, uint32_t last, uint32_t part, uint32_t parts);
    // Rebuilt from ranges read from a file: false unless sorted, disjoint and non-empty.
    static bool from_ranges(const std::vector<Range>& ranges, ShareSet& out);

    void insert(uint32_t share) { insert(ShareSet::range(share, share + 1)); }
    void insert(const ShareSet& other);
    bool contains(uint32_t share) const;
    bool intersects(const ShareSet& other) const;
    ShareSet minus(const ShareSet& other) const;
    ShareSet first(uint64_t count) const;  // the first `count` shares (all if fewer)
    uint64_t count() const;
    bool empty() const { return ranges_.empty(); }
    uint32_t end() const { return ranges_.empty() ? 0 : ranges_.back().last; }  // past the last
    const std::vector<Range>& ranges() const { return ranges_; }
    std::vector<uint32_t> shares() const;  // in order
    // "0, 2, 4..9": for messages, at most `limit` ranges.
    std::string describe(size_t limit = 8) const;
    bool operator==(const ShareSet&) const = default;

  private:
    std::vector<Range> ranges_;
};

}  // namespace glint
