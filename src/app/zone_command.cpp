#include <fmt/core.h>

#include <filesystem>

#include "app/commands.h"
#include "core/error.h"
#include "core/file_writer.h"
#include "io/file_reader.h"
#include "io/json_visibility.h"
#include "io/scene_loader.h"
#include "visibility/zone_finder.h"

namespace glint {

namespace {

std::string extension_of(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

// The level to write: the input JSON with its visibility replaced, or for a model file a JSON
// scene that loads it.
nlohmann::ordered_json level_document(const GenZonesArgs& args, Diagnostics& diagnostics) {
    const std::string ext = extension_of(args.level);
    if (ext == ".json") {
        nlohmann::ordered_json level = nlohmann::ordered_json::parse(read_file(args.level));
        for (const char* key : {"zones", "portals", "anti_portals"})
            if (level.contains(key)) {
                diagnostics.warn(args.level + ": its " + key + " are replaced by those found");
                level.erase(key);
            }
        const auto in = std::filesystem::absolute(args.level).parent_path();
        const auto out = std::filesystem::absolute(args.output).parent_path();
        if (in != out && level.dump().find("\"file\"") != std::string::npos)
            diagnostics.warn(args.level + " names files relative to its folder; " + args.output +
                             " is in another folder");
        return level;
    }
    const char* type = ext == ".obj" ? "obj" : (ext == ".gltf" || ext == ".glb") ? "gltf" : nullptr;
    if (!type) throw InputError(args.level, "", "gen-zones reads JSON levels, OBJ and glTF files");
    return {{"objects",
             nlohmann::ordered_json::array(
                 {{{"type", type}, {"file", std::filesystem::absolute(args.level).string()}}})}};
}

}  // namespace

void add_gen_zones_options(CLI::App& cmd, GenZonesArgs& a) {
    cmd.add_option("level", a.level, "Level of plain geometry (.json, .obj, .gltf, .glb)")
        ->required();
    cmd.add_option("-o,--output", a.output, "Level file with zones (.json)")->capture_default_str();
    cmd.add_option("--voxel", a.voxel,
                   "Voxel size in metres (walls thinner may not separate zones)")
        ->capture_default_str();
    cmd.add_option("--opening", a.opening,
                   "Metres: openings whose middle is no farther from walls get portals")
        ->capture_default_str();
    cmd.add_option("--stats-json", a.stats_json, "Write the grid's size, counts, time and memory");
}

int run_gen_zones(const GenZonesArgs& args) {
    if (!(args.voxel > 0.0) || !std::isfinite(args.voxel))
        throw InputError("", "--voxel", "must be a positive number of metres");
    if (!(args.opening > 0.0) || !std::isfinite(args.opening))
        throw InputError("", "--opening", "must be a positive number of metres");
    prepare_output(args.output);
    if (args.stats_json) prepare_output(*args.stats_json);
    Diagnostics diagnostics;
    const Scene scene = load_scene(args.level, diagnostics);
    nlohmann::ordered_json level = level_document(args, diagnostics);
    ZoneFinderSettings settings;
    settings.cell = args.voxel;
    settings.opening = args.opening;
    const FoundZones found = find_zones(scene, settings, diagnostics);
    for (const std::string& w : diagnostics.warnings) fmt::print(stderr, "warning: {}\n", w);
    const nlohmann::ordered_json visibility = visibility_json(found.level);
    for (const auto& [key, value] : visibility.items()) level[key] = value;
    write_file(args.output, level.dump(1) + '\n');
    const ZoneFinderStats& s = found.stats;
    fmt::print(stderr,
               "wrote {}: {} zones ({} boxes), {} portals, {} anti-portals; {}×{}×{} cells of "
               "{} m, {} solids, {} cores; {:.2f} s, {:.0f} MB\n",
               args.output, found.level.zones.size(), s.zone_boxes, found.level.portals.size(),
               found.level.anti_portals.size(), s.cells[0], s.cells[1], s.cells[2], s.cell,
               s.solids, s.cores, s.seconds, double(s.peak_bytes) / 1e6);
    if (args.stats_json) {
        nlohmann::ordered_json j = {{"cells", s.cells},
                                    {"cell", s.cell},
                                    {"solids", s.solids},
                                    {"solid_faces", s.solid_faces},
                                    {"cores", s.cores},
                                    {"zones", found.level.zones.size()},
                                    {"zone_boxes", s.zone_boxes},
                                    {"portals", found.level.portals.size()},
                                    {"anti_portals", found.level.anti_portals.size()},
                                    {"seconds", s.seconds},
                                    {"peak_bytes", s.peak_bytes}};
        write_file(*args.stats_json, j.dump(1) + '\n');
    }
    return 0;
}

}  // namespace glint
