#include "visibility/debug_views.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

const Color kOpen(0.1f, 0.9f, 0.2f), kShut(0.95f, 0.1f, 0.1f), kUsed(1.0f, 0.55f, 0.0f),
    kUnused(0.2f, 0.4f, 1.0f), kZone(0.5f, 0.5f, 0.5f), kVisible(0.15f, 0.35f, 0.15f),
    kHidden(0.04f, 0.04f, 0.05f), kCamera(1.0f, 1.0f, 1.0f);

void blend(Image& image, int x, int y, Color c, float alpha) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    Color& p = image.at(x, y);
    p = (1.0f - alpha) * p + alpha * c;
}

// Fills a convex polygon given in pixels, with alpha.
void fill_convex(Image& image, const std::vector<Vec2>& poly, Color c, float alpha) {
    if (poly.size() < 3) return;
    Vec2 lo(kInfinity), hi(-kInfinity);
    for (Vec2 p : poly) lo = glm::min(lo, p), hi = glm::max(hi, p);
    float area = 0.0f;
    for (size_t i = 0; i < poly.size(); ++i) {
        Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        area += a.x * b.y - a.y * b.x;
    }
    const float sign = area >= 0.0f ? 1.0f : -1.0f;
    int x0 = std::max(0, int(std::floor(lo.x))), x1 = std::min(image.width - 1, int(hi.x));
    int y0 = std::max(0, int(std::floor(lo.y))), y1 = std::min(image.height - 1, int(hi.y));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            Vec2 q(float(x) + 0.5f, float(y) + 0.5f);
            bool inside = true;
            for (size_t i = 0; i < poly.size() && inside; ++i) {
                Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
                inside = sign * ((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) >= 0.0f;
            }
            if (inside) blend(image, x, y, c, alpha);
        }
}

void line(Image& image, Vec2 a, Vec2 b, Color c) {
    int steps = int(std::ceil(std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y)))) + 1;
    steps = std::min(steps, 1 << 14);
    for (int i = 0; i <= steps; ++i) {
        Vec2 p = glm::mix(a, b, float(i) / float(steps));
        blend(image, int(std::floor(p.x)), int(std::floor(p.y)), c, 1.0f);
    }
}

bool used(const VisibilityCuller& culler, uint32_t a) {
    const auto& chosen = culler.used_occluders();
    return std::find(chosen.begin(), chosen.end(), a) != chosen.end();
}

}  // namespace

void draw_level_overlay(Image& frame, const Camera& camera, const VisibilityLevel& level,
                        const VisibilityCuller& culler) {
    const float aspect = float(frame.width) / float(frame.height);
    const Mat4 view = camera.view_from_world(), clip = camera.clip_from_view(aspect);
    auto draw = [&](const std::vector<Vec3>& polygon, Color c) {
        // Clip against the near plane in view space, then project.
        std::vector<Vec3> in;
        for (Vec3 p : polygon) in.push_back(Vec3(view * Vec4(p, 1.0f)));
        std::vector<Vec3> out;
        const float near = -camera.near_clip;
        for (size_t i = 0; i < in.size(); ++i) {
            Vec3 a = in[i], b = in[(i + 1) % in.size()];
            bool a_in = a.z <= near, b_in = b.z <= near;
            if (a_in) out.push_back(a);
            if (a_in != b_in) out.push_back(a + (b - a) * ((near - a.z) / (b.z - a.z)));
        }
        std::vector<Vec2> screen;
        for (Vec3 v : out) {
            Vec4 h = clip * Vec4(v, 1.0f);
            screen.push_back(Vec2((h.x / h.w * 0.5f + 0.5f) * float(frame.width),
                                  (0.5f - h.y / h.w * 0.5f) * float(frame.height)));
        }
        fill_convex(frame, screen, c, 0.35f);
        for (size_t i = 0; i + 1 < screen.size() + 1 && screen.size() >= 2; ++i)
            line(frame, screen[i], screen[(i + 1) % screen.size()], c);
    };
    for (uint32_t a = 0; a < level.anti_portals.size(); ++a)
        draw(level.anti_portals[a].vertices, used(culler, a) ? kUsed : kUnused);
    for (const Portal& p : level.portals) draw(p.vertices, p.open ? kOpen : kShut);
}

