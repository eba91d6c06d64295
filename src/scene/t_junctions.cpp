#include "scene/t_junctions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace glint {

namespace {

bool position_less(Vec3 a, Vec3 b) {
    return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
}

// A batch's bounds and, once another batch's bounds overlap them, its distinct corners in
// position order (x first: those within a box are found from a binary search on x; its own are
// told from others' by a binary search). Most batches — a ball in the middle of a room — never
// need them.
class BatchCorners {
  public:
    explicit BatchCorners(const TriangleBatch& batch) : batch_(&batch) {
        for (const SurfaceVertex& v : batch.vertices) {
            lo = glm::min(lo, v.position);
            hi = glm::max(hi, v.position);
        }
    }
    bool overlaps(const BatchCorners& o) const {
        return glm::all(glm::lessThanEqual(lo, o.hi)) && glm::all(glm::lessThanEqual(o.lo, hi));
    }
    // Appends this batch's corners inside `box`'s bounds that `box` does not have itself.
    void add_foreign_to(BatchCorners& box, std::vector<Vec3>& out) {
        const std::vector<Vec3>& mine = sorted();
        auto first = std::lower_bound(mine.begin(), mine.end(), box.lo.x,
                                      [](Vec3 p, float x) { return p.x < x; });
        for (auto it = first; it != mine.end() && it->x <= box.hi.x; ++it)
            if (glm::all(glm::greaterThanEqual(*it, box.lo)) &&
                glm::all(glm::lessThanEqual(*it, box.hi)) && !box.owns(*it))
                out.push_back(*it);
    }

    Vec3 lo{std::numeric_limits<float>::infinity()}, hi{-std::numeric_limits<float>::infinity()};

