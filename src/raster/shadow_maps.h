#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/bounds.h"
#include "core/math.h"
#include "raster/raster_settings.h"
#include "scene/camera.h"
#include "scene/light.h"
#include "scene/tessellation.h"
#include "shading/light_sample.h"

namespace glint {

struct FrameBuffer;
class Rasterizer;

// One depth image seen from a light, drawn by glint's own rasterizer: each texel holds the
// depth key (DepthKey) of the nearest caster, 0 where there is none.
struct ShadowView {
    Mat4 clip_from_offset{1.0f};  // projection × the light's rotation, applied to p − origin
    Vec3 origin{0.0f};
    bool orthographic = false;
    // A texel's width in scene units: per unit of depth in perspective, flat in orthographic.
    float texel_scale = 0.0f;
    float near = 0.0f, far = 0.0f;  // the clip range along the view axis
    Mat3 world_from_view{1.0f};     // the light's rotation, back to world axes
    int size = 0;
    std::vector<float> keys;  // size × size, row 0 at the top
    // A directional light's cascade: the square it covers, in the light's (x, y) frame, and
    // the camera's depth where its slice of the view ends.
    Vec2 center{0.0f};
    float half_extent = 0.0f;
    float slice_end = 0.0f;
    uint64_t geometry = ~uint64_t(0);  // the casters' state it was drawn from
};

// Every area light's shadows take a cube of maps: past this many, only the most powerful cast
// shadows, and the others light unshadowed (the render command warns).
inline constexpr size_t kMaxShadowedAreaLights = 4;
// All maps together hold at most this many texels (4 bytes each, 1 GiB): past it every map is
// drawn smaller, halving its side (down to 64) until they fit (the render command warns).
inline constexpr uint64_t kShadowTexelBudget = uint64_t(1) << 28;

// How many maps a punctual light takes: a narrow spot's one, four cascades, or a cube's six.
int shadow_maps_of(const Light& light);
// The side of `maps` maps asked to be `requested` texels wide, within kShadowTexelBudget.
int shadow_map_side(uint64_t maps, int requested);

// A light with a size, shadowed from its centre: a cube of maps there, softened by
// percentage-closer soft shadows (Fernando 2005): the blockers found around the point give
// the penumbra's width for a disc of this radius, over which the map is then filtered.
struct SoftShadowSource {
    Vec3 position{0.0f};
    float radius = 0.0f;  // 0: casts no shadow (kMaxShadowedAreaLights)
    // A one-sided light's emitting side (zero for two-sided): what lies behind its plane blocks
    // none of its light, however near the map sees it.
    Vec3 normal{0.0f};
};

// What casts shadows: one batch of world-space triangles with bounds that contain it (empty:
// unknown, always drawn).
struct ShadowCaster {
    const TriangleBatch* batch;
    Bounds3 bounds;
};

// Shadow maps for a scene's punctual lights: spot lights a perspective map (a cube when the
// cone is wider than a map can hold), point lights a cube of six 90° maps, directional lights
// cascades of orthographic maps fitted to the camera's view (split between uniform and
// logarithmic, each square covering its slice's bounding sphere whatever the camera's
// rotation, moved only by whole texels: the shadows do not crawl as the camera moves). A map is
// drawn again only when the light, the casters or (cascades) its square change.
class ShadowMaps {
  public:
    ShadowMaps();
    ~ShadowMaps();
    ShadowMaps(ShadowMaps&&) noexcept;
    ShadowMaps& operator=(ShadowMaps&&) noexcept;

    // Brings the maps up to date for `lights` and `camera`. `geometry` names the casters' state:
    // a different value when any caster moved or changed; `casters_bounds` holds every caster
    // with known bounds.
    void update(const std::vector<Light>& lights, const std::vector<SoftShadowSource>& soft,
                const std::vector<ShadowCaster>& casters, uint64_t geometry,
                const Bounds3& casters_bounds, bool unbounded_casters, const Camera& camera,
                float aspect, ShadowFilter filter, int map_size);

    // The share of light `light` (the punctual lights first, then the soft sources) that
    // reaches point p with unit normal n (turned to the light here), towards the light along
    // `to_light`: 1 lit, 0 in shadow, between for filtered edges. Points outside every map are
    // lit.
    float visibility(size_t light, Vec3 p, Vec3 n, Vec3 to_light) const;

    // Maps drawn in the last update (for tests and statistics).
    int views_drawn() const { return views_drawn_; }

  private:
    struct LightMaps {
        LightType type = LightType::kPoint;
        Vec3 position{0.0f};              // point and spot
        Vec3 axis_x{0.0f}, axis_y{0.0f};  // directional: the cascades' frame
        float radius = 0.0f;              // a soft source's
        Vec3 emitting{0.0f};              // a soft source's SoftShadowSource::normal
        std::vector<ShadowView> views;    // spot: 1 or 6, point: 6, directional: the cascades
    };
    float sample(const ShadowView& view, Vec3 p, Vec3 n, float radius, Vec3 emitting) const;
    void draw(ShadowView& view, const std::vector<ShadowCaster>& casters, uint64_t geometry);

    ShadowFilter filter_ = ShadowFilter::kOff;
    Vec3 eye_{0.0f}, forward_{0.0f};  // the camera's, which picks a point's cascade
    std::vector<LightMaps> lights_;
    std::unique_ptr<FrameBuffer> scratch_;  // what every map is drawn into
    std::unique_ptr<Rasterizer> rasterizer_;
    int views_drawn_ = 0;
};

// The light's sample with its direct part (not its classic ambient) dimmed by its shadow at p,
// whose unit normal is n.
inline void cast_shadow(const ShadowMaps* shadows, size_t light, Vec3 p, Vec3 n,
                        LightSample& sample) {
    if (!shadows ||
        (max_component(sample.intensity) <= 0.0f && max_component(sample.specular) <= 0.0f))
        return;
    const float visible = shadows->visibility(light, p, n, sample.to_light);
    sample.intensity *= visible;
    sample.specular *= visible;
}

}  // namespace glint
