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
    uint16_t count;  // 0 for inner nodes
    uint16_t axis;   // inner nodes: the split axis, for front-to-back traversal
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
        for (int a = 0; a < 3; ++a) negative[a] = ray.direction[a] < 0.0f;
    }
};

// Slab test against a node's box; returns the entry distance or +∞ when missed within [t_min,
// t_max].
GLINT_HD inline float hit_node(const BvhNode& node, const Ray& ray, const RayInverse& inv,
                               float t_max) {
    Vec3 t0 = (node.min - ray.origin) * inv.inv_direction;
    Vec3 t1 = (node.max - ray.origin) * inv.inv_direction;
    Vec3 lo = glm::min(t0, t1), hi = glm::max(t0, t1);
    // NaN from 0·∞ (a ray in a slab's plane) must not widen the interval: fmax/fmin drop NaN.
    float enter = std::fmax(std::fmax(lo.x, lo.y), std::fmax(lo.z, ray.t_min));
    // A factor of 1 + 2γ₃ keeps the exit conservative against rounding (pbrt's bound).
    float exit = std::fmin(std::fmin(hi.x, hi.y), std::fmin(hi.z, t_max)) * 1.0000004f;
    return enter <= exit ? enter : kInfinity;
}

// Visits the leaves a ray may hit, nearest child first. `leaf(first, count, t_max&)` tests the
// primitives of a leaf and may shrink t_max; it returns true to stop (any-hit queries).
template <typename LeafFn>
GLINT_HD inline void traverse_bvh(const BvhNode* nodes, const Ray& ray, float t_max,
                                  LeafFn&& leaf) {
    RayInverse inv(ray);
    uint32_t stack[96];  // the builder keeps trees at most 64 levels deep
    int top = 0;
    uint32_t current = 0;
    if (hit_node(nodes[0], ray, inv, t_max) == kInfinity) return;
    while (true) {
        const BvhNode& node = nodes[current];
        if (node.count > 0) {
            if (leaf(node.offset, node.count, t_max)) return;
        } else {
            uint32_t near_child = current + 1, far_child = node.offset;
            if (inv.negative[node.axis]) {
                uint32_t tmp = near_child;
                near_child = far_child;
                far_child = tmp;
            }
            float t_near = hit_node(nodes[near_child], ray, inv, t_max);
            float t_far = hit_node(nodes[far_child], ray, inv, t_max);
            if (t_near != kInfinity) {
                if (t_far != kInfinity) stack[top++] = far_child;
                current = near_child;
                continue;
            }
            if (t_far != kInfinity) {
                current = far_child;
                continue;
            }
        }
        if (top == 0) return;
        current = stack[--top];
        // The node was pushed before t_max shrank; skip it if it now lies behind the hit.
        while (hit_node(nodes[current], ray, inv, t_max) == kInfinity) {
            if (top == 0) return;
            current = stack[--top];
        }
    }
}

}  // namespace glint