  private:
    bool owns(Vec3 p) {
        const std::vector<Vec3>& mine = sorted();
        return std::binary_search(mine.begin(), mine.end(), p, position_less);
    }
    const std::vector<Vec3>& sorted() {
        if (sorted_.empty()) {
            for (const SurfaceVertex& v : batch_->vertices) sorted_.push_back(v.position);
            std::sort(sorted_.begin(), sorted_.end(), position_less);
            sorted_.erase(std::unique(sorted_.begin(), sorted_.end()), sorted_.end());
        }
        return sorted_;
    }
    const TriangleBatch* batch_;
    std::vector<Vec3> sorted_;
};

// For every batch, the corners of the other batches within its bounds: the only ones that can
// lie inside its edges (a tessellation or a mesh has no T-junctions of its own that matter
// here: the fill rule keeps a mesh whose triangles share their corners watertight). Batches
// whose bounds overlap are found by sweeping them in order of their lowest x.
std::vector<std::vector<Vec3>> foreign_corners(const std::vector<TriangleBatch*>& batches) {
    std::vector<BatchCorners> corners;
    corners.reserve(batches.size());
    for (const TriangleBatch* batch : batches) corners.emplace_back(*batch);
    std::vector<uint32_t> order(batches.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](uint32_t a, uint32_t b) { return corners[a].lo.x < corners[b].lo.x; });
    std::vector<std::vector<Vec3>> out(batches.size());
    std::vector<uint32_t> active;
    for (uint32_t i : order) {
        std::erase_if(active, [&](uint32_t j) { return corners[j].hi.x < corners[i].lo.x; });
        for (uint32_t j : active)
            if (corners[i].overlaps(corners[j])) {
                corners[j].add_foreign_to(corners[i], out[i]);
                corners[i].add_foreign_to(corners[j], out[j]);
            }
        active.push_back(i);
    }
    for (std::vector<Vec3>& list : out) {
        std::sort(list.begin(), list.end(), position_less);
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    return out;
}

// A corner inside the edge a → b, at parameter t along it.
struct EdgePoint {
    double t;
    Vec3 position;
};

// Corners lie on an edge when their distance from it is below this fraction of its length:
// float rounding of corners that coincide in exact arithmetic stays below it...
constexpr double kOnEdge = 1e-5;
// ...and below 4 units in the last place of the coordinates there (the corner's and the edge's
// at that point; rounding moves each by half a unit at most). Along a wall a million units tall
// the share of its length alone would take in corners metres away and pull the wall out of its
// plane to meet them; beside small features far from the origin the ulps alone would take in
// corners near a diagonal and open a crack inside the mesh.
constexpr double kUlpsOnEdge = 4.0 * 0x1p-23;

double magnitude(const glm::dvec3& p) {
    return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

// The candidates lying inside the edge a → b, sorted along it.
std::vector<EdgePoint> corners_inside(const std::vector<Vec3>& candidates, Vec3 a, Vec3 b) {
    const glm::dvec3 da(a), db(b), d = db - da;
    const double length2 = glm::dot(d, d);
    std::vector<EdgePoint> out;
    if (length2 == 0.0) return out;
    for (Vec3 p : candidates) {
        const glm::dvec3 dp(p), ap = dp - da;
        const double t = glm::dot(ap, d) / length2;
        if (t <= 0.0 || t >= 1.0) continue;
        const double tolerance =
            std::min(kOnEdge * std::sqrt(length2),
                     kUlpsOnEdge * (magnitude(dp) + (1.0 - t) * magnitude(da) + t * magnitude(db)));
        if (glm::length(ap - t * d) <= tolerance) out.push_back({t, p});
    }
    std::sort(out.begin(), out.end(),
              [](const EdgePoint& x, const EdgePoint& y) { return x.t < y.t; });
    return out;
}

SurfaceVertex along(const SurfaceVertex& a, const SurfaceVertex& b, const EdgePoint& e) {
    const float t = float(e.t);
    return blend_vertices(e.position, a, b, b, Vec3(1.0f - t, t, 0.0f));
}

}  // namespace

size_t split_t_junctions(const std::vector<TriangleBatch*>& batches) {
    const std::vector<std::vector<Vec3>> foreign = foreign_corners(batches);
    size_t split = 0;
    for (size_t b = 0; b < batches.size(); ++b) {
        TriangleBatch* batch = batches[b];
        const std::vector<Vec3>& candidates = foreign[b];
        if (candidates.empty()) continue;
        std::vector<uint32_t> indices;
        indices.reserve(batch->indices.size());
        for (size_t i = 0; i + 2 < batch->indices.size(); i += 3) {
            const uint32_t corner[3] = {batch->indices[i], batch->indices[i + 1],
                                        batch->indices[i + 2]};
            // The triangle's outline, corners and the corners found on its edges, in its winding.
            std::vector<uint32_t> outline;
            for (int k = 0; k < 3; ++k) {
                outline.push_back(corner[k]);
                const SurfaceVertex a = batch->vertices[corner[k]],
                                    b = batch->vertices[corner[(k + 1) % 3]];
                for (const EdgePoint& e : corners_inside(candidates, a.position, b.position)) {
                    outline.push_back(uint32_t(batch->vertices.size()));
                    batch->vertices.push_back(along(a, b, e));
                }
            }
            if (outline.size() == 3) {
                indices.insert(indices.end(), corner, corner + 3);
                continue;
            }
            ++split;
            const SurfaceVertex& a = batch->vertices[corner[0]];
            const SurfaceVertex& b = batch->vertices[corner[1]];
            const SurfaceVertex& c = batch->vertices[corner[2]];
            const uint32_t centre = uint32_t(batch->vertices.size());
            batch->vertices.push_back(blend_vertices((a.position + b.position + c.position) / 3.0f,
                                                     a, b, c, Vec3(1.0f / 3.0f)));
            for (size_t k = 0; k < outline.size(); ++k)
                indices.insert(indices.end(),
                               {centre, outline[k], outline[(k + 1) % outline.size()]});
        }
        batch->indices = std::move(indices);
    }
    return split;
}

}  // namespace glint
