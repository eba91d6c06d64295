#include "scene/triangulate.h"

namespace glint {

Vec3 polygon_normal(const std::vector<Vec3>& v) {
    Vec3 n(0.0f);
    for (size_t i = 0; i < v.size(); ++i) {
        Vec3 a = v[i], b = v[(i + 1) % v.size()];
        n += Vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    float len = glm::length(n);
    return len > 0.0f ? n / len : Vec3(0.0f);
}

namespace {

float cross2(Vec2 a, Vec2 b, Vec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool inside_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
    return cross2(a, b, p) >= 0.0f && cross2(b, c, p) >= 0.0f && cross2(c, a, p) >= 0.0f;
}

}  // namespace

std::vector<uint32_t> triangulate_polygon(const std::vector<Vec3>& vertices, Vec3 normal) {
    const size_t n = vertices.size();
    std::vector<uint32_t> out;
    if (n < 3) return out;
    out.reserve(3 * (n - 2));
    if (n == 3 || glm::dot(normal, normal) == 0.0f) {
        for (uint32_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {0u, i, i + 1});
        return out;
    }
    // Project onto the plane so that counter-clockwise about the normal stays counter-clockwise.
    Vec3 u = glm::normalize(glm::abs(normal.x) > 0.9f ? glm::cross(normal, Vec3(0, 1, 0))
                                                      : glm::cross(normal, Vec3(1, 0, 0)));
    Vec3 w = glm::cross(normal, u);
    std::vector<Vec2> p(n);
    for (size_t i = 0; i < n; ++i) p[i] = Vec2(glm::dot(vertices[i], u), glm::dot(vertices[i], w));

    std::vector<uint32_t> remaining(n);
    for (uint32_t i = 0; i < n; ++i) remaining[i] = i;
    size_t guard = 0;
    while (remaining.size() > 3 && guard < 2 * n * n) {
        const size_t m = remaining.size();
        bool clipped = false;
        for (size_t i = 0; i < m && !clipped; ++i) {
            uint32_t a = remaining[(i + m - 1) % m], b = remaining[i], c = remaining[(i + 1) % m];
            if (cross2(p[a], p[b], p[c]) <= 0.0f) continue;  // reflex or flat corner
            bool ear = true;
            for (uint32_t q : remaining)
                if (q != a && q != b && q != c && inside_triangle(p[q], p[a], p[b], p[c])) {
                    ear = false;
                    break;
                }
            if (!ear) continue;
            out.insert(out.end(), {a, b, c});
            remaining.erase(remaining.begin() + std::ptrdiff_t(i));
            clipped = true;
        }
        ++guard;
        if (!clipped) break;
    }
    // What is left (a triangle, or a degenerate remainder no ear could be cut from) as a fan.
    for (size_t i = 1; i + 1 < remaining.size(); ++i)
        out.insert(out.end(), {remaining[0], remaining[i], remaining[i + 1]});
    return out;
}

}  // namespace glint
