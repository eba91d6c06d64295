#include "raster/shadow_maps.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/frame_buffer.h"
#include "raster/rasterizer.h"

namespace glint {

namespace {

constexpr int kCascades = 4;
// How the cascades' far ends are spread: 1 logarithmic (even texel density in depth), 0 uniform.
constexpr double kLogarithmicShare = 0.8;
// A texel's test compares the point with the depth stored at the texel's centre, and a filter's
// taps reach farther off; a surface at angle θ to the light falls away by tan θ per texel it
// reaches. Moving the point off its surface along the normal by h gains h / cos θ along the
// light, which is at least reach·tan θ (in texels) at every angle once h ≥ reach: a normal
// offset of the kernel's reach, where a depth bias scaled by the slope would have to grow
// without bound at grazing light (and pull shadows off their casters). The constant bias covers
// the depth's own rounding.
constexpr float kNormalOffset = 1.0f;  // texels, besides the reach
constexpr float kConstantBias = 1.0f;  // texels
// Percentage-closer filtering reads texels up to this far from the point's own; maps are
// widened by this margin (and two texels more) where their edge would otherwise cut a kernel.
constexpr int kPcfReach = 2;
constexpr int kMargin = kPcfReach + 2;
// Soft shadows: the normal offset's reach, the widest search and penumbra (texels), and the
// taps, a Vogel spiral over the unit disc (evenly spread at every count).
constexpr int kSoftReach = 2;
constexpr int kMaxSoftTexels = 256;
constexpr int kSoftTapCount = 32;
struct SoftTaps {
    Vec2 taps[kSoftTapCount];
    SoftTaps() {
        constexpr float kGoldenAngle = 2.39996323f;
        for (int i = 0; i < kSoftTapCount; ++i) {
            const float r = std::sqrt((float(i) + 0.5f) / float(kSoftTapCount));
            taps[i] =
                r * Vec2(std::cos(kGoldenAngle * float(i)), std::sin(kGoldenAngle * float(i)));
        }
    }
    const Vec2* begin() const { return taps; }
    const Vec2* end() const { return taps + kSoftTapCount; }
};
const SoftTaps kSoftTaps;

// Writes depth only: the colour it gives is discarded.
struct ShadowDepthShader {
    static constexpr int kVaryings = 0;
    Mat4 clip_from_offset;
    Vec3 origin;
    ClipVertex vertex(const VertexInput& in) const {
        return {clip_from_offset * Vec4(in.position - origin, 1.0f), {}};
    }
    Color pixel(const Fragment&) const { return Color(0.0f); }
};

// A perspective map from `eye` along `forward` whose square holds the cone of half-angle
// tangent `half_tan` with kMargin texels to spare.
ShadowView perspective_view(Vec3 eye, Vec3 forward, Vec3 up, float half_tan, float near, float far,
                            int size) {
    ShadowView v;
    const float widened = half_tan * float(size) / float(size - 2 * kMargin);
    const Mat3 rotation(glm::lookAtRH(Vec3(0.0f), forward, up));
    v.clip_from_offset =
        glm::perspectiveRH_NO(2.0f * std::atan(widened), 1.0f, near, far) * Mat4(rotation);
    v.world_from_view = glm::transpose(rotation);
    v.origin = eye;
    v.texel_scale = 2.0f * widened / float(size);
    v.near = near;
    v.far = far;
    v.size = size;
    return v;
}

Vec3 up_for(Vec3 forward) {
    return std::abs(forward.y) < 0.99f ? Vec3(0.0f, 1.0f, 0.0f) : Vec3(1.0f, 0.0f, 0.0f);
}

// The six faces of a cube around `eye`, in the order cube_face picks them.
void cube_views(Vec3 eye, float near, float far, int size, std::vector<ShadowView>& views) {
    const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const Vec3& axis : axes)
        views.push_back(perspective_view(eye, axis, up_for(axis), 1.0f, near, far, size));
}

int cube_face(Vec3 v) {
    const Vec3 a = glm::abs(v);
    if (a.x >= a.y && a.x >= a.z) return v.x >= 0.0f ? 0 : 1;
    if (a.y >= a.z) return v.y >= 0.0f ? 2 : 3;
    return v.z >= 0.0f ? 4 : 5;
}

// How far from `from` the shadows must reach: the farthest bounded caster, and for unbounded
// ones (infinite planes, tessellated out to the camera's far plane) that far past the eye.
float reach_from(Vec3 from, const Bounds3& bounds, bool unbounded, const Camera& camera) {
    float far = 0.0f;
    if (!bounds.empty())
        for (int k = 0; k < 8; ++k) far = std::max(far, glm::length(bounds.corner(k) - from));
    if (unbounded) far = std::max(far, camera.far_clip + glm::length(camera.eye() - from));
    return std::max(far * 1.01f, 1e-3f);
}

// The light's frame for its cascades: x, y across the light, looking along its direction.
struct LightFrame {
    Vec3 x, y, along;
};
LightFrame light_frame(const Light& light) {
    const Vec3 along = glm::normalize(light.direction);
    const Vec3 x = glm::normalize(glm::cross(along, up_for(along)));
    return {x, glm::cross(-along, x), along};
}

// The cascades of a directional light for this camera. Each covers the bounding sphere of its
// slice of the view (the same radius whatever the camera's rotation), its centre snapped to
// whole texels in the light's frame, and reaches back towards the light past every caster.
void cascade_views(const Light& light, const Bounds3& bounds, bool unbounded, const Camera& camera,
                   float aspect, int size, std::vector<ShadowView>& views) {
    const LightFrame frame = light_frame(light);
    const Vec3 eye = camera.eye(), forward = -glm::normalize(Vec3(camera.world_from_view[2]));
    const double near = std::max(camera.near_clip, 1e-6f);
    double far = camera.far_clip;
    if (!bounds.empty() && !unbounded) {
        double reach = 0.0;
        for (int k = 0; k < 8; ++k)
            reach = std::max(reach, double(glm::length(bounds.corner(k) - eye)));
        far = std::min(far, reach);
    }
    // The view's reach moves with the eye; rounded up to a step of 2^(1/8), the slices, and so
    // the cascades' sizes, stay as they are while the camera moves a little.
    far = std::max(far, near * 1.001);
    far = std::exp2(std::ceil(std::log2(far) * 8.0) / 8.0);
    const bool orthographic = camera.projection == Projection::kOrthographic;
    const double tan_y = std::tan(glm::radians(double(camera.vertical_fov_degrees)) * 0.5);
    const double half_diagonal_per_depth = tan_y * std::sqrt(1.0 + double(aspect) * aspect);
    const double ortho_half_diagonal =
        0.5 * double(camera.ortho_height) * std::sqrt(1.0 + double(aspect) * aspect);
    auto half_diagonal = [&](double d) {
        return orthographic ? ortho_half_diagonal : d * half_diagonal_per_depth;
    };
    auto split = [&](int k) {
        const double t = double(k) / kCascades;
        return kLogarithmicShare * near * std::pow(far / near, t) +
               (1.0 - kLogarithmicShare) * (near + (far - near) * t);
    };
    double casters_nearest = kInfinity;  // along the light, the caster nearest to it
    if (!bounds.empty())
        for (int k = 0; k < 8; ++k)
            casters_nearest =
                std::min(casters_nearest, double(glm::dot(bounds.corner(k), frame.along)));
    for (int i = 0; i < kCascades; ++i) {
        const double d0 = split(i), d1 = split(i + 1);
        const double h0 = half_diagonal(d0), h1 = half_diagonal(d1);
        // The smallest sphere about the view axis holding both ends of the slice.
        const double m =
            std::clamp((d1 * d1 - d0 * d0 + h1 * h1 - h0 * h0) / (2.0 * (d1 - d0)), d0, d1);
        const double radius = std::max(std::hypot(m - d0, h0), std::hypot(d1 - m, h1));
        const double half = radius * double(size) / double(size - 2 * (kMargin + 1));
        const double texel = 2.0 * half / double(size);
        const Vec3 center = eye + forward * float(m);
        const double cx = std::floor(double(glm::dot(center, frame.x)) / texel) * texel;
        const double cy = std::floor(double(glm::dot(center, frame.y)) / texel) * texel;
        const double c_along = glm::dot(center, frame.along);
        double nearest = std::min(c_along - radius, casters_nearest);
        if (unbounded) nearest = std::min(nearest, c_along - double(camera.far_clip));
        const double margin = 0.01 * radius + texel;
        // The depth range moves in steps too, so that a small move of the camera leaves the
        // whole view, and the map, as it was.
        const double step = 64.0 * texel;
        nearest = std::floor((nearest - margin) / step) * step;
        const double depth = std::ceil((c_along + radius + margin - nearest) / step) * step;
        ShadowView v;
        v.orthographic = true;
        v.origin =
            Vec3(double(frame.x.x) * cx + double(frame.y.x) * cy + double(frame.along.x) * nearest,
                 double(frame.x.y) * cx + double(frame.y.y) * cy + double(frame.along.y) * nearest,
                 double(frame.x.z) * cx + double(frame.y.z) * cy + double(frame.along.z) * nearest);
        const Mat3 rotation = glm::transpose(Mat3(frame.x, frame.y, -frame.along));
        v.clip_from_offset = glm::orthoRH_NO(float(-half), float(half), float(-half), float(half),
                                             0.0f, float(depth)) *
                             Mat4(rotation);
        v.texel_scale = float(texel);
        v.near = 0.0f;
        v.far = float(depth);
        v.size = size;
        v.center = Vec2(float(cx), float(cy));
        v.half_extent = float(half);
        v.slice_end = float(d1);
        views.push_back(std::move(v));
    }
}

// The maps a light needs now, without their texels.
std::vector<ShadowView> views_for(const Light& light, const Bounds3& bounds, bool unbounded,
                                  const Camera& camera, float aspect, int size) {
    std::vector<ShadowView> views;
    if (light.type == LightType::kDirectional) {
        cascade_views(light, bounds, unbounded, camera, aspect, size, views);
        return views;
    }
    float far = reach_from(light.position, bounds, unbounded, camera);
    const float near = far * 1e-5f;
    // A cone wider than 60° from its axis would spend most of one map's texels at its rim.
    if (shadow_maps_of(light) == 1) {
        const Vec3 forward = glm::normalize(light.direction);
        views.push_back(perspective_view(light.position, forward, up_for(forward),
                                         std::tan(light.outer_cone), near, far, size));
        return views;
    }
    cube_views(light.position, near, far, size, views);
    return views;
}

// Whether the box lies wholly outside one of the view's clip planes.
bool outside(const ShadowView& view, const Bounds3& b) {
    bool out[6] = {true, true, true, true, true, true};
    for (int k = 0; k < 8; ++k) {
        const Vec4 c = view.clip_from_offset * Vec4(b.corner(k) - view.origin, 1.0f);
        out[0] = out[0] && c.x > c.w;
        out[1] = out[1] && c.x < -c.w;
        out[2] = out[2] && c.y > c.w;
        out[3] = out[3] && c.y < -c.w;
        out[4] = out[4] && c.z > c.w;
        out[5] = out[5] && c.z < -c.w;
    }
    return std::find(std::begin(out), std::end(out), true) != std::end(out);
}

}  // namespace

