#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/named_values.h"
#include "scene/camera.h"
#include "scene/scene.h"
#include "visibility/convex.h"
#include "visibility/occlusion_buffer.h"

namespace glint {

// How much culling a frame gets; each level includes the ones before it.
enum class CullLevel {
    kNone,
    kFrustum,    // object bounds against the view frustum
    kPortals,    // + the zones seen through open portals
    kOccluders,  // + the best few anti-portals' occlusion volumes, the occluders' depth buffer
    kAll,        // + what the fog hides completely
};

inline constexpr NamedValue<CullLevel> kCullLevelNames[] = {{"none", CullLevel::kNone},
                                                            {"frustum", CullLevel::kFrustum},
                                                            {"portals", CullLevel::kPortals},
                                                            {"occluders", CullLevel::kOccluders},
                                                            {"all", CullLevel::kAll}};

struct CullStageStats {
    uint64_t objects_tested = 0, objects_culled = 0;
    uint64_t triangles_tested = 0, triangles_culled = 0;
};

struct CullStats {
    bool camera_in_zone = false;
    bool traversal_overflow = false;  // too many portal paths: every zone was taken as visible
    uint32_t zones_visited = 0, portals_traversed = 0, occluders_used = 0;
    uint32_t depth_occluders = 0;  // objects drawn into the occlusion buffer
    uint64_t depth_texels = 0;     // texels they wrote
    CullStageStats frustum, fog, portals, occluders, depth;
    uint64_t objects_drawn = 0, triangles_drawn = 0;
    double milliseconds = 0.0;
};

// Conservative visibility for large levels (scene.level): what could be seen from a camera,
// never hiding anything that is.
//
// Objects are assigned to every zone their world bounds overlap, static ones once, dynamic ones
// (Instance::dynamic) every frame. A frame finds the zones containing the eye (none: every zone
// is visible) and walks the portal graph from them: an open portal that survives the current
// frustum (clipped to it) narrows it to the planes through the eye and the clipped edges plus
// the portal's own plane, and the walk continues into the zone behind; a closed portal, a
// portal already on the path (a loop) and one clipped to nothing stop it, and an eye over a
// portal nearer its plane than the near plane's corners (or in its plane, within rounding)
// goes through without clipping (planes through an eye in the portal's plane are degenerate).
// Then the `max_occluders` anti-portals with the largest projected area among those in the
// view (and in a visible zone, if owned), each but the first unless the larger ones chosen
// hide it, cast occlusion volumes — the planes through the eye and their edges plus their own
// plane, minus the pyramids through their holes — that hide the objects and portals entirely
// inside. An anti-portal nearer the eye than the near plane's
// corners is not used: the near plane may cut away the wall it stands for.
// Last, the occlusion buffer (occlusion_buffer.h): the `max_depth_occluders` objects left to
// draw that look largest from the eye, of those that make good occluders (opaque boxes, and
// opaque meshes of few triangles), are drawn into a small depth buffer, and every object left
// is tested against it; perspective cameras only, and only when more than 20,000 triangles or
// 128 objects are left to draw (fewer cost the rasterizer about what the stage would). The
// occluders are objects
// the frame draws (or ones the buffer hides behind such objects), so what hides an object is on
// screen.
//
// All of it is camera-relative and in double (convex.h); tolerances follow each polygon's own
// size and magnitude (rounding_tolerance), never the scene's extent.
// Fog that reaches full opacity (linear end; exp and exp² at transmittance 1/512) hides what
// lies entirely beyond, by true distance from the eye (view depth for view-depth fog), where
// the background shows the fog's colour (fogged, or of that colour) and not something else.
//
// Plane storage is kept from frame to frame: a frame allocates nothing once the pools have
// grown. The scene must outlive the culler; dynamic instances may move between frames.
class VisibilityCuller {
  public:
    VisibilityCuller(const Scene& scene, std::vector<uint32_t> triangles_per_instance,
                     int max_occluders = 4, int max_depth_occluders = 128);

    // 1 for every instance to draw; valid until the next call.
    const std::vector<uint8_t>& cull(const Camera& camera, float aspect, CullLevel level,
                                     CullStats* stats = nullptr);

    // Of the last frame: which zones were found visible, which anti-portals were used.
    const std::vector<uint8_t>& visible_zones() const { return zone_visible_; }
    const std::vector<uint32_t>& used_occluders() const { return chosen_; }
    // The last frame's occluders drawn into the occlusion buffer, and the buffer (the last frame
    // that had any drew it).
    const OcclusionBuffer& depth_buffer() const { return depth_buffer_; }
    const std::vector<uint32_t>& depth_occluders() const { return depth_chosen_; }

