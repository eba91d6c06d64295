#include "visibility/zone_finder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "visibility/zone_grid.h"
#include "visibility/zone_steps.h"

namespace glint {

FoundZones find_zones(const Scene& scene, const ZoneFinderSettings& settings,
                      Diagnostics& diagnostics) {
    const auto start = std::chrono::steady_clock::now();
    FoundZones out;
    ZoneFinderStats& stats = out.stats;
    const Bounds3 bounds = scene.finite_bounds();
    if (bounds.empty()) {
        diagnostics.warn("the scene has no finite objects: no zones");
        return out;
    }
    stats.cell = zone_cell_size(bounds, settings.cell, settings.max_cells);
    if (stats.cell > settings.cell)
        diagnostics.warn("voxel size raised from " + std::to_string(settings.cell) + " to " +
                         std::to_string(stats.cell) + " m to keep within " +
                         std::to_string(settings.max_cells) +
                         " cells: walls thinner than that may not separate zones");
    ZoneGrid grid(bounds, stats.cell);
    stats.cells = grid.size();
    stats.solids = mark_solid_faces(scene, grid, diagnostics);
    stats.solid_faces = grid.solid_faces();
    Basins basins;
    {
        const std::vector<uint8_t> depth = distance_to_solids(grid);
        const double cells = std::ceil(settings.opening / stats.cell - 1e-9);
        basins = flood_basins(grid, depth, uint8_t(std::clamp(cells, 1.0, 200.0)));
        // The grid, the depths, the zones and the flood's two fronts at their largest.
        stats.peak_bytes = grid.bytes() + uint64_t(grid.cells()) * (1 + 4 + 4);
    }
    stats.cores = basins.maxima;
    out.level.portals = place_portals(grid, basins);
    const std::vector<std::vector<Bounds3>> boxes = zone_boxes(grid, basins);
    for (size_t z = 0; z < boxes.size(); ++z) {
        out.level.zones.push_back({"zone " + std::to_string(z), boxes[z]});
        stats.zone_boxes += boxes[z].size();
    }
    out.level.anti_portals = find_anti_portals(grid, settings.anti_portal_area);
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace glint
