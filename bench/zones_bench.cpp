// Zones found in plain geometry (glint gen-zones) against the generator's own: generated levels
// of 10, 100, 1,000 and 10,000 rooms exported as geometry only; the time and memory of finding
// their zones, what was found, and the drawn / exactly visible triangles from the same random
// cameras of every region (test::random_level_camera) with the found zones and with the
// generator's hand-made ones (both with the occlusion buffer, the full culling).
//
//   zones_bench [--random N] [--width W] [--height H] [--rooms R ...]
//
// One process: the two ratios are measured side by side, camera by camera.
#include <fmt/core.h>
#include <sys/resource.h>

#include <string>
#include <vector>

#include "io/json_scene_loader.h"
#include "support/level_cameras.h"
#include "support/visible_triangles.h"
#include "visibility/culler.h"
#include "visibility/level_generator.h"
#include "visibility/zone_finder.h"

namespace {

using namespace glint;
using namespace glint::test;

Scene load_level(const nlohmann::ordered_json& json) {
    Scene scene;
    Diagnostics diagnostics;
    load_json_scene_from_string(json.dump(), "level.json", ".", scene, diagnostics);
    return scene;
}

double max_rss_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;
}

void compare(int rooms, int cameras, int width, int height) {
    const nlohmann::ordered_json json = generate_level(rooms, 1);
    const Scene made = load_level(json);
    Scene found = load_level(geometry_only(json));
    Diagnostics diagnostics;
    const FoundZones zones = find_zones(found, ZoneFinderSettings{}, diagnostics);
    found.level = zones.level;
    const double rss = max_rss_mb();
    const RasterSettings settings{width, height, true};
    const float aspect = float(width) / float(height);
    const std::vector<uint32_t> triangles = RasterRenderer(made, settings).triangle_counts();
    VisibilityCuller made_culler(made, triangles), found_culler(found, triangles);
    Scene ids = id_scene(made);
    RasterRenderer id_renderer(ids, settings);
    Rng rng(uint64_t(rooms), 9);
    std::vector<double> with_made, with_found, relative;
    for (int c = 0; c < cameras; ++c) {
        const Camera camera = test::random_level_camera(made, rng, c % test::kLevelCameraKinds);
        const uint64_t exact = exactly_visible(id_renderer, camera, triangles);
        if (exact == 0) continue;
        CullStats a, b;
        made_culler.cull(camera, aspect, CullLevel::kAll, &a);
        found_culler.cull(camera, aspect, CullLevel::kAll, &b);
        with_made.push_back(double(a.triangles_drawn) / double(exact));
        with_found.push_back(double(b.triangles_drawn) / double(exact));
        relative.push_back(double(b.triangles_drawn) / double(a.triangles_drawn));
    }
    const ZoneFinderStats& s = zones.stats;
    fmt::print(
        "| {} | {}×{}×{} | {:.2f} | {:.0f} / {:.0f} | {} / {} | {} ({}) | {} | {:.2f} / {:.2f} / "
        "{:.2f} | {:.2f} / {:.2f} / {:.2f} | {:.3f} / {:.3f} |\n",
        rooms, s.cells[0], s.cells[1], s.cells[2], s.seconds, double(s.peak_bytes) / 1e6, rss,
        zones.level.zones.size(), made.level.zones.size(), zones.level.portals.size(),
        made.level.portals.size(), zones.level.anti_portals.size(), median(with_found),
        percentile(with_found, 0.95), largest(with_found), median(with_made),
        percentile(with_made, 0.95), largest(with_made), median(relative),
        percentile(relative, 0.95));
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    int cameras = 200, width = 320, height = 180;
    std::vector<int> rooms;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--random") cameras = std::stoi(argv[i + 1]);
        if (a == "--width") width = std::stoi(argv[i + 1]);
        if (a == "--height") height = std::stoi(argv[i + 1]);
        if (a == "--rooms") rooms.push_back(std::stoi(argv[i + 1]));
    }
    if (rooms.empty()) rooms = {10, 100, 1000, 10000};
    fmt::print(
        "| rooms | cells | gen-zones s | MB (estimate / process peak) | zones found / made | "
        "portals found (made) | anti-portals found | drawn / visible, found zones (median / "
        "p95 / max) | the same, made zones | found / made drawn (median / p95) |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n");
    for (int r : rooms) compare(r, cameras, width, height);
    return 0;
}
