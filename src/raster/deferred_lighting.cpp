#include "raster/deferred_lighting.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "raster/builtin_shaders.h"
#include "raster/fogged_shader.h"

namespace glint {

namespace {

constexpr int kTilesPerGroup = 4;  // on a side
constexpr int kGroupSize = kLightTileSize * kTilesPerGroup;

float largest_magnitude(Vec3 v) { return max_component(glm::abs(v)); }

bool reaches(const Light& light, const Bounds3& bounds) {
    if (light.type == LightType::kDirectional || !(light.range > 0.0f) ||
        !std::isfinite(light.range))
        return true;
    const Vec3 nearest = glm::clamp(light.position, bounds.min, bounds.max);
    const Vec3 d = light.position - nearest;
    // sample_light measures |position − p| in floats: its error grows with the coordinates'
    // magnitude as much as with the distance. A relative 1e-5 of both is far above it.
    const float slack =
        1e-5f * (light.range + largest_magnitude(light.position) +
                 std::max(largest_magnitude(bounds.min), largest_magnitude(bounds.max)));
    const float reach = light.range + slack;
    return glm::dot(d, d) <= reach * reach;
}

// Whether sample_light gives the light anything at p.
bool in_range(const Light& light, Vec3 p) {
    return light.type == LightType::kDirectional || !(light.range > 0.0f) ||
           !(glm::length(light.position - p) > light.range);
}

// One tile's drawn points in kDepthSlices slices of equal width between the nearest and the
// farthest of them from the eye (2.5D culling, after Harada: a tile over an edge, with a near
// and a far surface, would otherwise take every light between them), and the box around each.
constexpr int kDepthSlices = 4;

struct TileClusters {
    static constexpr uint8_t kEmpty = 0xff;  // nothing drawn
    uint8_t slice[kLightTileSize * kLightTileSize];
    Bounds3 bounds[kDepthSlices];
    Bounds3 bounds_of_all;

    void build(const GBuffer& g, const FrameBuffer& target, const Tile& tile, Vec3 eye) {
        float distance[kLightTileSize * kLightTileSize];
        float nearest = kInfinity, farthest = 0.0f;
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                const int i = (y - tile.y0) * kLightTileSize + (x - tile.x0);
                const size_t at = size_t(y) * size_t(target.width()) + size_t(x);
                slice[i] = kEmpty;
                if (target.inverse_w[at] == 0.0f) continue;
                slice[i] = 0;
                distance[i] = glm::length(g.surface[at].position - eye);
                nearest = std::min(nearest, distance[i]);
                farthest = std::max(farthest, distance[i]);
            }
        const float per_slice = (farthest - nearest) / float(kDepthSlices);
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                const int i = (y - tile.y0) * kLightTileSize + (x - tile.x0);
                if (slice[i] == kEmpty) continue;
                const float d = per_slice > 0.0f ? (distance[i] - nearest) / per_slice : 0.0f;
                slice[i] = uint8_t(std::clamp(int(d), 0, kDepthSlices - 1));
                const Vec3 p = g.surface[size_t(y) * size_t(target.width()) + size_t(x)].position;
                bounds[slice[i]].grow(p);
                bounds_of_all.grow(p);
            }
    }
};

// Light tile k (row by row) of a group.
Tile tile_in(const Tile& group, int k) {
    const int x0 = group.x0 + (k % kTilesPerGroup) * kLightTileSize;
    const int y0 = group.y0 + (k / kTilesPerGroup) * kLightTileSize;
    return Tile{x0, y0, std::min(group.x1, x0 + kLightTileSize),
                std::min(group.y1, y0 + kLightTileSize)};
}

}  // namespace

void lights_reaching(const std::vector<Light>& lights, const std::vector<uint32_t>* candidates,
                     const Bounds3& bounds, std::vector<uint32_t>& out) {
    if (!candidates) {
        for (size_t i = 0; i < lights.size(); ++i)
            if (reaches(lights[i], bounds)) out.push_back(uint32_t(i));
        return;
    }
    for (uint32_t i : *candidates)
        if (reaches(lights[i], bounds)) out.push_back(i);
}

