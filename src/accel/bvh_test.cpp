#include "accel/bvh.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>

#include "accel/brute_force.h"
#include "accel/bvh_accelerator.h"
#include "accel/embree_accelerator.h"
#include "core/rng.h"
#include "support/bumpy_torus.h"
#include "support/test_support.h"

namespace glint {
namespace {

// Several meshes, instanced with rotations and scales, plus analytic shapes.
Scene test_scene() {
    test::SceneJob scene = test::scene_from_json(R"({"objects": [
        {"type": "sphere", "center": [3, 0, 0], "radius": 0.5},
        {"type": "box", "min": [-4, -1, -1], "max": [-3, 1, 0], "transform": {"rotate": {"axis": [1, 1, 0], "degrees": 20}}},
        {"type": "polygon", "vertices": [[0, 2, 0], [1, 2, 0], [1, 3, 1], [0, 3, 1]]},
        {"type": "plane", "point": [0, -3, 0], "normal": [0, 1, 0]}]})");
    const std::pair<int, int> sizes[] = {{40, 20}, {30, 15}, {7, 5}};
    for (int m = 0; m < 3; ++m) {
        scene.meshes.push_back(make_bumpy_torus(sizes[m].first, sizes[m].second));
        for (int copy = 0; copy < 2; ++copy) {
            Instance inst;
            inst.kind = ShapeKind::kMesh;
            inst.shape = uint32_t(m);
            inst.world_from_object =
                Transform::translate(
                    Vec3(1.5f * float(m) - 1.5f, 0.6f * float(copy), 0.3f * float(m))) *
                Transform::rotate(37.0f * float(m + copy), Vec3(1, 0.3f, 0.2f)) *
                Transform::scale(Vec3(0.8f + 0.2f * float(copy)));
            scene.instances.push_back(inst);
        }
    }
    return scene;
}

Vec3 uniform_direction(Rng& rng) {
    float z = 1.0f - 2.0f * rng.next_float(), phi = 2.0f * kPi * rng.next_float();
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

// The same primitive at the same t. A ray through an edge shared by two triangles hits both at
// the same t, and which one wins is the accelerator's choice: such ties are counted, not failed.
void expect_same_hit(bool found_a, const Hit& a, bool found_b, const Hit& b, int ray, int& ties) {
    ASSERT_EQ(found_a, found_b) << "ray " << ray;
    if (!found_a) return;
    EXPECT_NEAR(a.t, b.t, 1e-4f * std::max(1.0f, a.t)) << "ray " << ray;
    if (a.instance == b.instance && a.primitive == b.primitive) return;
    ++ties;
    EXPECT_NEAR(a.t, b.t, 1e-6f * std::max(1.0f, a.t))
        << "different primitives at different t, ray " << ray;
}

TEST(Bvh, AgreesWithBruteForceAndEmbreeOnRandomRays) {
    Scene scene = test_scene();
    BruteForceIntersector brute(scene);
    BvhAccelerator bvh(scene);
    EmbreeAccelerator embree(scene);
    Bounds3 bounds = scene.finite_bounds();
    Rng rng(2026, 1);
    int hits = 0, ties = 0;
    const int kRays = 100000;
    for (int i = 0; i < kRays; ++i) {
        Vec3 origin = bounds.min +
                      Vec3(rng.next_float(), rng.next_float(), rng.next_float()) * bounds.extent();
        Ray ray{origin, uniform_direction(rng), 0.0f, kInfinity};
        Hit h_brute, h_bvh, h_embree;
        bool f_brute = brute.intersect(ray, h_brute);
        bool f_bvh = bvh.intersect(ray, h_bvh);
        bool f_embree = embree.intersect(ray, h_embree);
        hits += f_bvh;
        expect_same_hit(f_brute, h_brute, f_bvh, h_bvh, i, ties);
        expect_same_hit(f_embree, h_embree, f_bvh, h_bvh, i, ties);
        ASSERT_EQ(bvh.occluded(ray), f_brute) << "ray " << i;
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(hits, kRays / 2);
    EXPECT_LT(ties, kRays / 1000);
}

TEST(Bvh, EveryPrimitiveIsInExactlyOneLeafAndBoundsNest) {
    TriangleMesh mesh = make_bumpy_torus(60, 30);
    std::vector<Bounds3> bounds(mesh.triangle_count());
    for (size_t t = 0; t < bounds.size(); ++t) bounds[t] = mesh.triangle_bounds(t);
    Bvh bvh = Bvh::build(bounds);
    std::vector<int> seen(bounds.size(), 0);
    // Walk the flattened tree, checking that every child lies inside its parent.
    std::vector<std::pair<uint32_t, int>> stack = {{0u, 0}};
    int max_depth = 0;
    while (!stack.empty()) {
        auto [index, depth] = stack.back();
        stack.pop_back();
        max_depth = std::max(max_depth, depth);
        const BvhNode& node = bvh.nodes[index];
        if (node.count > 0) {
            for (uint32_t i = node.offset; i < node.offset + node.count; ++i) {
                ++seen[bvh.order[i]];
                const Bounds3& b = bounds[bvh.order[i]];
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(b.min, node.min)) &&
                            glm::all(glm::lessThanEqual(b.max, node.max)));
            }
            continue;
        }
        for (uint32_t child : {index + 1, node.offset}) {
            const BvhNode& c = bvh.nodes[child];
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(c.min, node.min)) &&
                        glm::all(glm::lessThanEqual(c.max, node.max)));
            stack.push_back({child, depth + 1});
        }
    }
    for (int count : seen) ASSERT_EQ(count, 1);
    EXPECT_LE(max_depth, 64);
}

TEST(Bvh, DegenerateInputsStayShallow) {
    // Many identical boxes: no split separates them, so they end in leaves, not a 5000-deep chain.
    std::vector<Bounds3> same(5000);
    for (auto& b : same) b = {Vec3(0.0f), Vec3(1.0f)};
    Bvh bvh = Bvh::build(same);
    size_t leaf_primitives = 0;
    for (const BvhNode& n : bvh.nodes) leaf_primitives += n.count;
    EXPECT_EQ(leaf_primitives, same.size());
    EXPECT_LT(bvh.nodes.size(), 16u);
}

TEST(Bvh, BuildIsIndependentOfThreadCount) {
    TriangleMesh mesh = make_bumpy_torus(200, 100);
    std::vector<Bounds3> bounds(mesh.triangle_count());
    for (size_t t = 0; t < bounds.size(); ++t) bounds[t] = mesh.triangle_bounds(t);
    Bvh a = Bvh::build(bounds);
    Bvh b;
    {
        tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
        b = Bvh::build(bounds);
    }
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    EXPECT_EQ(0, std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode)));
    EXPECT_EQ(a.order, b.order);
}

}  // namespace
}  // namespace glint
