#pragma once

#include <array>
#include <vector>

#include "core/bounds.h"
#include "core/math.h"

namespace glint {

// A plane as (n, d): the points with n·x + d ≥ 0 are inside. Culling volumes are
// intersections of such half-spaces.
inline float signed_distance(const Vec4& plane, Vec3 p) {
    return glm::dot(Vec3(plane), p) + plane.w;
}

// The plane through a, b, c, oriented so that `inside` is on its positive side; zero when the
// points are collinear.
inline Vec4 plane_through(Vec3 a, Vec3 b, Vec3 c, Vec3 inside) {
    Vec3 n = glm::cross(b - a, c - a);
    float length = glm::length(n);
    if (!(length > 0.0f)) return Vec4(0.0f);
    n /= length;
    Vec4 plane(n, -glm::dot(n, a));
    return signed_distance(plane, inside) < 0.0f ? -plane : plane;
}

// The box lies entirely on the negative side: outside the volume the plane bounds.
inline bool box_outside(const Vec4& plane, const Bounds3& b) {
    Vec3 farthest(plane.x >= 0.0f ? b.max.x : b.min.x, plane.y >= 0.0f ? b.max.y : b.min.y,
                  plane.z >= 0.0f ? b.max.z : b.min.z);
    return signed_distance(plane, farthest) < 0.0f;
}

// The box lies entirely on the positive side.
inline bool box_inside(const Vec4& plane, const Bounds3& b) {
    Vec3 nearest(plane.x >= 0.0f ? b.min.x : b.max.x, plane.y >= 0.0f ? b.min.y : b.max.y,
                 plane.z >= 0.0f ? b.min.z : b.max.z);
    return signed_distance(plane, nearest) >= 0.0f;
}

// The six planes of a view frustum, inside facing, from its clip-from-world matrix (Gribb and
// Hartmann's extraction, for OpenGL's −w ≤ x, y, z ≤ w): left, right, bottom, top, near, far.
inline std::array<Vec4, 6> frustum_planes(const Mat4& clip_from_world) {
    const Mat4 m = glm::transpose(clip_from_world);  // m[i] is row i
    std::array<Vec4, 6> planes = {m[3] + m[0], m[3] - m[0], m[3] + m[1],
                                  m[3] - m[1], m[3] + m[2], m[3] - m[2]};
    for (Vec4& p : planes) p /= glm::length(Vec3(p));
    return planes;
}

// Sutherland–Hodgman: the part of convex polygon `in` on the plane's positive side.
inline void clip_polygon(const std::vector<Vec3>& in, const Vec4& plane, std::vector<Vec3>& out) {
    out.clear();
    for (size_t i = 0; i < in.size(); ++i) {
        Vec3 a = in[i], b = in[(i + 1) % in.size()];
        float da = signed_distance(plane, a), db = signed_distance(plane, b);
        if (da >= 0.0f) out.push_back(a);
        if ((da >= 0.0f) != (db >= 0.0f)) out.push_back(a + (b - a) * (da / (da - db)));
    }
}

inline Vec3 polygon_centroid(const std::vector<Vec3>& p) {
    Vec3 sum(0.0f);
    for (Vec3 q : p) sum += q;
    return sum / float(p.size());
}

inline float polygon_area(const std::vector<Vec3>& p) {
    Vec3 normal(0.0f);
    for (size_t i = 0; i < p.size(); ++i) normal += glm::cross(p[i], p[(i + 1) % p.size()]);
    return 0.5f * glm::length(normal);
}

inline Bounds3 polygon_bounds(const std::vector<Vec3>& p) {
    Bounds3 b;
    for (Vec3 q : p) b.grow(q);
    return b;
}

}  // namespace glint