Image level_map(const VisibilityLevel& level, const Camera& camera, float aspect,
                const VisibilityCuller& culler, int size) {
    Bounds3 bounds;
    for (const Zone& z : level.zones)
        for (const Bounds3& b : z.boxes) bounds.grow(b);
    bounds.grow(camera.eye());
    if (bounds.empty()) bounds.grow(Vec3(1.0f));
    const float width = std::max(bounds.max.x - bounds.min.x, 1e-3f),
                depth = std::max(bounds.max.z - bounds.min.z, 1e-3f);
    const float scale = float(size - 8) / std::max(width, depth);
    Image map(int(width * scale) + 8, int(depth * scale) + 8);
    auto to_map = [&](Vec3 p) {
        return Vec2(4.0f + (p.x - bounds.min.x) * scale, 4.0f + (p.z - bounds.min.z) * scale);
    };
    auto rectangle = [&](const Bounds3& b, Color c, bool filled) {
        Vec2 a = to_map(b.min), d = to_map(b.max), bb(d.x, a.y), cc(a.x, d.y);
        if (filled)
            fill_convex(map, {a, bb, d, cc}, c, 1.0f);
        else {
            line(map, a, bb, c);
            line(map, bb, d, c);
            line(map, d, cc, c);
            line(map, cc, a, c);
        }
    };
    // Zones filled largest first, so rooms show on top of the outdoors around them, and of rooms
    // stacked on floors, a visible one over hidden ones.
    const auto& visible = culler.visible_zones();
    std::vector<std::pair<const Bounds3*, bool>> boxes;
    for (size_t z = 0; z < level.zones.size(); ++z)
        for (const Bounds3& b : level.zones[z].boxes)
            boxes.push_back({&b, z < visible.size() && visible[z]});
    auto footprint = [](const Bounds3& b) { return (b.max.x - b.min.x) * (b.max.z - b.min.z); };
    std::stable_sort(boxes.begin(), boxes.end(), [&](const auto& a, const auto& b) {
        float fa = footprint(*a.first), fb = footprint(*b.first);
        return fa > fb || (fa == fb && !a.second && b.second);
    });
    for (const auto& [box, seen] : boxes) rectangle(*box, seen ? kVisible : kHidden, true);
    for (const Zone& z : level.zones)
        for (const Bounds3& b : z.boxes) rectangle(b, kZone, false);
    auto outline = [&](const std::vector<Vec3>& polygon, Color c) {
        for (size_t i = 0; i < polygon.size(); ++i)
            line(map, to_map(polygon[i]), to_map(polygon[(i + 1) % polygon.size()]), c);
    };
    for (uint32_t a = 0; a < level.anti_portals.size(); ++a)
        outline(level.anti_portals[a].vertices, used(culler, a) ? kUsed : kUnused);
    for (const Portal& p : level.portals) outline(p.vertices, p.open ? kOpen : kShut);
    // The camera and its horizontal field of view, a fifth of the map long.
    const Vec3 eye = camera.eye();
    const Mat4& m = camera.world_from_view;
    Vec3 forward = -Vec3(m[2]), right = Vec3(m[0]);
    forward.y = right.y = 0.0f;
    if (glm::length(forward) > 0.0f && glm::length(right) > 0.0f) {
        forward = glm::normalize(forward);
        right = glm::normalize(right);
        const float half =
            std::atan(std::tan(0.5f * glm::radians(camera.vertical_fov_degrees)) * aspect);
        const float reach = 0.2f * std::max(width, depth);
        for (float s : {-1.0f, 1.0f})
            line(map, to_map(eye),
                 to_map(eye + reach * (std::cos(half) * forward + s * std::sin(half) * right)),
                 kCamera);
    }
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            Vec2 p = to_map(eye);
            blend(map, int(p.x) + dx, int(p.y) + dy, kCamera, 1.0f);
        }
    return map;
}

}  // namespace glint
