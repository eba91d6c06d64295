#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "core/bounds.h"
#include "core/math.h"
#include "scene/camera.h"

namespace glint {

// Culling geometry is camera-relative and in double: the eye is the origin, so the planes
// through it have d = 0 exactly, and neither a level 1e5 from the world's origin nor a near
// plane 1e-4 from the eye loses the few bits that float positions there have left.
using DVec3 = glm::dvec3;

// A plane as (n, d): the points with n·x + d ≥ 0 are inside. Culling volumes are
// intersections of such half-spaces.
using HalfSpace = glm::dvec4;

struct DBox {
    DVec3 min, max;
};

inline DVec3 relative_to(Vec3 p, DVec3 origin) { return DVec3(p) - origin; }

inline DBox relative_to(const Bounds3& b, DVec3 origin) {
    return {DVec3(b.min) - origin, DVec3(b.max) - origin};
}

inline double signed_distance(const HalfSpace& plane, DVec3 p) {
    return glm::dot(DVec3(plane), p) + plane.w;
}

// The plane through the origin (the eye) and a, b, oriented so that `inside` is on its positive
// side; zero when the three are collinear.
inline HalfSpace plane_through_eye(DVec3 a, DVec3 b, DVec3 inside) {
    DVec3 n = glm::cross(a, b);
    const double length = glm::length(n);
    if (!(length > 0.0)) return HalfSpace(0.0);
    HalfSpace plane(n / length, 0.0);
    return signed_distance(plane, inside) < 0.0 ? -plane : plane;
}

// The box lies entirely on the negative side: outside the volume the plane bounds.
inline bool box_outside(const HalfSpace& plane, const DBox& b) {
    DVec3 farthest(plane.x >= 0.0 ? b.max.x : b.min.x, plane.y >= 0.0 ? b.max.y : b.min.y,
                   plane.z >= 0.0 ? b.max.z : b.min.z);
    return signed_distance(plane, farthest) < 0.0;
}

// The box lies entirely on the positive side.
inline bool box_inside(const HalfSpace& plane, const DBox& b) {
    DVec3 nearest(plane.x >= 0.0 ? b.min.x : b.max.x, plane.y >= 0.0 ? b.min.y : b.max.y,
                  plane.z >= 0.0 ? b.min.z : b.max.z);
    return signed_distance(plane, nearest) >= 0.0;
}

// The six planes of the camera's view volume, inside facing, camera-relative: left, right,
// bottom, top, near, far. Built from the camera's own numbers rather than extracted from its
// float clip matrix, whose far plane degenerates once far/near passes about 1e7.
inline std::array<HalfSpace, 6> camera_frustum(const Camera& camera, double aspect) {
    const double near = camera.near_clip, far = camera.far_clip;
    std::array<HalfSpace, 6> view;  // in view space, looking down −z
    if (camera.projection == Projection::kOrthographic) {
        const double h = 0.5 * double(camera.ortho_height), w = h * aspect;
        view = {HalfSpace(1, 0, 0, w),  HalfSpace(-1, 0, 0, w),     HalfSpace(0, 1, 0, h),
                HalfSpace(0, -1, 0, h), HalfSpace(0, 0, -1, -near), HalfSpace(0, 0, 1, far)};
    } else {
        const double t = std::tan(0.5 * glm::radians(double(camera.vertical_fov_degrees)));
        const double s = t * aspect;
        view = {HalfSpace(1, 0, -s, 0),  HalfSpace(-1, 0, -s, 0),    HalfSpace(0, 1, -t, 0),
                HalfSpace(0, -1, -t, 0), HalfSpace(0, 0, -1, -near), HalfSpace(0, 0, 1, far)};
    }
    // A plane maps by the inverse transpose of the point map; the camera-relative point map is
    // world_from_view without its translation.
    const glm::dmat3 rel_from_view(glm::dmat4(camera.world_from_view));
    const glm::dmat3 normal_map = glm::transpose(glm::inverse(rel_from_view));
    std::array<HalfSpace, 6> planes;
    for (size_t k = 0; k < 6; ++k) {
        const DVec3 n = normal_map * DVec3(view[k]);
        const double length = glm::length(n);
        planes[k] = HalfSpace(n / length, view[k].w / length);
    }
    return planes;
}

// How far the near plane's rectangle reaches from the eye: its corners' distance.
inline double near_plane_reach(const Camera& camera, double aspect) {
    const double near = camera.near_clip;
    if (camera.projection == Projection::kOrthographic) {
        const double h = 0.5 * double(camera.ortho_height), w = h * aspect;
        return std::sqrt(near * near + h * h + w * w);
    }
    const double t = std::tan(0.5 * glm::radians(double(camera.vertical_fov_degrees)));
    return near * std::sqrt(1.0 + t * t * (1.0 + aspect * aspect));
}

// Sutherland–Hodgman: the part of convex polygon `in` on the plane's positive side.
inline void clip_polygon(const std::vector<DVec3>& in, const HalfSpace& plane,
                         std::vector<DVec3>& out) {
    out.clear();
    for (size_t i = 0; i < in.size(); ++i) {
        DVec3 a = in[i], b = in[(i + 1) % in.size()];
        double da = signed_distance(plane, a), db = signed_distance(plane, b);
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
}

inline DVec3 polygon_centroid(const std::vector<DVec3>& p) {
    DVec3 sum(0.0);
    for (DVec3 q : p) sum += q;
    return sum / double(p.size());
}

// Newell's vector of the polygon (twice its area along its normal), about its first vertex so
// that its distance from the origin costs no precision.
inline DVec3 newell_vector(const std::vector<DVec3>& p) {
    DVec3 normal(0.0);
    for (size_t i = 1; i + 1 < p.size(); ++i) normal += glm::cross(p[i] - p[0], p[i + 1] - p[0]);
    return normal;
}

inline double polygon_area(const std::vector<DVec3>& p) {
    return 0.5 * glm::length(newell_vector(p));
}

inline DBox polygon_bounds(const std::vector<DVec3>& p) {
    DBox b{DVec3(INFINITY), DVec3(-INFINITY)};
    for (DVec3 q : p) {
        b.min = glm::min(b.min, q);
        b.max = glm::max(b.max, q);
    }
    return b;
}

inline Bounds3 polygon_bounds(const std::vector<Vec3>& p) {
    Bounds3 b;
    for (Vec3 q : p) b.grow(q);
    return b;
}

// A world polygon's plane in double (unit normal winding about it, world d).
inline HalfSpace polygon_plane(const std::vector<Vec3>& v) {
    std::vector<DVec3> p(v.begin(), v.end());
    const DVec3 n = glm::normalize(newell_vector(p));
    return HalfSpace(n, -glm::dot(n, p[0]));
}

// The same plane with the origin moved to `eye`.
inline HalfSpace relative_to(const HalfSpace& world, DVec3 eye) {
    return HalfSpace(DVec3(world), world.w + glm::dot(DVec3(world), eye));
}

// How far rounding can move a float polygon, or a float box computed near it, off its place:
// a few units in the last place of its largest coordinate, and a millionth of its own size.
// It follows the polygon's own magnitude and size, never the scene's extent.
inline double rounding_tolerance(const std::vector<Vec3>& v) {
    double magnitude = 0.0;
    Bounds3 box;
    for (Vec3 p : v) {
        magnitude = std::max(
            {magnitude, double(std::fabs(p.x)), double(std::fabs(p.y)), double(std::fabs(p.z))});
        box.grow(p);
    }
    return std::ldexp(magnitude, -20) + 1e-6 * double(glm::length(box.extent()));
}

}  // namespace glint