int shadow_maps_of(const Light& light) {
    if (light.type == LightType::kDirectional) return kCascades;
    return light.type == LightType::kSpot && light.outer_cone <= kPi / 3.0f ? 1 : 6;
}

int shadow_map_side(uint64_t maps, int requested) {
    int side = requested;
    while (side > 64 && maps * uint64_t(side) * uint64_t(side) > kShadowTexelBudget) side /= 2;
    return side;
}

ShadowMaps::ShadowMaps() = default;
ShadowMaps::~ShadowMaps() = default;
ShadowMaps::ShadowMaps(ShadowMaps&&) noexcept = default;
ShadowMaps& ShadowMaps::operator=(ShadowMaps&&) noexcept = default;

void ShadowMaps::update(const std::vector<Light>& lights, const std::vector<SoftShadowSource>& soft,
                        const std::vector<ShadowCaster>& casters, uint64_t geometry,
                        const Bounds3& casters_bounds, bool unbounded_casters, const Camera& camera,
                        float aspect, ShadowFilter filter, int map_size) {
    filter_ = filter;
    views_drawn_ = 0;
    if (filter == ShadowFilter::kOff) {
        lights_.clear();
        return;
    }
    eye_ = camera.eye();
    forward_ = -glm::normalize(Vec3(camera.world_from_view[2]));
    uint64_t maps_needed = 0;
    for (const Light& light : lights) maps_needed += uint64_t(shadow_maps_of(light));
    for (const SoftShadowSource& source : soft) maps_needed += source.radius > 0.0f ? 6 : 0;
    map_size = shadow_map_side(maps_needed, map_size);
    lights_.resize(lights.size() + soft.size());
    for (size_t i = 0; i < lights_.size(); ++i) {
        Light light;
        if (i < lights.size()) {
            light = lights[i];
        } else {
            light.type = LightType::kPoint;
            light.position = soft[i - lights.size()].position;
        }
        LightMaps& maps = lights_[i];
        if (i >= lights.size() && !(soft[i - lights.size()].radius > 0.0f)) {
            maps.views.clear();  // an area light past kMaxShadowedAreaLights: unshadowed
            continue;
        }
        maps.type = light.type;
        maps.position = light.position;
        maps.radius = i < lights.size() ? 0.0f : soft[i - lights.size()].radius;
        maps.emitting = i < lights.size() ? Vec3(0.0f) : soft[i - lights.size()].normal;
        if (maps.type == LightType::kDirectional) {
            const LightFrame frame = light_frame(light);
            maps.axis_x = frame.x;
            maps.axis_y = frame.y;
        }
        std::vector<ShadowView> wanted =
            views_for(light, casters_bounds, unbounded_casters, camera, aspect, map_size);
        if (maps.views.size() != wanted.size()) maps.views.resize(wanted.size());
        for (size_t v = 0; v < wanted.size(); ++v) {
            ShadowView& view = maps.views[v];
            const bool same = view.clip_from_offset == wanted[v].clip_from_offset &&
                              view.origin == wanted[v].origin && view.size == wanted[v].size &&
                              view.geometry == geometry && !view.keys.empty();
            if (same) continue;
            wanted[v].keys = std::move(view.keys);
            view = std::move(wanted[v]);
            draw(view, casters, geometry);
        }
    }
}

