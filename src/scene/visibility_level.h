#pragma once

#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/math.h"

namespace glint {

// An air-tight cell of a level: the union of its boxes.
struct Zone {
    std::string name;
    std::vector<Bounds3> boxes;
};

// Newell's vector of a polygon: twice its area along its normal. Every edge counts, so a
// collinear first three vertices cannot make it zero (as the cross product of two edges
// would); summed about the first vertex, so that a polygon far from the origin keeps its
// precision (products of coordinates 1e5 would cancel to nothing in float).
inline Vec3 newell_vector(const std::vector<Vec3>& p) {
    Vec3 normal(0.0f);
    for (size_t i = 1; i + 1 < p.size(); ++i) normal += glm::cross(p[i] - p[0], p[i + 1] - p[0]);
    return normal;
}

// The unit normal of a planar polygon.
inline Vec3 polygon_normal(const std::vector<Vec3>& p) { return glm::normalize(newell_vector(p)); }

// A convex planar window between two zones; a closed portal (a shut door) stops visibility.
struct Portal {
    std::string name;
    std::vector<Vec3> vertices;  // convex, planar, in order
    int32_t zones[2] = {-1, -1};
    bool open = true;
};

// A convex planar occluder (an occlusion plane inside a wall, a floor, a big object), two-sided:
// what lies entirely in its shadow seen from the eye is hidden, except through its holes (a
// stairwell in a floor). Owned by a zone, it is used only when that zone is visible.
struct AntiPortal {
    std::string name;
    std::vector<Vec3> vertices;
    std::vector<std::vector<Vec3>> holes;  // convex polygons in its plane
    int32_t zone = -1;                     // −1: owned by none, always a candidate
};

struct CameraPathPoint {
    Vec3 eye{0.0f};
    Vec3 look_at{0.0f, 0.0f, -1.0f};
};

// What the visibility culling of large levels reads (docs/scene-format.md, "Levels"); objects
// are assigned to the zones their bounds overlap when the culler is built.
struct VisibilityLevel {
    std::vector<Zone> zones;
    std::vector<Portal> portals;
    std::vector<AntiPortal> anti_portals;
    std::vector<CameraPathPoint> camera_path;  // for `glint walk`
};

}  // namespace glint
