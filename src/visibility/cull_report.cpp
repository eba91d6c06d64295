#include "visibility/cull_report.h"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_writer.h"

namespace glint {

namespace {

nlohmann::json stage_json(const CullStageStats& s) {
    return {{"objects_tested", s.objects_tested},
            {"objects_culled", s.objects_culled},
            {"triangles_tested", s.triangles_tested},
            {"triangles_culled", s.triangles_culled}};
}

std::string stage_line(const char* name, const CullStageStats& s) {
    return fmt::format(
        "  {:<10} tested {:>7} objects {:>10} triangles, culled {:>7} objects {:>10} triangles\n",
        name, s.objects_tested, s.triangles_tested, s.objects_culled, s.triangles_culled);
}

}  // namespace

std::string format_cull_stats(const CullStats& s) {
    std::string out = fmt::format(
        "culling: camera {} a zone; {} zones visited, {} portals traversed, {} occluders{}\n",
        s.camera_in_zone ? "in" : "outside every", s.zones_visited, s.portals_traversed,
        s.occluders_used, s.traversal_overflow ? " (portal walk overflowed: all zones kept)" : "");
    out += stage_line("frustum", s.frustum);
    out += stage_line("fog", s.fog);
    out += stage_line("portals", s.portals);
    out += stage_line("occluders", s.occluders);
    out += stage_line("depth", s.depth);
    out += fmt::format("  occlusion buffer: {} occluders, {} texels\n", s.depth_occluders,
                       s.depth_texels);
    out += fmt::format("  drawn {} objects, {} triangles; {:.3f} ms\n", s.objects_drawn,
                       s.triangles_drawn, s.milliseconds);
    return out;
}

void write_cull_stats_json(const std::string& path, const std::vector<CullStats>& frames,
                           const std::vector<int>& frame_numbers) {
    nlohmann::json out = nlohmann::json::array();
    for (size_t f = 0; f < frames.size(); ++f) {
        const CullStats& s = frames[f];
        out.push_back({{"frame", frame_numbers.empty() ? int64_t(f) : frame_numbers[f]},
                       {"camera_in_zone", s.camera_in_zone},
                       {"traversal_overflow", s.traversal_overflow},
                       {"zones_visited", s.zones_visited},
                       {"portals_traversed", s.portals_traversed},
                       {"occluders_used", s.occluders_used},
                       {"frustum", stage_json(s.frustum)},
                       {"fog", stage_json(s.fog)},
                       {"portals", stage_json(s.portals)},
                       {"occluders", stage_json(s.occluders)},
                       {"depth", stage_json(s.depth)},
                       {"depth_occluders", s.depth_occluders},
                       {"depth_texels", s.depth_texels},
                       {"objects_drawn", s.objects_drawn},
                       {"triangles_drawn", s.triangles_drawn},
                       {"milliseconds", s.milliseconds}});
    }
    write_file(path, out.dump(2) + '\n');
}

}  // namespace glint
