#pragma once

#include "accel/shape_hit.h"
#include "core/ray.h"
#include "scene/shapes.h"

// Ray–shape intersection in object space. Each routine returns true and fills `hit` when the ray
// meets the shape at t in (ray.t_min, ray.t_max); both faces are reported (culling back faces is
// a material decision, made by the caller).

namespace glint {

// Möller–Trumbore on a triangle given as a corner and its two edges (e1 = p1 − p0, e2 = p2 − p0),
// so accelerators can store the edges; `hit.uv` holds the barycentrics (u, v) of p1 and p2, hit
// when u ≥ 0, v ≥ 0, u + v ≤ 1.
GLINT_HD inline bool intersect_triangle_edges(const Ray& ray, Vec3 p0, Vec3 e1, Vec3 e2,
                                              ShapeHit& hit) {
    Vec3 pvec = glm::cross(ray.direction, e2);
    float det = glm::dot(e1, pvec);
    if (det == 0.0f || !std::isfinite(det)) return false;
    float inv_det = 1.0f / det;
    Vec3 tvec = ray.origin - p0;
    float u = glm::dot(tvec, pvec) * inv_det;
    if (u < 0.0f || u > 1.0f) return false;
    Vec3 qvec = glm::cross(tvec, e1);
    float v = glm::dot(ray.direction, qvec) * inv_det;
    if (v < 0.0f || u + v > 1.0f) return false;
    float t = glm::dot(e2, qvec) * inv_det;
    if (!(t > ray.t_min && t < ray.t_max)) return false;
    hit.t = t;
    hit.uv = Vec2(u, v);
    hit.geometric_normal = glm::cross(e1, e2);
    return true;
}

GLINT_HD inline bool intersect_triangle(const Ray& ray, Vec3 p0, Vec3 p1, Vec3 p2, ShapeHit& hit) {
    return intersect_triangle_edges(ray, p0, p1 - p0, p2 - p0, hit);
}

GLINT_HD inline bool intersect_sphere(const Ray& ray, const Sphere& s, ShapeHit& hit) {
    // Solve |o + t·d − c|² = r² in the form that avoids cancellation (Hearn–Baker, as in
    // Ray Tracing Gems ch. 7): b' = (c − o)·d, and the discriminant from the perpendicular part.
    Vec3 oc = s.center - ray.origin;
    float a = glm::dot(ray.direction, ray.direction);
    float b = glm::dot(oc, ray.direction);
    Vec3 perpendicular = oc - (b / a) * ray.direction;
    float discriminant = a * (s.radius * s.radius - glm::dot(perpendicular, perpendicular));
    if (!(discriminant >= 0.0f)) return false;
    float root = std::sqrt(discriminant);
    float q = b + (b >= 0.0f ? root : -root);
    float t0 = glm::dot(oc, oc) - s.radius * s.radius;  // c/q form for the second root
    float near_t = q / a, far_t = (q != 0.0f) ? t0 / q : near_t;
    if (near_t > far_t) {
        float tmp = near_t;
        near_t = far_t;
        far_t = tmp;
    }
    float t = near_t > ray.t_min ? near_t : far_t;
    if (!(t > ray.t_min && t < ray.t_max)) return false;
    Vec3 n = ray.at(t) - s.center;
    hit.t = t;
    hit.geometric_normal = n;
    // Longitude u from the +x axis towards −z, latitude v from the south pole (−y) to the north.
    float phi = std::atan2(-n.z, n.x);
    hit.uv = Vec2((phi < 0.0f ? phi + 2.0f * kPi : phi) / (2.0f * kPi),
                  std::acos(glm::clamp(-n.y / s.radius, -1.0f, 1.0f)) / kPi);
    return true;
}

// Two axes spanning the plane perpendicular to unit n, for planar uv coordinates.
GLINT_HD inline void tangent_frame(Vec3 n, Vec3& tangent, Vec3& bitangent) {
    Vec3 helper = std::fabs(n.y) < 0.999f ? Vec3(0.0f, 1.0f, 0.0f) : Vec3(1.0f, 0.0f, 0.0f);
    tangent = glm::normalize(glm::cross(helper, n));
    bitangent = glm::cross(n, tangent);
}

// t = ((P1 − e)·n) / (d·n)
GLINT_HD inline bool intersect_plane(const Ray& ray, Vec3 point, Vec3 normal, float& t) {
    float denom = glm::dot(ray.direction, normal);
    if (denom == 0.0f) return false;
    t = glm::dot(point - ray.origin, normal) / denom;
    return t > ray.t_min && t < ray.t_max;
}

GLINT_HD inline bool intersect_plane(const Ray& ray, const Plane& plane, ShapeHit& hit) {
    float t;
    if (!intersect_plane(ray, plane.point, plane.normal, t)) return false;
    Vec3 tangent, bitangent;
    tangent_frame(plane.normal, tangent, bitangent);
    Vec3 local = ray.at(t) - plane.point;
    hit.t = t;
    hit.geometric_normal = plane.normal;
    hit.uv = Vec2(glm::dot(local, tangent), glm::dot(local, bitangent));
    return true;
}

// Plane hit, then the even–odd crossing test in the projection that drops the normal's largest
// axis, so concave polygons work.
GLINT_HD inline bool intersect_polygon(const Ray& ray, const Polygon& polygon, const Vec3* vertices,
                                       ShapeHit& hit) {
    const Vec3* v = vertices + polygon.first_vertex;
    float t;
    if (!intersect_plane(ray, v[0], polygon.normal, t)) return false;
    Vec3 p = ray.at(t);
    int drop = max_axis(glm::abs(polygon.normal));
    int ax = drop == 0 ? 1 : 0, ay = drop == 2 ? 1 : 2;
    float px = p[ax], py = p[ay];
    bool inside = false;
    for (uint32_t i = 0, j = polygon.vertex_count - 1; i < polygon.vertex_count; j = i++) {
        float xi = v[i][ax], yi = v[i][ay], xj = v[j][ax], yj = v[j][ay];
        if ((yi > py) != (yj > py) && px < xi + (py - yi) * (xj - xi) / (yj - yi)) inside = !inside;
    }
    if (!inside) return false;
    Vec3 tangent, bitangent;
    tangent_frame(polygon.normal, tangent, bitangent);
    hit.t = t;
    hit.geometric_normal = polygon.normal;
    hit.uv = Vec2(glm::dot(p - v[0], tangent), glm::dot(p - v[0], bitangent));
    return true;
}

// Slabs. From outside the ray hits the entry face, from inside the exit face; the normal always
// points out of the box.
GLINT_HD inline bool intersect_box(const Ray& ray, const Box& box, ShapeHit& hit) {
    Vec3 inv = 1.0f / ray.direction;
    Vec3 t_lo = (box.min - ray.origin) * inv;
    Vec3 t_hi = (box.max - ray.origin) * inv;
    Vec3 t_near = glm::min(t_lo, t_hi), t_far = glm::max(t_lo, t_hi);
    // NaN (0·∞ for a ray in a face's plane) compares false, so it never wins max/min below.
    int near_axis = 0, far_axis = 0;
    float t0 = t_near.x, t1 = t_far.x;
    for (int a = 1; a < 3; ++a) {
        if (t_near[a] > t0) t0 = t_near[a], near_axis = a;
        if (t_far[a] < t1) t1 = t_far[a], far_axis = a;
    }
    if (!(t0 <= t1)) return false;
    bool from_outside = t0 > ray.t_min;
    float t = from_outside ? t0 : t1;
    int axis = from_outside ? near_axis : far_axis;
    if (!(t > ray.t_min && t < ray.t_max)) return false;
    Vec3 n(0.0f);
    Vec3 p = ray.at(t);
    n[axis] = (p[axis] > box.center_axis(axis)) ? 1.0f : -1.0f;
    hit.t = t;
    hit.geometric_normal = n;
    Vec3 local = (p - box.min) / (box.max - box.min);
    int u_axis = axis == 0 ? 2 : 0, v_axis = axis == 1 ? 2 : 1;
    hit.uv = Vec2(local[u_axis], local[v_axis]);
    return true;
}

}  // namespace glint