  private:
    struct FrustumRef {
        uint32_t first, count;  // planes in planes_
    };
    struct Occluder {
        uint32_t first, count;              // the volume's planes in occluder_planes_
        uint32_t holes_first, holes_count;  // in hole_ranges_
    };

    void assign_zones(size_t instance);
    void walk(int32_t zone, FrustumRef frustum, int depth, bool use_occluders);
    void find_visible_zones(bool use_occluders);
    void choose_occluders(bool zones_known);
    bool occluded(const DBox& box) const;
    bool in_visible_zone_frustum(size_t instance, const DBox& box) const;
    bool eye_over_portal(uint32_t portal, double margin) const;
    void evaluate(size_t instance, bool through_zones);
    bool can_occlude(const Instance& instance) const;
    void collect_occluder_faces(const Instance& instance);
    void draw_occluder_surfaces();
    void occlude_by_depth(const Camera& camera, double aspect);

    const Scene& scene_;
    const VisibilityLevel& level_;
    std::vector<uint32_t> triangles_;
    int max_occluders_, max_depth_occluders_;
    std::vector<uint8_t> occluder_shape_;  // per instance: may be drawn into the depth buffer
    std::vector<Bounds3> bounds_;          // world bounds per instance (empty: unbounded, a plane)
    std::vector<uint8_t> unbounded_;
    std::vector<std::vector<int32_t>> instance_zones_;
    std::vector<std::vector<uint32_t>> zone_instances_;  // static instances per zone
    std::vector<uint32_t> free_instances_;               // static, bounded, in no zone
    std::vector<uint32_t> dynamic_, unbounded_list_;
    uint64_t zoned_objects_ = 0, zoned_triangles_ = 0;
    std::vector<std::vector<uint32_t>> zone_anti_portals_;
    std::vector<uint32_t> free_anti_portals_;
    std::vector<std::vector<uint32_t>> zone_portals_;
    // World planes, bounds and rounding tolerances (convex.h) of the portals and anti-portals.
    std::vector<HalfSpace> portal_planes_, anti_portal_planes_;
    std::vector<Bounds3> portal_bounds_;
    std::vector<double> portal_tolerance_, anti_portal_tolerance_;

    // Per frame, reused. Everything geometric is relative to the eye (convex.h).
    DVec3 eye_{0.0};
    double near_corner_ = 0.0;  // distance from the eye to its near plane's corners
    std::vector<uint8_t> draw_, zone_visible_, portal_on_path_;
    std::vector<HalfSpace> planes_;
    std::vector<std::pair<int32_t, FrustumRef>> zone_frustums_;
    std::vector<std::vector<DVec3>> clip_a_, clip_b_;  // per walk depth
    std::vector<DVec3> polygon_;
    std::vector<std::pair<double, uint32_t>> candidates_;
    std::vector<uint32_t> chosen_, depth_chosen_;
    OcclusionBuffer depth_buffer_;
    struct FaceEdge {
        Vec3 lo, hi;  // its corners, ordered
        uint32_t face, edge;
        bool forward;  // the face runs from lo to hi
    };
    std::vector<OccluderFace> occluder_faces_;              // the first faces_used_ this frame
    std::vector<std::vector<Vec3>> occluder_face_corners_;  // their world corners
    std::vector<uint8_t> occluder_face_front_;              // and whether they face the eye
    uint32_t faces_used_ = 0;
    std::vector<Vec3> occluder_world_;
    std::vector<FaceEdge> edge_ends_;
    std::vector<uint32_t> surface_of_;
    std::vector<std::pair<uint32_t, uint32_t>> surface_faces_;
    std::vector<const OccluderFace*> surface_list_;
    std::vector<Occluder> occluders_;
    std::vector<HalfSpace> occluder_planes_;
    std::vector<std::pair<uint32_t, uint32_t>> hole_ranges_;  // planes of each hole pyramid
    std::vector<uint32_t> seen_, anti_portal_seen_;           // the last frame that looked at each
    uint32_t frame_ = 0;
    float fog_horizon_ = kInfinity;
    uint32_t steps_ = 0;
    bool overflow_ = false;
    CullStats* stats_ = nullptr;
};

}  // namespace glint
