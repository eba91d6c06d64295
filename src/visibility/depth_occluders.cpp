// The culler's occlusion stage: which objects make the occlusion buffer, and drawing them.

#include <algorithm>
#include <cmath>

#include "visibility/culler.h"

namespace glint {

namespace {

// A mesh with more triangles than this costs more to draw into the buffer than it is worth:
// good occluders are big and simple (walls, floors, buildings).
constexpr size_t kMostOccluderTriangles = 256;

// The cosine, between a face's plane and the direction to it, under which a face counts as
// edge-on: far above rounding, so the buffer (occlusion_buffer.cpp) takes every face kept.
constexpr double kLeastFacing = 1e-6;

// Triangles and objects left to draw under both of which the stage does not run: the
// rasterizer draws them in about the time the stage takes (some 0.3 ms on 2 cores,
// bench/README.md). Inside rooms that is most frames; many small objects (a building's walls
// and slabs seen from outside) cost a draw each.
constexpr uint64_t kLeastTrianglesToOcclude = 20000;
constexpr uint64_t kLeastObjectsToOcclude = 128;

// How many views' worth of solid angle the occluders drawn may add up to.
constexpr double kViewsOfOccluders = 3.0;

// The corners of a box, bit 0 of the index choosing x's max, bit 1 y's, bit 2 z's, and its
// faces through them.
constexpr int kBoxFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                 {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};

Vec3 box_corner(const Box& box, int i) {
    return Vec3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                i & 4 ? box.max.z : box.min.z);
}

double largest_coordinate(const std::vector<Vec3>& world) {
    double m = 0.0;
    for (Vec3 p : world)
        m = std::max({m, double(std::fabs(p.x)), double(std::fabs(p.y)), double(std::fabs(p.z))});
    return m;
}

}  // namespace

bool VisibilityCuller::can_occlude(const Instance& inst) const {
    auto opaque = [&](int32_t m) {
        return m >= 0 && size_t(m) < scene_.materials.size() &&
               scene_.materials[size_t(m)].alpha_mode == AlphaMode::kOpaque;
    };
    if (inst.kind == ShapeKind::kBox) return opaque(inst.material);
    if (inst.kind != ShapeKind::kMesh) return false;
    const TriangleMesh& mesh = scene_.meshes[inst.shape];
    if (mesh.triangle_count() == 0 || mesh.triangle_count() > kMostOccluderTriangles) return false;
    if (inst.override_face_materials || mesh.face_materials.empty()) return opaque(inst.material);
    for (int32_t m : mesh.face_materials)
        if (!opaque(m < 0 ? inst.material : m)) return false;
    return true;
}

// Its faces as the renderer draws them, from the same float world positions: a one-sided
// material's only where they face the eye, as wound (the renderer culls by the winding it
// sees, so a mirroring transform turns faces inside out for both alike).
void VisibilityCuller::collect_occluder_faces(const Instance& inst) {
    std::vector<Vec3>& world = occluder_world_;
    world.clear();
    double magnitude = 0.0;
    // A box is closed and the eye outside it: its faces turned away are behind the others.
    const bool closed = inst.kind == ShapeKind::kBox;
    auto add = [&](int32_t material, const uint32_t* corners, size_t count, bool wound_out) {
        if (faces_used_ == occluder_faces_.size()) {
            occluder_faces_.emplace_back();
            occluder_face_corners_.emplace_back();
        }
        OccluderFace& face = occluder_faces_[faces_used_];
        std::vector<Vec3>& ends = occluder_face_corners_[faces_used_];
        face.vertices.resize(count);
        ends.resize(count);
        for (size_t k = 0; k < count; ++k) {
            const Vec3 p = world[corners[wound_out ? k : count - 1 - k]];
            ends[k] = p;
            face.vertices[k] = relative_to(p, eye_);
        }
        // Nearly edge-on (or the renderer's rounding could turn it away): not an occluder, and
        // its edges are outer edges of the faces beside it.
        const DVec3 normal = newell_vector(face.vertices);
        const double facing = glm::dot(normal, face.vertices[0]) /
                              (glm::length(normal) * glm::length(face.vertices[0]));
        if (!(std::fabs(facing) > kLeastFacing)) return;
        if (facing > 0.0 && (closed || scene_.materials[size_t(material)].one_sided)) return;
        face.shared.assign(count, 0);
        face.magnitude = magnitude;
        occluder_face_front_.resize(occluder_faces_.size());
        occluder_face_front_[faces_used_] = facing < 0.0;
        ++faces_used_;
    };
    if (inst.kind == ShapeKind::kBox) {
        const Box& box = scene_.boxes[inst.shape];
        for (int i = 0; i < 8; ++i)
            world.push_back(inst.world_from_object.point(box_corner(box, i)));
        magnitude = largest_coordinate(world);
        const Vec3 centre = 0.5f * (box.min + box.max);
        for (const auto& f : kBoxFaces) {
            const uint32_t corners[4] = {uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2]),
                                         uint32_t(f[3])};
            // Wound as the renderer winds them: counter-clockwise seen from outside the box.
            const Vec3 a = box_corner(box, f[0]), b = box_corner(box, f[1]),
                       c = box_corner(box, f[2]);
            const bool out = glm::dot(glm::cross(b - a, c - a), a - centre) > 0.0f;
            add(inst.material, corners, 4, out);
        }
        return;
    }
    const TriangleMesh& mesh = scene_.meshes[inst.shape];
    for (Vec3 p : mesh.positions) world.push_back(inst.world_from_object.point(p));
    magnitude = largest_coordinate(world);
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        int32_t material = inst.material;
        if (!inst.override_face_materials && t < mesh.face_materials.size() &&
            mesh.face_materials[t] >= 0)
            material = mesh.face_materials[t];
        add(material, &mesh.indices[3 * t], 3, true);
    }
}