void light_g_buffer(const GBuffer& g, const ShaderUniforms& u, const SceneFog* fog,
                    FrameBuffer& target, const std::function<void(const Tile&)>& group_done,
                    LightCullingStats* stats) {
    const int width = target.width(), height = target.height();
    const int groups_x = (width + kGroupSize - 1) / kGroupSize;
    const int groups_y = (height + kGroupSize - 1) / kGroupSize;
    const bool with_layers = !g.layers.empty();
    const std::vector<Light>& lights = u.scene->lights;
    std::atomic<uint64_t> pixels{0}, evaluations{0}, reached{0};
    std::atomic<uint32_t> most{0};
    tbb::parallel_for(0, groups_x * groups_y, [&](int group) {
        const Tile area{(group % groups_x) * kGroupSize, (group / groups_x) * kGroupSize,
                        std::min(width, (group % groups_x + 1) * kGroupSize),
                        std::min(height, (group / groups_x + 1) * kGroupSize)};
        TileClusters clusters[kTilesPerGroup * kTilesPerGroup];
        Bounds3 group_bounds;
        for (int k = 0; k < kTilesPerGroup * kTilesPerGroup; ++k) {
            clusters[k].build(g, target, tile_in(area, k), u.eye);
            group_bounds.grow(clusters[k].bounds_of_all);
        }
        thread_local std::vector<uint32_t> group_lights, tile_lights, slice_lights[kDepthSlices];
        group_lights.clear();
        if (!group_bounds.empty()) lights_reaching(lights, nullptr, group_bounds, group_lights);
        LightCullingStats counted;
        ShaderUniforms lit = u;
        for (int k = 0; k < kTilesPerGroup * kTilesPerGroup; ++k) {
            const TileClusters& c = clusters[k];
            if (c.bounds_of_all.empty()) continue;
            tile_lights.clear();
            lights_reaching(lights, &group_lights, c.bounds_of_all, tile_lights);
            for (int d = 0; d < kDepthSlices; ++d) {
                slice_lights[d].clear();
                if (!c.bounds[d].empty())
                    lights_reaching(lights, &tile_lights, c.bounds[d], slice_lights[d]);
                counted.most_lights_in_a_tile =
                    std::max(counted.most_lights_in_a_tile, uint32_t(slice_lights[d].size()));
            }
            const Tile tile = tile_in(area, k);
            for (int y = tile.y0; y < tile.y1; ++y)
                for (int x = tile.x0; x < tile.x1; ++x) {
                    const uint8_t slice = c.slice[(y - tile.y0) * kLightTileSize + (x - tile.x0)];
                    if (slice == TileClusters::kEmpty) continue;
                    const size_t at = size_t(y) * size_t(width) + size_t(x);
                    SurfaceTexels t;
                    SurfaceNormals normals;
                    g.load(at, with_layers, t, normals);
                    const GBufferTexel& s = g.surface[at];
                    lit.material = &u.scene->materials[s.material];
                    lit.lights = &slice_lights[slice];
                    const Color color = classic_lighting(lit, s.position, normals, t);
                    target.color.pixels[at] = fog ? fogged(*fog, color, s.position, s.fog) : color;
                    ++counted.pixels;
                    counted.light_evaluations += slice_lights[slice].size();
                    if (stats)
                        for (uint32_t i : slice_lights[slice])
                            counted.lights_in_range += in_range(lights[i], s.position);
                }
        }
        pixels += counted.pixels;
        evaluations += counted.light_evaluations;
        reached += counted.lights_in_range;
        for (uint32_t seen = most.load();
             counted.most_lights_in_a_tile > seen &&
             !most.compare_exchange_weak(seen, counted.most_lights_in_a_tile);) {
        }
        if (group_done) group_done(area);
    });
    if (stats) *stats = {pixels.load(), evaluations.load(), reached.load(), most.load()};
}

}  // namespace glint