void ShadowMaps::draw(ShadowView& view, const std::vector<ShadowCaster>& casters,
                      uint64_t geometry) {
    if (!scratch_ || scratch_->width() != view.size) {
        rasterizer_.reset();
        scratch_ = std::make_unique<FrameBuffer>(view.size, view.size, Color(0.0f));
        rasterizer_ = std::make_unique<Rasterizer>(*scratch_);
    }
    rasterizer_->set_projection(view.orthographic);
    const ShadowDepthShader shader{view.clip_from_offset, view.origin};
    for (const ShadowCaster& caster : casters) {
        if (!caster.bounds.empty() && outside(view, caster.bounds)) continue;
        // Both sides cast: a closed mesh's back faces are what shadow maps usually store.
        rasterizer_->draw(shader, DrawMesh{&caster.batch->vertices, &caster.batch->indices},
                          CullMode::kNone);
    }
    const Color clear(0.0f);
    rasterizer_->finish(&clear);
    view.keys = scratch_->inverse_w;
    view.geometry = geometry;
    ++views_drawn_;
}

float ShadowMaps::visibility(size_t light, Vec3 p, Vec3 n, Vec3 to_light) const {
    if (light >= lights_.size()) return 1.0f;
    const LightMaps& maps = lights_[light];
    if (maps.views.empty()) return 1.0f;
    if (glm::dot(n, to_light) < 0.0f) n = -n;
    if (maps.type == LightType::kDirectional) {
        // The cascade of the point's slice of the view, whose sphere holds it (the square test
        // only guards against rounding); past the last slice, unshadowed.
        const float depth = glm::dot(p - eye_, forward_);
        const Vec2 at(glm::dot(p, maps.axis_x), glm::dot(p, maps.axis_y));
        for (const ShadowView& view : maps.views) {
            const float inside = view.half_extent - float(kMargin + 1) * view.texel_scale;
            if (depth <= view.slice_end && std::abs(at.x - view.center.x) <= inside &&
                std::abs(at.y - view.center.y) <= inside)
                return sample(view, p, n, 0.0f, Vec3(0.0f));
        }
        return 1.0f;
    }
    if (maps.views.size() == 6)
        return sample(maps.views[size_t(cube_face(p - maps.position))], p, n, maps.radius,
                      maps.emitting);
    return sample(maps.views[0], p, n, 0.0f, Vec3(0.0f));
}

