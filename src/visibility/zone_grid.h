#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/diagnostics.h"
#include "scene/scene.h"
#include "visibility/convex.h"

namespace glint {

// The voxel grid that `glint gen-zones` finds zones on: cubic cells of one size whose planes
// lie on multiples of it in world space (so that walls modelled on a metric grid hold a plane),
// and for each face between two cells whether it lies wholly inside opaque solid matter, where
// no sight line from empty space can cross it. Zones are unions of cells; the faces between
// two zones must be solid or covered by a portal.
class ZoneGrid {
  public:
    // Cells of `cell` metres over `bounds` and one more on every side.
    ZoneGrid(const Bounds3& bounds, double cell);

    const std::array<int32_t, 3>& size() const { return size_; }
    int64_t cells() const { return int64_t(size_[0]) * size_[1] * size_[2]; }
    double cell() const { return cell_; }
    // World coordinate of the grid plane with index i along an axis (cell i's low side).
    double plane(int axis, int64_t i) const { return double(origin_[axis] + i) * cell_; }
    int64_t index(int32_t x, int32_t y, int32_t z) const {
        return (int64_t(z) * size_[1] + y) * size_[0] + x;
    }
    int64_t stride(int axis) const {
        return axis == 0 ? 1 : axis == 1 ? int64_t(size_[0]) : int64_t(size_[0]) * size_[1];
    }
    std::array<int32_t, 3> coordinates(int64_t c) const {
        return {int32_t(c % size_[0]), int32_t(c / size_[0] % size_[1]),
                int32_t(c / (int64_t(size_[0]) * size_[1]))};
    }

    // The face on cell c's low side along `axis` (between it and the cell below).
    bool solid(int axis, int64_t c) const { return bit(solid_[axis], c); }
    // Solid and of the level's structure (a solid at least kStructural metres across in two
    // directions: walls, floors, buildings, not furniture): what zones are shaped by.
    bool structural(int axis, int64_t c) const { return bit(structural_[axis], c); }
    void set_solid(int axis, int64_t c, bool structural) {
        solid_[axis][size_t(c >> 6)] |= uint64_t(1) << (c & 63);
        if (structural) structural_[axis][size_t(c >> 6)] |= uint64_t(1) << (c & 63);
    }
    uint64_t solid_faces() const;
    size_t bytes() const { return 6 * solid_[0].size() * sizeof(uint64_t); }

  private:
    static bool bit(const std::vector<uint64_t>& bits, int64_t c) {
        return (bits[size_t(c >> 6)] >> (c & 63)) & 1;
    }

    std::array<int32_t, 3> size_{};
    std::array<int64_t, 3> origin_{};  // in cells
    double cell_;
    std::array<std::vector<uint64_t>, 3> solid_, structural_;
};

// A face is tested inside a solid over its square inset by this fraction of a cell on every side
// (and by 1e-6 of its coordinates, about eight float spacings, far from the origin):
// where two solids meet at a corner or a seam on a grid line (a wall's end against the next
// wall), the face along the seam touches the outside of each only along its edge. The price: a
// crack narrower than this between two solids counts as closed.
inline constexpr double kFaceInset = 0.01;
// And a face is solid only where matter reaches this fraction of a cell beyond it on both sides
// (less than the inset, so seams on grid planes stay closed): so a zone's box may end short of
// a face of solids by half of it, and hold no object that only touches it from inside them.
inline constexpr double kFaceDepth = 0.005;

inline constexpr double kStructural = 1.25;

// Whether a solid with these world bounds is of the level's structure (see structural()).
bool structural(const Bounds3& world);

// The cell size the grid gets for a scene's bounds: `cell`, or larger so that at most
// `max_cells` cells cover them.
double zone_cell_size(const Bounds3& bounds, double cell, int64_t max_cells);

// Marks the faces inside the scene's static opaque solids: boxes and spheres under any affine
// transform (convex, so a face is inside when the four corners of its inset square are) and closed
// triangle meshes (a face is inside when its centre is, by the parity of a ray along its normal,
// and no triangle's bounds touch its inset square). Open meshes, planes and polygons are not
// solids; they are warned once with a count. Returns the number of solids used.
size_t mark_solid_faces(const Scene& scene, ZoneGrid& grid, Diagnostics& diagnostics);

}  // namespace glint