// Faces that meet along an edge — the same two float corners, once each way — and face the same
// way join into one surface: they lie on either side of the edge on screen and nothing shows
// through their seam, so the buffer may cover texels across it. (A face turned away meets one
// turned towards at a fold, the silhouette: both lie on one side of it.)
void VisibilityCuller::draw_occluder_surfaces() {
    edge_ends_.clear();
    for (uint32_t f = 0; f < faces_used_; ++f) {
        const std::vector<Vec3>& v = occluder_face_corners_[f];
        for (uint32_t k = 0; k < v.size(); ++k) {
            const Vec3 a = v[k], b = v[(k + 1) % v.size()];
            const bool forward = std::lexicographical_compare(&a.x, &a.x + 3, &b.x, &b.x + 3);
            edge_ends_.push_back({forward ? a : b, forward ? b : a, f, k, forward});
        }
    }
    auto key_less = [](const FaceEdge& x, const FaceEdge& y) {
        const float kx[6] = {x.lo.x, x.lo.y, x.lo.z, x.hi.x, x.hi.y, x.hi.z};
        const float ky[6] = {y.lo.x, y.lo.y, y.lo.z, y.hi.x, y.hi.y, y.hi.z};
        return std::lexicographical_compare(kx, kx + 6, ky, ky + 6);
    };
    std::sort(edge_ends_.begin(), edge_ends_.end(), key_less);
    surface_of_.resize(faces_used_);
    for (uint32_t f = 0; f < faces_used_; ++f) surface_of_[f] = f;
    auto root = [&](uint32_t f) {
        while (surface_of_[f] != f) f = surface_of_[f] = surface_of_[surface_of_[f]];
        return f;
    };
    for (size_t e = 0; e < edge_ends_.size();) {
        size_t end = e + 1;
        while (end < edge_ends_.size() && !key_less(edge_ends_[e], edge_ends_[end])) ++end;
        if (end - e == 2) {
            const FaceEdge &x = edge_ends_[e], &y = edge_ends_[e + 1];
            if (x.forward != y.forward && x.face != y.face &&
                occluder_face_front_[x.face] == occluder_face_front_[y.face]) {
                occluder_faces_[x.face].shared[x.edge] = 1;
                occluder_faces_[y.face].shared[y.edge] = 1;
                surface_of_[root(x.face)] = root(y.face);
            }
        }
        e = end;
    }
    surface_faces_.clear();
    for (uint32_t f = 0; f < faces_used_; ++f) surface_faces_.push_back({root(f), f});
    std::sort(surface_faces_.begin(), surface_faces_.end());
    std::vector<const OccluderFace*>& faces = surface_list_;
    for (size_t i = 0; i < surface_faces_.size();) {
        faces.clear();
        size_t end = i;
        for (; end < surface_faces_.size() && surface_faces_[end].first == surface_faces_[i].first;
             ++end)
            faces.push_back(&occluder_faces_[surface_faces_[end].second]);
        depth_buffer_.add_surface(faces);
        i = end;
    }
}

