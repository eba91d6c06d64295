#include "accel/bvh.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <memory>
#include <numeric>

namespace glint {

namespace {

constexpr int kBins = 16;
constexpr int kMaxSahDepth = 40;  // deeper than this, split at the median: depth stays ≤ 64
constexpr uint32_t kParallelSplit = 4096;  // below this many primitives a subtree builds serially
constexpr uint32_t kMaxLeafCount = 1u
                                   << 16;  // a leaf this large means no split could separate them

float surface_area(const Bounds3& b) {
    if (b.empty()) return 0.0f;
    Vec3 e = b.extent();
    return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
}

struct BuildNode {
    Bounds3 bounds;
    std::unique_ptr<BuildNode> children[2];
    uint32_t first = 0, count = 0;
};

class Builder {
  public:
    Builder(const std::vector<Bounds3>& bounds, int max_leaf)
        : bounds_(bounds), max_leaf_(uint32_t(std::max(1, max_leaf))), order_(bounds.size()) {
        std::iota(order_.begin(), order_.end(), 0u);
        centroids_.reserve(bounds.size());
        for (const Bounds3& b : bounds) centroids_.push_back(b.center());
    }

    std::unique_ptr<BuildNode> build(uint32_t begin, uint32_t end, int depth) {
        auto node = std::make_unique<BuildNode>();
        Bounds3 centroid_bounds;
        for (uint32_t i = begin; i < end; ++i) {
            node->bounds.grow(bounds_[order_[i]]);
            centroid_bounds.grow(centroids_[order_[i]]);
        }
        const uint32_t count = end - begin;
        uint32_t mid =
            count <= max_leaf_ ? begin : split(node->bounds, centroid_bounds, begin, end, depth);
        if (mid == begin || mid == end) {
            if (count <= kMaxLeafCount) {
                node->first = begin;
                node->count = count;
                return node;
            }
            mid = begin + count / 2;  // identical centroids in a huge run: split by position
        }
        if (count >= kParallelSplit) {
            tbb::parallel_invoke([&] { node->children[0] = build(begin, mid, depth + 1); },
                                 [&] { node->children[1] = build(mid, end, depth + 1); });
        } else {
            node->children[0] = build(begin, mid, depth + 1);
            node->children[1] = build(mid, end, depth + 1);
        }
        return node;
    }

    // Flattens depth first: a node's first child follows it, so only the second needs an index.
    void flatten(const BuildNode& node, std::vector<BvhNode>& out) const {
        size_t index = out.size();
        out.push_back({node.bounds.min, node.first, node.bounds.max, node.count});
        if (node.count > 0) return;
        flatten(*node.children[0], out);
        out[index].offset = uint32_t(out.size());
        flatten(*node.children[1], out);
    }

    std::vector<uint32_t>& order() { return order_; }

  private:
    // Binned SAH over all three axes; returns the partition point, or `begin` for "make a leaf".
    uint32_t split(const Bounds3& node_bounds, const Bounds3& centroid_bounds, uint32_t begin,
                   uint32_t end, int depth) {
        const uint32_t count = end - begin;
        Vec3 extent = centroid_bounds.extent();
        if (depth >= kMaxSahDepth) {
            int axis = max_axis(extent);
            uint32_t mid = begin + count / 2;
            std::nth_element(
                order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                [&](uint32_t a, uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
            return mid;
        }
        float best_cost = kInfinity;
        int best_axis = -1, best_split = 0;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(extent[axis] > 0.0f)) continue;
            Bounds3 bin_bounds[kBins];
            uint32_t bin_count[kBins] = {};
            float scale = float(kBins) / extent[axis];
            for (uint32_t i = begin; i < end; ++i) {
                uint32_t p = order_[i];
                int b = std::min(kBins - 1,
                                 int((centroids_[p][axis] - centroid_bounds.min[axis]) * scale));
                ++bin_count[b];
                bin_bounds[b].grow(bounds_[p]);
            }
            // Sweep from the right, then from the left, to cost every split between bins.
            float right_area[kBins];
            uint32_t right_count[kBins];
            Bounds3 acc;
            uint32_t n = 0;
            for (int b = kBins - 1; b > 0; --b) {
                acc.grow(bin_bounds[b]);
                n += bin_count[b];
                right_area[b] = surface_area(acc);
                right_count[b] = n;
            }
            acc = Bounds3();
            n = 0;
            for (int b = 0; b < kBins - 1; ++b) {
                acc.grow(bin_bounds[b]);
                n += bin_count[b];
                if (n == 0 || right_count[b + 1] == 0) continue;
                float cost =
                    surface_area(acc) * float(n) + right_area[b + 1] * float(right_count[b + 1]);
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = axis;
                    best_split = b;
                }
            }
        }
        if (best_axis < 0) return begin;  // every centroid in one point
        // Leaf cost n·(intersection) against 1 traversal step plus the children's expected cost.
        float leaf_cost = float(count);
        float split_cost = 1.0f + best_cost / surface_area(node_bounds);
        if (count <= kMaxLeafCount && leaf_cost <= split_cost && count <= 4 * max_leaf_)
            return begin;
        float scale = float(kBins) / extent[best_axis];
        auto it = std::partition(order_.begin() + begin, order_.begin() + end, [&](uint32_t p) {
            int b =
                std::min(kBins - 1,
                         int((centroids_[p][best_axis] - centroid_bounds.min[best_axis]) * scale));
            return b <= best_split;
        });
        return uint32_t(it - order_.begin());
    }

    const std::vector<Bounds3>& bounds_;
    uint32_t max_leaf_;
    std::vector<uint32_t> order_;
    std::vector<Vec3> centroids_;
};

}  // namespace

Bvh Bvh::build(const std::vector<Bounds3>& primitive_bounds, int max_leaf_size) {
    Bvh bvh;
    if (primitive_bounds.empty()) return bvh;
    Builder builder(primitive_bounds, max_leaf_size);
    std::unique_ptr<BuildNode> root = builder.build(0, uint32_t(primitive_bounds.size()), 0);
    bvh.nodes.reserve(2 * primitive_bounds.size());
    builder.flatten(*root, bvh.nodes);
    bvh.order = std::move(builder.order());
    return bvh;
}

}  // namespace glint
