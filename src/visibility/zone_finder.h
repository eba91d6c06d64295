#pragma once

#include <array>
#include <cstdint>

#include "core/diagnostics.h"
#include "scene/scene.h"
#include "scene/visibility_level.h"

namespace glint {

struct ZoneFinderSettings {
    double cell = 0.2;  // metres; walls thinner than this may not separate zones
    // Metres: openings whose middle is no farther than this from the level's structure (a
    // doorway up to about 1.6 m wide, a low window) separate zones and get portals.
    double opening = 0.8;
    int64_t max_cells = 1'500'000'000;  // the cell grows past `cell` to stay within this
    double anti_portal_area = 4.0;      // m²: smaller solid cross-sections are not anti-portals
};

struct ZoneFinderStats {
    std::array<int32_t, 3> cells{};
    double cell = 0.0;
    size_t solids = 0;
    uint64_t solid_faces = 0;
    size_t cores = 0;         // pieces of space deeper than an opening
    size_t zone_boxes = 0;    // boxes of all zones together
    uint64_t peak_bytes = 0;  // the grid and its per-cell arrays at their largest
    double seconds = 0.0;
};

struct FoundZones {
    VisibilityLevel level;  // zones, portals and anti-portals; camera_path left empty
    ZoneFinderStats stats;
};

// Zones, portals and anti-portals for a level authored as plain geometry (`glint gen-zones`):
// the static opaque solids are voxelized (zone_grid.h); the empty space deeper than an opening
// (farther from the level's structure than the middle of a doorway) falls into connected
// pieces, one per room ("the rooms filled with water" until the doorways run dry), which grow
// back breadth first into the rest of the empty space until they meet in the openings; each
// is a zone, and rectangular portals cover the faces where two meet, one per plane. Anti-
// portals are the largest rectangles of solid faces in the grid's planes (mid-planes of walls,
// floors, pillars and buildings).
//
// Conservative by construction: every face between cells of two
// zones is either inside solid matter or covered by a portal between those two zones, so no
// sight line from empty space passes from one zone to another but through a portal. What lies
// outside the grid is empty, and a ray leaving it never comes back. Single-threaded and
// deterministic.
FoundZones find_zones(const Scene& scene, const ZoneFinderSettings& settings,
                      Diagnostics& diagnostics);

}  // namespace glint
