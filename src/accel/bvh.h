#pragma once

#include <cstdint>
#include <vector>

#include "core/bounds.h"
#include "core/ray.h"

namespace glint {

// A flattened BVH node, 32 bytes. Inner nodes keep their first child right after themselves and
// the second at `offset`; leaves hold primitives [offset, offset + count) of the BVH's order.
struct BvhNode {
    Vec3 min;
    uint32_t offset;
    Vec3 max;
    uint32_t count;  // 0 for inner nodes
};
static_assert(sizeof(BvhNode) == 32);

// A bounding volume hierarchy over any primitives, given their bounds: binned SAH build
// (parallel for large nodes, deterministic for any thread count), flattened depth-first.
struct Bvh {
    std::vector<BvhNode> nodes;
    std::vector<uint32_t> order;  // leaf slots → primitive indices

    static Bvh build(const std::vector<Bounds3>& primitive_bounds, int max_leaf_size = 4);
    bool empty() const { return nodes.empty(); }
};

// The ray's reciprocal direction and sign per axis, computed once per traversal.
struct RayInverse {
    Vec3 inv_direction;
    int negative[3];

    GLINT_HD explicit RayInverse(const Ray& ray) {
        inv_direction = 1.0f / ray.direction;
        // From the reciprocal, not the direction: −0 has a negative reciprocal (−∞).
        for (int a = 0; a < 3; ++a) negative[a] = inv_direction[a] < 0.0f;
    }
};

GLINT_HD inline float min_dropping_nan(float a, float b) { return a < b ? a : b; }  // NaN a gives b
GLINT_HD inline float max_dropping_nan(float a, float b) { return a > b ? a : b; }

// Slab test against a node's box; returns the entry distance or +∞ when missed within [t_min,
// t_max]. A NaN (0·∞ for a ray in a slab's plane) is dropped, which only widens the interval.
GLINT_HD inline float hit_node(const BvhNode& node, const Ray& ray, const RayInverse& inv,
                               float t_max) {
    float enter = ray.t_min, exit = t_max;
    for (int a = 0; a < 3; ++a) {
        float t0 = (node.min[a] - ray.origin[a]) * inv.inv_direction[a];
        float t1 = (node.max[a] - ray.origin[a]) * inv.inv_direction[a];
        if (inv.negative[a]) {
            float tmp = t0;
            t0 = t1;
            t1 = tmp;
        }
        enter = max_dropping_nan(t0, enter);
        exit = min_dropping_nan(t1, exit);
    }
    // A factor of 1 + 2γ₃ keeps the exit conservative against rounding (pbrt's bound).
    return enter <= exit * 1.0000004f ? enter : kInfinity;
}

// Visits the leaves a ray may hit, nearest child first. `leaf(first, count, t_max&)` tests the
// primitives of a leaf and may shrink t_max; it returns true to stop (any-hit queries).
template <typename LeafFn>
GLINT_HD inline void traverse_bvh(const BvhNode* nodes, const Ray& ray, float t_max,
                                  LeafFn&& leaf) {
    RayInverse inv(ray);
    struct Entry {
        uint32_t node;
        float t_enter;
    };
    Entry stack[96];  // the builder keeps trees at most 64 levels deep
    int top = 0;
    uint32_t current = 0;
    if (hit_node(nodes[0], ray, inv, t_max) == kInfinity) return;
    while (true) {
        const BvhNode& node = nodes[current];
        if (node.count > 0) {
            if (leaf(node.offset, node.count, t_max)) return;
        } else {
            uint32_t first = current + 1, second = node.offset;
            float t_first = hit_node(nodes[first], ray, inv, t_max);
            float t_second = hit_node(nodes[second], ray, inv, t_max);
            if (t_second < t_first) {
                float t = t_first;
                t_first = t_second;
                t_second = t;
                uint32_t n = first;
                first = second;
                second = n;
            }
            if (t_first != kInfinity) {
                if (t_second != kInfinity) stack[top++] = {second, t_second};
                current = first;
                continue;
            }
        }
        // Pop, skipping nodes that now lie behind the closest hit found since they were pushed.
        do {
            if (top == 0) return;
            --top;
        } while (stack[top].t_enter > t_max);
        current = stack[top].node;
    }
}

}  // namespace glint
