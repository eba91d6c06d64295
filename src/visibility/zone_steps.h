#pragma once

// The steps of find_zones (zone_finder.h), each on the zone grid's cells.

#include <cstdint>
#include <vector>

#include "scene/visibility_level.h"
#include "visibility/zone_grid.h"

namespace glint {

// Cells whose six faces are all solid lie inside matter: they belong to no zone.
inline constexpr int32_t kInsideSolid = -1;

// Per cell: 0 inside solid matter, else 1 + the Manhattan distance in cells to the nearest
// cell with a structural solid face (zone_grid.h), at most 250.
std::vector<uint8_t> distance_to_solids(const ZoneGrid& grid);

// Per cell its zone (0 … count − 1) or kInsideSolid. The zones' cores are the connected pieces
// of the cells deeper than `opening` (so that an opening no deeper is not part of any), grown
// back into the other empty cells breadth first; pieces of empty space that no core reaches
// are zones of their own.
struct Basins {
    std::vector<int32_t> zone;
    int32_t count = 0;
    size_t maxima = 0;  // cores
};
Basins flood_basins(const ZoneGrid& grid, const std::vector<uint8_t>& depth, uint8_t opening);

// Portals over the openings between zones: every plane that open faces between two zones' cells
// lie in gets one rectangle over them, so that every such face lies within a portal between
// its two zones.
std::vector<Portal> place_portals(const ZoneGrid& grid, const Basins& basins);

// Each zone as few boxes (world space); cells inside solids join whichever box they extend. When
// one zone alone meets the grid's outer faces, the empty space around the grid is its too.
std::vector<std::vector<Bounds3>> zone_boxes(const ZoneGrid& grid, const Basins& basins);

// Rectangles of solid faces at least `min_area` m² in the grid's planes, one of each stack of
// equal rectangles in consecutive planes (the middle one), largest first.
std::vector<AntiPortal> find_anti_portals(const ZoneGrid& grid, double min_area);

}  // namespace glint
