#include "visibility/culler.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"

namespace glint {

namespace {

// Portal paths walked per frame before giving up (every zone then counts as visible).
constexpr uint32_t kMaxWalkSteps = 1 << 16;
constexpr int kMaxWalkDepth = 256;

// Grown by what float rounding of the transform could have moved the corners (and what the
// rasterizer's own transform of the vertices could differ by): a few units in the last place.
Bounds3 world_bounds(const Scene& scene, const Instance& inst) {
    Bounds3 local = scene.object_bounds(inst), world;
    for (int i = 0; i < 8; ++i) world.grow(inst.world_from_object.point(local.corner(i)));
    if (world.empty()) return world;
    const Vec3 magnitude = glm::max(glm::abs(world.min), glm::abs(world.max));
    const Vec3 margin = Vec3(std::ldexp(max_component(magnitude), -20));
    world.min -= margin;
    world.max += margin;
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
// view depth); infinite when it never does or measures something else. Height fog goes over
// the distance fog's colour by an amount that depends on the distance (and differs for the
// background, infinitely far): nothing is hidden completely then.
float fog_horizon(const FogSettings& fog) {
    if (fog.height.enabled) return kInfinity;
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

double distance_to_box(const DBox& b) {  // from the eye, the origin
    return glm::length(glm::clamp(DVec3(0.0), b.min, b.max));
}

// The least of the box's view depths along the unit view direction `forward`.
double view_depth_to_box(const DBox& b, DVec3 forward) {
    return signed_distance(HalfSpace(forward, 0.0), DVec3(forward.x >= 0.0 ? b.min.x : b.max.x,
                                                          forward.y >= 0.0 ? b.min.y : b.max.y,
                                                          forward.z >= 0.0 ? b.min.z : b.max.z));
}

std::vector<DVec3>& relative_polygon(const std::vector<Vec3>& v, DVec3 eye,
                                     std::vector<DVec3>& out) {
    out.resize(v.size());
    for (size_t k = 0; k < v.size(); ++k) out[k] = relative_to(v[k], eye);
    return out;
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
                                   int max_occluders, int max_depth_occluders)
    : scene_(scene),
      level_(scene.level),
      triangles_(std::move(triangles_per_instance)),
      max_occluders_(max_occluders),
      max_depth_occluders_(max_depth_occluders) {
    const size_t n = scene.instances.size();
    triangles_.resize(n, 0);
    bounds_.resize(n);
    unbounded_.assign(n, 0);
    occluder_shape_.assign(n, 0);
    instance_zones_.resize(n);
    zone_instances_.resize(level_.zones.size());
    for (uint32_t i = 0; i < n; ++i) {
        unbounded_[i] = scene.instances[i].kind == ShapeKind::kPlane;
        occluder_shape_[i] = can_occlude(scene.instances[i]);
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
    for (const AntiPortal& a : level_.anti_portals) {
        anti_portal_planes_.push_back(polygon_plane(a.vertices));
        anti_portal_tolerance_.push_back(rounding_tolerance(a.vertices));
    }
    zone_portals_.resize(level_.zones.size());
    for (uint32_t p = 0; p < level_.portals.size(); ++p) {
        const Portal& portal = level_.portals[p];
        zone_portals_[size_t(portal.zones[0])].push_back(p);
        zone_portals_[size_t(portal.zones[1])].push_back(p);
        portal_planes_.push_back(polygon_plane(portal.vertices));
        portal_bounds_.push_back(polygon_bounds(portal.vertices));
        portal_tolerance_.push_back(rounding_tolerance(portal.vertices));
    }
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
        if (use_occluders && occluded(relative_to(portal_bounds_[p], eye_))) continue;
        const HalfSpace plane = relative_to(portal_planes_[p], eye_);
        const double tolerance = portal_tolerance_[p];
        const double eye_distance = plane.w;  // the eye is the origin
        // An eye the near plane's reach from the portal's plane, over the portal (in the
        // doorway) or in its plane within rounding: planes through the eye and the portal's
        // edges would be degenerate, so the walk goes on through it with the frustum it has.
        const bool unclipped =
            std::fabs(eye_distance) <= near_corner_ + tolerance &&
            (std::fabs(eye_distance) <= tolerance || eye_over_portal(p, near_corner_ + tolerance));
        FrustumRef next = frustum;
        if (unclipped) {
            // Still, a portal wholly outside a plane that the eye is inside of (those through
            // it, the far plane) shows nothing; the near plane and the planes beyond earlier
            // portals are what may cut this one, so they do not count.
            const DBox box = relative_to(portal_bounds_[p], eye_);
            bool outside = false;
            for (uint32_t k = 0; k < frustum.count && !outside; ++k) {
                const HalfSpace& side = planes_[frustum.first + k];
                outside = side.w >= 0.0 && box_outside(side, box);
            }
            if (outside) continue;
        } else {
            // Clip the portal to the frustum; an empty or edge-on remainder shows nothing.
            std::vector<DVec3>& clipped =
                relative_polygon(portal.vertices, eye_, clip_a_[size_t(depth)]);
            std::vector<DVec3>& scratch = clip_b_[size_t(depth)];
            for (uint32_t k = 0; k < frustum.count && clipped.size() >= 3; ++k) {
                clip_polygon(clipped, planes_[frustum.first + k], scratch);
                std::swap(clipped, scratch);
            }
            if (clipped.size() < 3 || polygon_area(clipped) <= 0.0) continue;
            next.first = uint32_t(planes_.size());
            const DVec3 centre = polygon_centroid(clipped);
            for (size_t k = 0; k < clipped.size(); ++k) {
                HalfSpace side =
                    plane_through_eye(clipped[k], clipped[(k + 1) % clipped.size()], centre);
                if (side == HalfSpace(0.0)) continue;  // an edge pointing at the eye
                planes_.push_back(side);
            }
            // Beyond the portal: the eye's side of its plane is not the next zone's.
            HalfSpace beyond = eye_distance > 0.0 ? -plane : plane;
            beyond.w += tolerance;  // keep what touches the portal
            planes_.push_back(beyond);
            next.count = uint32_t(planes_.size()) - next.first;
            if (next.count < 4) continue;
        }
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
        const std::vector<DVec3>& v =
            relative_polygon(level_.anti_portals[a].vertices, eye_, polygon_);
        const DBox box = polygon_bounds(v);
        bool outside = false;
        for (int k = 0; k < 6 && !outside; ++k) outside = box_outside(planes_[size_t(k)], box);
        if (outside) return;
        // Seen edge-on, or so near that the near plane may cut away the wall it stands for
        // (a zero-thickness wall then hides nothing): not an occluder this frame.
        const HalfSpace own = relative_to(anti_portal_planes_[a], eye_);
        if (std::fabs(own.w) <= near_corner_ + anti_portal_tolerance_[a]) return;
        const DVec3 to_centre = polygon_centroid(v);
        const double d2 = glm::dot(to_centre, to_centre);
        const double facing = std::fabs(glm::dot(DVec3(own), to_centre)) / std::sqrt(d2);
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
    std::sort(candidates_.begin(), candidates_.end(), [](const auto& x, const auto& y) {
        return x.first > y.first || (x.first == y.first && x.second < y.second);
    });
    auto add_pyramid = [&](const std::vector<Vec3>& world) {
        const std::vector<DVec3>& polygon = relative_polygon(world, eye_, polygon_);
        const DVec3 centre = polygon_centroid(polygon);
        for (size_t k = 0; k < polygon.size(); ++k) {
            HalfSpace side =
                plane_through_eye(polygon[k], polygon[(k + 1) % polygon.size()], centre);
            if (side != HalfSpace(0.0)) occluder_planes_.push_back(side);
        }
    };
    // Largest first, each unless those chosen already hide it (a building's floors behind its
    // facade look large and hide nothing more).
    const size_t most = size_t(std::max(0, max_occluders_));
    for (size_t c = 0; c < candidates_.size() && chosen_.size() < most; ++c) {
        const uint32_t index = candidates_[c].second;
        const AntiPortal& a = level_.anti_portals[index];
        if (!occluders_.empty() &&
            occluded(polygon_bounds(relative_polygon(a.vertices, eye_, polygon_))))
            continue;
        chosen_.push_back(index);
        Occluder o;
        o.first = uint32_t(occluder_planes_.size());
        add_pyramid(a.vertices);
        HalfSpace own = relative_to(anti_portal_planes_[index], eye_);
        if (own.w > 0.0) own = -own;             // inside: behind it, seen from the eye
        own.w -= anti_portal_tolerance_[index];  // strictly behind: its own surface stays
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

bool VisibilityCuller::occluded(const DBox& box) const {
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

// Whether the eye, dropped onto the portal's plane, lies within the portal widened by
// `margin`.
bool VisibilityCuller::eye_over_portal(uint32_t p, double margin) const {
    const std::vector<Vec3>& v = level_.portals[p].vertices;
    const DVec3 normal(portal_planes_[p]);
    for (size_t k = 0; k < v.size(); ++k) {
        const DVec3 from = relative_to(v[k], eye_);
        const DVec3 edge = relative_to(v[(k + 1) % v.size()], eye_) - from;
        const DVec3 inward = glm::normalize(glm::cross(normal, edge));  // winds about normal
        if (glm::dot(-from, inward) < -margin) return false;
    }
    return true;
}

bool VisibilityCuller::in_visible_zone_frustum(size_t i, const DBox& box) const {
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
    const DBox box = relative_to(bounds_[i], eye_);
    const uint32_t tris = triangles_[i];
    bool culled = false;
    for (int k = 0; k < 6 && !culled; ++k) culled = box_outside(planes_[size_t(k)], box);
    count(stats_->frustum, tris, culled);
    if (!culled && std::isfinite(fog_horizon_)) {
        const double d = scene_.fog.distance == FogDistance::kViewDepth
                             ? view_depth_to_box(box, DVec3(planes_[4]))  // the near plane's normal
                             : distance_to_box(box);
        culled = d >= double(fog_horizon_);
        count(stats_->fog, tris, culled);
    }
    if (!culled && through_zones) {
        culled = !in_visible_zone_frustum(i, box);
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
    depth_chosen_.clear();
    occluders_.clear();
    std::fill(zone_visible_.begin(), zone_visible_.end(), uint8_t(1));
    eye_ = DVec3(camera.eye());
    for (uint32_t i : dynamic_) assign_zones(i);
    draw_.assign(n, level == CullLevel::kNone ? 1 : 0);
    if (level != CullLevel::kNone) {
        ++frame_;
        for (uint32_t i : unbounded_list_) draw_[i] = 1;
        const std::array<HalfSpace, 6> view = camera_frustum(camera, aspect);
        planes_.assign(view.begin(), view.end());
        // An eye nearer a portal's plane than the near plane's corners could see past a
        // clipped portal: such portals are passed through unclipped.
        near_corner_ = near_plane_reach(camera, aspect);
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
        if (level >= CullLevel::kOccluders && camera.projection == Projection::kPerspective)
            occlude_by_depth(camera, aspect);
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
