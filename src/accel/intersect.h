#pragma once

#include "accel/shape_hit.h"
#include "core/frame.h"
#include "core/ray.h"
#include "scene/shapes.h"

// Ray–shape intersection in object space. Each routine returns true and fills `hit` when the ray
// meets the shape at t in (ray.t_min, ray.t_max); both faces are reported (culling back faces is
// a material decision, made by the caller).

namespace glint {

// Per-ray set-up of the watertight ray–triangle test (Woop, Benthin and Wald, JCGT 2013): the
// ray's dominant axis becomes z and a shear makes the direction (0, 0, 1), so the edge tests of
// neighbouring triangles use bit-identical values on a shared edge and no ray slips through.
struct WatertightRay {
    Vec3 origin;
    int kx, ky, kz;
    float shear_x, shear_y, shear_z;
    float t_min, t_max;

    GLINT_HD explicit WatertightRay(const Ray& ray)
        : origin(ray.origin), t_min(ray.t_min), t_max(ray.t_max) {
        Vec3 d = ray.direction;
        kz = max_axis(glm::abs(d));
        kx = kz == 2 ? 0 : kz + 1;
        ky = kx == 2 ? 0 : kx + 1;
        if (d[kz] < 0.0f) {
            int tmp = kx;
            kx = ky;
            ky = tmp;
        }
        shear_x = d[kx] / d[kz];
        shear_y = d[ky] / d[kz];
        shear_z = 1.0f / d[kz];
    }
};

// Hit when the ray meets the triangle at t in (t_min, t_max); `hit.uv` holds the barycentrics
// (u, v) of p1 and p2, and the geometric normal is (p1 − p0) × (p2 − p0).
GLINT_HD inline bool intersect_triangle(const WatertightRay& r, Vec3 p0, Vec3 p1, Vec3 p2,
                                        ShapeHit& hit) {
    Vec3 a = p0 - r.origin, b = p1 - r.origin, c = p2 - r.origin;
    float ax = a[r.kx] - r.shear_x * a[r.kz], ay = a[r.ky] - r.shear_y * a[r.kz];
    float bx = b[r.kx] - r.shear_x * b[r.kz], by = b[r.ky] - r.shear_y * b[r.kz];
    float cx = c[r.kx] - r.shear_x * c[r.kz], cy = c[r.ky] - r.shear_y * c[r.kz];
    float u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
    // An edge exactly through the ray: decide in double precision so the neighbour agrees.
    if (u == 0.0f || v == 0.0f || w == 0.0f) {
        u = float(double(cx) * double(by) - double(cy) * double(bx));
        v = float(double(ax) * double(cy) - double(ay) * double(cx));
        w = float(double(bx) * double(ay) - double(by) * double(ax));
    }
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
    float det = u + v + w;
    if (det == 0.0f || !std::isfinite(det)) return false;
    float t_scaled =
        u * (r.shear_z * a[r.kz]) + v * (r.shear_z * b[r.kz]) + w * (r.shear_z * c[r.kz]);
    float t = t_scaled / det;
    if (!(t > r.t_min && t < r.t_max)) return false;
    hit.t = t;
    hit.uv = Vec2(v / det, w / det);
    hit.geometric_normal = glm::cross(p1 - p0, p2 - p0);
    return true;
}

GLINT_HD inline bool intersect_triangle(const Ray& ray, Vec3 p0, Vec3 p1, Vec3 p2, ShapeHit& hit) {
    return intersect_triangle(WatertightRay(ray), p0, p1, p2, hit);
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
