#include "visibility/culler.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "visibility/convex.h"

namespace glint {

namespace {

// Portal paths walked per frame before giving up (every zone then counts as visible).
constexpr uint32_t kMaxWalkSteps = 1 << 16;
constexpr int kMaxWalkDepth = 256;

Bounds3 world_bounds(const Scene& scene, const Instance& inst) {
    Bounds3 local = scene.object_bounds(inst), world;
    for (int i = 0; i < 8; ++i) world.grow(inst.world_from_object.point(local.corner(i)));
    return world;
}

bool overlaps(const Bounds3& a, const Bounds3& b) {
    return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
           a.min.z <= b.max.z && b.min.z <= a.max.z;
}

bool contains(const Bounds3& b, Vec3 p) {
    return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y && p.z >= b.min.z &&
           p.z <= b.max.z;
}

// The distance beyond which the scene's fog hides everything, in its own measure (range or
// view depth); infinite when it never does or measures something else.
float fog_horizon(const FogSettings& fog) {
    if (fog.distance != FogDistance::kRange && fog.distance != FogDistance::kViewDepth)
        return kInfinity;
    const float ln512 = std::log(512.0f);
    switch (fog.mode) {
        case FogMode::kLinear:
            return fog.end > fog.start ? fog.end : kInfinity;
        case FogMode::kExp:
            return fog.density > 0.0f ? ln512 / fog.density : kInfinity;
        case FogMode::kExp2:
            return fog.density > 0.0f ? std::sqrt(ln512) / fog.density : kInfinity;
        case FogMode::kNone:
            break;
    }
    return kInfinity;
}

// Fog may hide an object only where what shows in its place, the background, is the fog's colour
// too: fogged itself, or a constant background of that colour. An unfogged background of
// another colour (or a map) would show through where the fogged object was.
bool background_is_fog(const Scene& scene) {
    return scene.fog.apply_to_background ||
           (!scene.environment.has_map() && scene.background == scene.fog.color);
}

float distance_to_box(Vec3 p, const Bounds3& b) {
    Vec3 nearest = glm::clamp(p, b.min, b.max);
    return glm::length(nearest - p);
}

void count(CullStageStats& stage, uint32_t triangles, bool culled) {
    ++stage.objects_tested;
    stage.triangles_tested += triangles;
    if (culled) {
        ++stage.objects_culled;
        stage.triangles_culled += triangles;
    }
}

}  // namespace

VisibilityCuller::VisibilityCuller(const Scene& scene, std::vector<uint32_t> triangles_per_instance,
                                   int max_occluders)
    : scene_(scene),
      level_(scene.level),
      triangles_(std::move(triangles_per_instance)),
      max_occluders_(max_occluders) {
    const size_t n = scene.instances.size();
    triangles_.resize(n, 0);
    bounds_.resize(n);
    unbounded_.assign(n, 0);
    instance_zones_.resize(n);
    zone_instances_.resize(level_.zones.size());
    for (uint32_t i = 0; i < n; ++i) {
        unbounded_[i] = scene.instances[i].kind == ShapeKind::kPlane;
        if (unbounded_[i]) {
            unbounded_list_.push_back(i);
            continue;
        }
        assign_zones(i);
        if (scene.instances[i].dynamic) {
            dynamic_.push_back(i);
        } else if (instance_zones_[i].empty()) {
            free_instances_.push_back(i);
        } else {
            for (int32_t z : instance_zones_[i]) zone_instances_[size_t(z)].push_back(i);
            ++zoned_objects_;
            zoned_triangles_ += triangles_[i];
        }
    }
    seen_.assign(n, 0);
    // Anti-portals by the zones they lie in (an owned one in its owner only): a frame looks
    // only at those of the visible zones and those in none.
    zone_anti_portals_.resize(level_.zones.size());
    for (uint32_t a = 0; a < level_.anti_portals.size(); ++a) {
        const AntiPortal& occluder = level_.anti_portals[a];
        if (occluder.zone >= 0) {
            zone_anti_portals_[size_t(occluder.zone)].push_back(a);
            continue;
        }
        const Bounds3 box = polygon_bounds(occluder.vertices);
        bool placed = false;
        for (size_t z = 0; z < level_.zones.size(); ++z)
            for (const Bounds3& zone_box : level_.zones[z].boxes)
                if (overlaps(box, zone_box)) {
                    zone_anti_portals_[z].push_back(a);
                    placed = true;
                    break;
                }
        if (!placed) free_anti_portals_.push_back(a);
    }
    anti_portal_seen_.assign(level_.anti_portals.size(), 0);
    zone_portals_.resize(level_.zones.size());
    Bounds3 everything = scene.finite_bounds();
    float size = everything.empty() ? 1.0f : glm::length(everything.extent());
    for (uint32_t p = 0; p < level_.portals.size(); ++p) {
        const Portal& portal = level_.portals[p];
        zone_portals_[size_t(portal.zones[0])].push_back(p);
        zone_portals_[size_t(portal.zones[1])].push_back(p);
        const std::vector<Vec3>& v = portal.vertices;
        const Vec3 normal = polygon_normal(v);
        portal_planes_.push_back(Vec4(normal, -glm::dot(normal, v[0])));
    }
    // Rounding of plane equations far from the origin: a margin no culling test comes within.
    portal_epsilon_ = 1e-5f * size;
    zone_visible_.assign(level_.zones.size(), 0);
    portal_on_path_.assign(level_.portals.size(), 0);
    clip_a_.resize(kMaxWalkDepth + 1);
    clip_b_.resize(kMaxWalkDepth + 1);
}

void VisibilityCuller::assign_zones(size_t i) {
    bounds_[i] = world_bounds(scene_, scene_.instances[i]);
    instance_zones_[i].clear();
    for (size_t z = 0; z < level_.zones.size(); ++z)
        for (const Bounds3& box : level_.zones[z].boxes)
            if (overlaps(bounds_[i], box)) {
                instance_zones_[i].push_back(int32_t(z));
                break;
            }
}

void VisibilityCuller::walk(int32_t zone, FrustumRef frustum, int depth, bool use_occluders) {
    if (!zone_visible_[size_t(zone)]) {
        zone_visible_[size_t(zone)] = 1;
        if (stats_) ++stats_->zones_visited;
    }
    zone_frustums_.push_back({zone, frustum});
    if (++steps_ > kMaxWalkSteps || depth >= kMaxWalkDepth) {
        overflow_ = true;
        return;
    }
    for (uint32_t p : zone_portals_[size_t(zone)]) {
        const Portal& portal = level_.portals[p];
        if (!portal.open || portal_on_path_[p]) continue;
        const int32_t other = portal.zones[0] == zone ? portal.zones[1] : portal.zones[0];
        if (use_occluders && polygon_occluded(portal.vertices)) continue;
        const Vec4& plane = portal_planes_[p];
        const float eye_distance = signed_distance(plane, eye_);
        const bool near_plane = std::fabs(eye_distance) <= near_corner_;
        const bool in_doorway = near_plane && eye_over_portal(p);
        // An eye in the plane beside the portal sees it edge-on: nothing through it.
        if (near_plane && !in_doorway && std::fabs(eye_distance) <= portal_epsilon_) continue;
        FrustumRef next = frustum;
        if (!in_doorway) {
            // Clip the portal to the frustum; an empty or edge-on remainder shows nothing.
            std::vector<Vec3>& clipped = clip_a_[size_t(depth)];
            std::vector<Vec3>& scratch = clip_b_[size_t(depth)];
            clipped = portal.vertices;
            for (uint32_t k = 0; k < frustum.count && clipped.size() >= 3; ++k) {
                clip_polygon(clipped, planes_[frustum.first + k], scratch);
                std::swap(clipped, scratch);
            }
            if (clipped.size() < 3 || polygon_area(clipped) <= 0.0f) continue;
            next.first = uint32_t(planes_.size());
            const Vec3 centre = polygon_centroid(clipped);
            for (size_t k = 0; k < clipped.size(); ++k) {
                Vec4 side =
                    plane_through(eye_, clipped[k], clipped[(k + 1) % clipped.size()], centre);
                if (side == Vec4(0.0f)) continue;  // an edge pointing at the eye
                planes_.push_back(side);
            }
            // Beyond the portal: the eye's side of its plane is not the next zone's.
            Vec4 beyond = eye_distance > 0.0f ? -plane : plane;
            beyond.w += portal_epsilon_;  // keep what touches the portal
            planes_.push_back(beyond);
            next.count = uint32_t(planes_.size()) - next.first;
            if (next.count < 4) continue;
        }
        // else: the eye is in the doorway; planes through it and the portal's edges would be
        // degenerate, so the walk goes on with the frustum it has.
        if (stats_) ++stats_->portals_traversed;
        portal_on_path_[p] = 1;
        walk(other, next, depth + 1, use_occluders);
        portal_on_path_[p] = 0;
    }
}

void VisibilityCuller::find_visible_zones(bool use_occluders) {
    std::fill(zone_visible_.begin(), zone_visible_.end(), uint8_t(0));
    zone_frustums_.clear();
    planes_.resize(6);  // the view frustum stays at the front of the pool
    steps_ = 0;
    overflow_ = false;
    bool inside = false;
    for (size_t z = 0; z < level_.zones.size(); ++z)
        for (const Bounds3& box : level_.zones[z].boxes)
            if (contains(box, eye_)) {
                inside = true;
                walk(int32_t(z), FrustumRef{0, 6}, 0, use_occluders);
                break;
            }
    if (stats_) stats_->camera_in_zone = inside;
    if (!inside || overflow_) {  // conservative: every zone, through the whole view
        zone_frustums_.clear();
        for (size_t z = 0; z < level_.zones.size(); ++z) {
            zone_visible_[z] = 1;
            zone_frustums_.push_back({int32_t(z), FrustumRef{0, 6}});
        }
        if (stats_) {
            stats_->zones_visited = uint32_t(level_.zones.size());
            stats_->traversal_overflow = overflow_;
        }
    }
}

void VisibilityCuller::choose_occluders(bool zones_known) {
    candidates_.clear();
    chosen_.clear();
    occluders_.clear();
    occluder_planes_.clear();
    hole_ranges_.clear();
    auto consider = [&](uint32_t a) {
        if (anti_portal_seen_[a] == frame_) return;
        anti_portal_seen_[a] = frame_;
        const AntiPortal& occluder = level_.anti_portals[a];
        const Bounds3 box = polygon_bounds(occluder.vertices);
        bool outside = false;
        for (int k = 0; k < 6 && !outside; ++k) outside = box_outside(planes_[size_t(k)], box);
        if (outside) return;
        const std::vector<Vec3>& v = occluder.vertices;
        const Vec3 normal = polygon_normal(v);
        Vec3 to_centre = polygon_centroid(v) - eye_;
        float d2 = glm::dot(to_centre, to_centre);
        float facing = std::fabs(glm::dot(normal, to_centre)) / std::sqrt(d2);
        if (std::fabs(glm::dot(normal, v[0] - eye_)) <= portal_epsilon_) return;  // edge-on
        candidates_.push_back({polygon_area(v) * facing / d2, a});
    };
    if (zones_known) {
        for (size_t z = 0; z < level_.zones.size(); ++z)
            if (zone_visible_[z])
                for (uint32_t a : zone_anti_portals_[z]) consider(a);
        for (uint32_t a : free_anti_portals_) consider(a);
    } else {
        for (uint32_t a = 0; a < level_.anti_portals.size(); ++a)
            if (level_.anti_portals[a].zone < 0) consider(a);
    }
    const size_t keep = std::min(candidates_.size(), size_t(std::max(0, max_occluders_)));
    std::partial_sort(candidates_.begin(), candidates_.begin() + ptrdiff_t(keep), candidates_.end(),
                      [](const auto& x, const auto& y) {
                          return x.first > y.first || (x.first == y.first && x.second < y.second);
                      });
    auto add_pyramid = [&](const std::vector<Vec3>& polygon) {
        const Vec3 centre = polygon_centroid(polygon);
        for (size_t k = 0; k < polygon.size(); ++k) {
            Vec4 side = plane_through(eye_, polygon[k], polygon[(k + 1) % polygon.size()], centre);
            if (side != Vec4(0.0f)) occluder_planes_.push_back(side);
        }
    };
    for (size_t c = 0; c < keep; ++c) {
        const AntiPortal& a = level_.anti_portals[candidates_[c].second];
        chosen_.push_back(candidates_[c].second);
        Occluder o;
        o.first = uint32_t(occluder_planes_.size());
        add_pyramid(a.vertices);
        const std::vector<Vec3>& v = a.vertices;
        const Vec3 normal = polygon_normal(v);
        Vec4 own(normal, -glm::dot(normal, v[0]));
        if (signed_distance(own, eye_) > 0.0f) own = -own;  // inside: behind it, seen from the eye
        own.w -= portal_epsilon_;  // and strictly behind: the occluder's own surface stays
        occluder_planes_.push_back(own);
        o.count = uint32_t(occluder_planes_.size()) - o.first;
        o.holes_first = uint32_t(hole_ranges_.size());
        for (const std::vector<Vec3>& hole : a.holes) {
            uint32_t first = uint32_t(occluder_planes_.size());
            add_pyramid(hole);
            hole_ranges_.push_back({first, uint32_t(occluder_planes_.size()) - first});
        }
        o.holes_count = uint32_t(hole_ranges_.size()) - o.holes_first;
        occluders_.push_back(o);
    }
    if (stats_) stats_->occluders_used = uint32_t(occluders_.size());
}

bool VisibilityCuller::occluded(const Bounds3& box) const {
    for (const Occluder& o : occluders_) {
        bool inside = true;
        for (uint32_t k = 0; k < o.count && inside; ++k)
            inside = box_inside(occluder_planes_[o.first + k], box);
        if (!inside) continue;
        bool through_hole = false;  // unless the box is wholly outside every hole's pyramid
        for (uint32_t h = 0; h < o.holes_count && !through_hole; ++h) {
            auto [first, count] = hole_ranges_[o.holes_first + h];
            bool outside = false;
            for (uint32_t k = 0; k < count && !outside; ++k)
                outside = box_outside(occluder_planes_[first + k], box);
            through_hole = !outside;
        }
        if (!through_hole) return true;
    }
    return false;
}

// Through its bounding box: a box inside the (convex) volume has the polygon inside too.
bool VisibilityCuller::polygon_occluded(const std::vector<Vec3>& polygon) const {
    return occluded(polygon_bounds(polygon));
}

// Whether the eye, dropped onto the portal's plane, lies within the portal widened by the
// near plane's reach.
bool VisibilityCuller::eye_over_portal(uint32_t p) const {
    const std::vector<Vec3>& v = level_.portals[p].vertices;
    const Vec3 normal(portal_planes_[p]);
    for (size_t k = 0; k < v.size(); ++k) {
        Vec3 edge = v[(k + 1) % v.size()] - v[k];
        Vec3 inward = glm::normalize(glm::cross(normal, edge));  // the polygon winds about normal
        if (glm::dot(eye_ - v[k], inward) < -near_corner_) return false;
    }
    return true;
}

bool VisibilityCuller::in_visible_zone_frustum(size_t i) const {
    const Bounds3& box = bounds_[i];
    for (const auto& [zone, frustum] : zone_frustums_) {
        if (std::find(instance_zones_[i].begin(), instance_zones_[i].end(), zone) ==
            instance_zones_[i].end())
            continue;
        bool outside = false;
        for (uint32_t k = 0; k < frustum.count && !outside; ++k)
            outside = box_outside(planes_[frustum.first + k], box);
        if (!outside) return true;
    }
    return false;
}

// One object's verdict for this frame, each stage counted in the statistics.
void VisibilityCuller::evaluate(size_t i, bool through_zones) {
    const Bounds3& box = bounds_[i];
    const uint32_t tris = triangles_[i];
    bool culled = false;
    for (int k = 0; k < 6 && !culled; ++k) culled = box_outside(planes_[size_t(k)], box);
    count(stats_->frustum, tris, culled);
    if (!culled && std::isfinite(fog_horizon_)) {
        float d = kInfinity;
        if (scene_.fog.distance == FogDistance::kViewDepth)
            for (int c = 0; c < 8; ++c)
                d = std::min(d, -Vec3(view_from_world_ * Vec4(box.corner(c), 1.0f)).z);
        else
            d = distance_to_box(eye_, box);
        culled = d >= fog_horizon_;
        count(stats_->fog, tris, culled);
    }
    if (!culled && through_zones) {
        culled = !in_visible_zone_frustum(i);
        count(stats_->portals, tris, culled);
    }
    if (!culled && !occluders_.empty()) {
        culled = occluded(box);
        count(stats_->occluders, tris, culled);
    }
    draw_[i] = culled ? 0 : 1;
}

const std::vector<uint8_t>& VisibilityCuller::cull(const Camera& camera, float aspect,
                                                   CullLevel level, CullStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    CullStats local;
    stats_ = stats ? stats : &local;
    *stats_ = CullStats{};
    const size_t n = scene_.instances.size();
    chosen_.clear();
    occluders_.clear();
    std::fill(zone_visible_.begin(), zone_visible_.end(), uint8_t(1));
    eye_ = camera.eye();
    for (uint32_t i : dynamic_) assign_zones(i);
    draw_.assign(n, level == CullLevel::kNone ? 1 : 0);
    if (level != CullLevel::kNone) {
        ++frame_;
        for (uint32_t i : unbounded_list_) draw_[i] = 1;
        view_from_world_ = camera.view_from_world();
        const std::array<Vec4, 6> view =
            frustum_planes(camera.clip_from_view(aspect) * view_from_world_);
        planes_.assign(view.begin(), view.end());
        // An eye nearer a portal's plane than the near plane's corners could see past a
        // clipped portal: such portals are passed through unclipped.
        const float t = std::tan(0.5f * glm::radians(camera.vertical_fov_degrees));
        near_corner_ =
            camera.near_clip * std::sqrt(1.0f + t * t * (1.0f + aspect * aspect)) + portal_epsilon_;
        const bool zones = level >= CullLevel::kPortals && !level_.zones.empty();
        if (zones) find_visible_zones(false);
        const bool through_zones = zones && stats_->camera_in_zone && !stats_->traversal_overflow;
        if (level >= CullLevel::kOccluders) {
            choose_occluders(through_zones);
            if (zones && !occluders_.empty()) find_visible_zones(true);
        }
        fog_horizon_ = level >= CullLevel::kAll && background_is_fog(scene_)
                           ? fog_horizon(scene_.fog)
                           : kInfinity;
        if (through_zones) {
            // Only the objects of visible zones are looked at; the rest are culled in bulk.
            uint64_t objects = 0, triangles = 0;
            for (size_t z = 0; z < level_.zones.size(); ++z) {
                if (!zone_visible_[z]) continue;
                for (uint32_t i : zone_instances_[z]) {
                    if (seen_[i] == frame_) continue;
                    seen_[i] = frame_;
                    ++objects;
                    triangles += triangles_[i];
                    evaluate(i, true);
                }
            }
            CullStageStats& portals = stats_->portals;
            portals.objects_tested += zoned_objects_ - objects;
            portals.objects_culled += zoned_objects_ - objects;
            portals.triangles_tested += zoned_triangles_ - triangles;
            portals.triangles_culled += zoned_triangles_ - triangles;
            for (uint32_t i : free_instances_) evaluate(i, false);
            for (uint32_t i : dynamic_) {
                bool any = instance_zones_[i].empty();
                for (int32_t z : instance_zones_[i]) any = any || zone_visible_[size_t(z)];
                if (any) {
                    evaluate(i, !instance_zones_[i].empty());
                } else {
                    count(stats_->portals, triangles_[i], true);
                }
            }
        } else {
            for (size_t i = 0; i < n; ++i)
                if (!unbounded_[i]) evaluate(i, false);
        }
    }
    for (size_t i = 0; i < n; ++i)
        if (draw_[i]) {
            ++stats_->objects_drawn;
            stats_->triangles_drawn += triangles_[i];
        }
    stats_->milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats_ = nullptr;
    return draw_;
}

}  // namespace glint