void VisibilityCuller::occlude_by_depth(const Camera& camera, double aspect) {
    // Where what is left to draw costs the rasterizer less than this stage would (a fraction of
    // a millisecond), it is not worth running.
    uint64_t left = 0, objects = 0;
    for (size_t i = 0; i < draw_.size(); ++i) {
        left += draw_[i] ? triangles_[i] : 0;
        objects += draw_[i];
    }
    if (left < kLeastTrianglesToOcclude && objects < kLeastObjectsToOcclude) return;
    // The objects to draw that look largest: the solid angle of their bounds' faces that face
    // the eye, roughly (each face's area × cosine over the squared distance to its centre).
    candidates_.clear();
    for (uint32_t i = 0; i < uint32_t(draw_.size()); ++i) {
        if (!draw_[i] || !occluder_shape_[i] || unbounded_[i]) continue;
        const DBox box = relative_to(bounds_[i], eye_);
        const DVec3 extent = box.max - box.min, centre = 0.5 * (box.min + box.max);
        double solid_angle = 0.0;
        bool inside = true;
        for (int axis = 0; axis < 3; ++axis) {
            if (box.min[axis] <= 0.0 && box.max[axis] >= 0.0) continue;
            inside = false;
            DVec3 to_face = centre;
            to_face[axis] = box.min[axis] > 0.0 ? box.min[axis] : box.max[axis];
            const double d2 = glm::dot(to_face, to_face);
            solid_angle += extent[(axis + 1) % 3] * extent[(axis + 2) % 3] *
                           std::fabs(to_face[axis]) / (d2 * std::sqrt(d2));
        }
        if (inside) continue;  // its faces all face away
        candidates_.push_back({solid_angle, i});
    }
    if (candidates_.empty()) return;
    std::sort(candidates_.begin(), candidates_.end(), [](const auto& x, const auto& y) {
        return x.first > y.first || (x.first == y.first && x.second < y.second);
    });
    // The largest few first; then the next largest of those they do not hide (floors inside
    // a building seen from above make poor occluders however large), all drawn together so
    // that surfaces join across the two.
    // Drawing costs what the occluders cover: once they add up to a few views' worth (inside a
    // room its walls do), more would only be drawn over them.
    const double t = std::tan(0.5 * glm::radians(double(camera.vertical_fov_degrees)));
    const double enough = kViewsOfOccluders * 4.0 * t * t * aspect;
    const size_t most = size_t(std::max(0, max_depth_occluders_)), first = (most + 3) / 4;
    double covered = 0.0;
    auto draw_chosen = [&] {
        depth_buffer_.begin(camera, aspect);
        faces_used_ = 0;
        for (uint32_t i : depth_chosen_) collect_occluder_faces(scene_.instances[i]);
        draw_occluder_surfaces();
        depth_buffer_.finish();
    };
    size_t next = 0;
    for (; next < candidates_.size() && depth_chosen_.size() < first && covered < enough; ++next) {
        depth_chosen_.push_back(candidates_[next].second);
        covered += candidates_[next].first;
    }
    if (next < candidates_.size() && depth_chosen_.size() < most && covered < enough) {
        draw_chosen();
        for (; next < candidates_.size() && depth_chosen_.size() < most && covered < enough;
             ++next) {
            const uint32_t i = candidates_[next].second;
            if (depth_buffer_.hides(relative_to(bounds_[i], eye_))) continue;
            depth_chosen_.push_back(i);
            covered += candidates_[next].first;
        }
    }
    draw_chosen();
    const size_t keep = depth_chosen_.size();
    stats_->depth_occluders = uint32_t(keep);
    stats_->depth_texels = depth_buffer_.texels_covered();
    CullStageStats& stage = stats_->depth;
    for (size_t i = 0; i < draw_.size(); ++i) {
        if (!draw_[i] || unbounded_[i]) continue;
        const bool hidden = depth_buffer_.hides(relative_to(bounds_[i], eye_));
        ++stage.objects_tested;
        stage.triangles_tested += triangles_[i];
        if (!hidden) continue;
        draw_[i] = 0;
        ++stage.objects_culled;
        stage.triangles_culled += triangles_[i];
    }
}

}  // namespace glint