float ShadowMaps::sample(const ShadowView& view, Vec3 p, Vec3 n, float radius,
                         Vec3 emitting) const {
    const Vec4 at = view.clip_from_offset * Vec4(p - view.origin, 1.0f);
    // The texel's width where p is.
    const float texel = view.orthographic ? view.texel_scale : view.texel_scale * at.w;
    if (!(texel > 0.0f)) return 1.0f;
    const float reach = radius > 0.0f                   ? float(kSoftReach) + 0.5f
                        : filter_ == ShadowFilter::kPcf ? float(kPcfReach) + 0.5f
                                                        : 0.5f;
    const Vec4 c =
        view.clip_from_offset * Vec4(p + n * ((kNormalOffset + reach) * texel) - view.origin, 1.0f);
    if (!(c.w > 0.0f)) return 1.0f;
    const float inv_w = 1.0f / c.w, z = c.z * inv_w;
    if (z > 1.0f) return 1.0f;  // past the map's far plane: nothing there was drawn
    auto linear_depth = [&](float z_ndc) {
        return view.near + 0.5f * (z_ndc + 1.0f) * (view.far - view.near);
    };
    const float depth = view.orthographic ? linear_depth(z) : c.w;
    const float limit = depth - texel * kConstantBias;
    const int size = view.size;
    auto lit = [&](int tx, int ty) {
        const float key = view.keys[size_t(std::clamp(ty, 0, size - 1)) * size_t(size) +
                                    size_t(std::clamp(tx, 0, size - 1))];
        if (key == 0.0f) return true;
        const float occluder = view.orthographic ? linear_depth((0.75f - key) * 4.0f) : 1.0f / key;
        return occluder >= limit;
    };
    // Outside the map (a spot light's back, past its cone) the edge's texels are read; kept
    // near the map so that the conversions to texel indices stay in range.
    const float x =
        std::clamp((c.x * inv_w * 0.5f + 0.5f) * float(size), -float(size), 2.0f * float(size));
    const float y =
        std::clamp((0.5f - c.y * inv_w * 0.5f) * float(size), -float(size), 2.0f * float(size));
    if (radius > 0.0f) {
        // A wide kernel on a receiver sloped to the light would find the receiver itself nearer
        // than p at its far taps: each tap is held to where its texel's ray meets p's plane
        // (receiver-plane depth), not to p's depth. Taps past the map's edge read the edge.
        const float tan_half = 0.5f * view.texel_scale * float(size);
        struct Tap {
            float occluder;  // 0: none
            float limit;
        };
        auto tap = [&](float dx, float dy) {
            const int tx = std::clamp(int(std::floor(x + dx)), 0, size - 1);
            const int ty = std::clamp(int(std::floor(y + dy)), 0, size - 1);
            const float key = view.keys[size_t(ty) * size_t(size) + size_t(tx)];
            const Vec3 ray =
                view.world_from_view *
                Vec3((2.0f * (float(tx) + 0.5f) / float(size) - 1.0f) * tan_half,
                     (1.0f - 2.0f * (float(ty) + 0.5f) / float(size)) * tan_half, -1.0f);
            const float facing = glm::dot(ray, n);
            float plane = depth;
            if (facing < 0.0f) plane = std::min(glm::dot(p - view.origin, n) / facing, view.far);
            float occluder = key > 0.0f ? 1.0f / key : 0.0f;
            // What is behind a one-sided light's plane blocks none of its light.
            if (glm::dot(ray * occluder, emitting) < 0.0f) occluder = 0.0f;
            return Tap{occluder, plane - view.texel_scale * plane * (kConstantBias + 1.0f)};
        };
        // Blockers: the map over the cone from p to the light, taken where it is a third of the
        // way from the light (a texel spans texel_scale radians).
        const float search =
            std::min(2.0f * radius / (depth * view.texel_scale), float(kMaxSoftTexels));
        float blockers = 0.0f;
        int found = 0;
        for (const Vec2& d : kSoftTaps) {
            const Tap t = tap(d.x * search, d.y * search);
            if (t.occluder > 0.0f && t.occluder < t.limit) {
                blockers += t.occluder;
                ++found;
            }
        }
        if (found == 0) return 1.0f;
        const float blocker = blockers / float(found);
        // The penumbra's half-width at p, in texels there: the disc seen past the blockers.
        const float penumbra =
            std::clamp(radius * (depth - blocker) / blocker / texel, 1.0f, float(kMaxSoftTexels));
        int lit_taps = 0;
        for (const Vec2& d : kSoftTaps) {
            const Tap t = tap(d.x * penumbra, d.y * penumbra);
            lit_taps += t.occluder == 0.0f || t.occluder >= t.limit;
        }
        return float(lit_taps) / float(kSoftTapCount);
    }
    if (filter_ == ShadowFilter::kHard)
        return lit(int(std::floor(x)), int(std::floor(y))) ? 1.0f : 0.0f;
    // Three by three bilinear taps, one texel apart: four by four texels, weighted.
    const float fx = x - 0.5f, fy = y - 0.5f;
    const int ix = int(std::floor(fx)), iy = int(std::floor(fy));
    const float tx = fx - float(ix), ty = fy - float(iy);
    const float wx[4] = {1.0f - tx, 1.0f, 1.0f, tx}, wy[4] = {1.0f - ty, 1.0f, 1.0f, ty};
    float lit_weight = 0.0f, shadowed_weight = 0.0f;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            (lit(ix - 1 + i, iy - 1 + j) ? lit_weight : shadowed_weight) += wx[i] * wy[j];
    // Wholly lit or wholly shadowed exactly, whatever the weights' rounding.
    if (shadowed_weight == 0.0f) return 1.0f;
    return lit_weight == 0.0f ? 0.0f : lit_weight / (lit_weight + shadowed_weight);
}

}  // namespace glint
