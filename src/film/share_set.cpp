#include "film/share_set.h"

#include <algorithm>

namespace glint {

ShareSet ShareSet::range(uint32_t first, uint32_t last) {
    ShareSet s;
    if (first < last) s.ranges_.push_back({first, last});
    return s;
}

ShareSet ShareSet::interleaved(uint32_t first, uint32_t last, uint32_t part, uint32_t parts) {
    ShareSet s;
    if (parts == 1) return range(first, last);
    for (uint64_t share = uint64_t(first) + part; share < last; share += parts)
        s.ranges_.push_back({uint32_t(share), uint32_t(share + 1)});
    return s;
}

bool ShareSet::from_ranges(const std::vector<Range>& ranges, ShareSet& out) {
    for (size_t i = 0; i < ranges.size(); ++i) {
        if (ranges[i].first >= ranges[i].last) return false;
        if (i > 0 && ranges[i].first <= ranges[i - 1].last) return false;
    }
    out.ranges_ = ranges;
    return true;
}

void ShareSet::insert(const ShareSet& other) {
    std::vector<Range> all = ranges_;
    all.insert(all.end(), other.ranges_.begin(), other.ranges_.end());
    std::sort(all.begin(), all.end(), [](Range a, Range b) { return a.first < b.first; });
    ranges_.clear();
    for (Range r : all) {
        if (!ranges_.empty() && r.first <= ranges_.back().last)
            ranges_.back().last = std::max(ranges_.back().last, r.last);
        else
            ranges_.push_back(r);
    }
}

bool ShareSet::contains(uint32_t share) const {
    auto it = std::upper_bound(ranges_.begin(), ranges_.end(), share,
                               [](uint32_t s, Range r) { return s < r.last; });
    return it != ranges_.end() && it->first <= share;
}

bool ShareSet::intersects(const ShareSet& other) const {
    size_t i = 0, j = 0;
    while (i < ranges_.size() && j < other.ranges_.size()) {
        const Range a = ranges_[i], b = other.ranges_[j];
        if (a.first < b.last && b.first < a.last) return true;
        (a.last <= b.last ? i : j) += 1;
    }
    return false;
}

ShareSet ShareSet::minus(const ShareSet& other) const {
    ShareSet out;
    size_t j = 0;
    for (Range r : ranges_) {
        uint32_t at = r.first;
        while (j < other.ranges_.size() && other.ranges_[j].last <= at) ++j;
        for (size_t k = j; k < other.ranges_.size() && other.ranges_[k].first < r.last; ++k) {
            if (other.ranges_[k].first > at) out.ranges_.push_back({at, other.ranges_[k].first});
            at = std::max(at, other.ranges_[k].last);
        }
        if (at < r.last) out.ranges_.push_back({at, r.last});
    }
    return out;
}

ShareSet ShareSet::first(uint64_t count) const {
    ShareSet out;
    for (Range r : ranges_) {
        if (count == 0) break;
        const uint32_t take = uint32_t(std::min<uint64_t>(count, r.last - r.first));
        out.ranges_.push_back({r.first, r.first + take});
        count -= take;
    }
    return out;
}

uint64_t ShareSet::count() const {
    uint64_t n = 0;
    for (Range r : ranges_) n += r.last - r.first;
    return n;
}

std::vector<uint32_t> ShareSet::shares() const {
    std::vector<uint32_t> out;
    out.reserve(size_t(count()));
    for (Range r : ranges_)
        for (uint32_t s = r.first; s < r.last; ++s) out.push_back(s);
    return out;
}

std::string ShareSet::describe(size_t limit) const {
    std::string out;
    for (size_t i = 0; i < ranges_.size() && i < limit; ++i) {
        if (i > 0) out += ", ";
        const Range r = ranges_[i];
        out += std::to_string(r.first);
        if (r.last - r.first > 1) out += ".." + std::to_string(r.last - 1);
    }
    if (ranges_.size() > limit) out += ", …";
    return out;
}

}  // namespace glint
