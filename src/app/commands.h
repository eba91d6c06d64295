#pragma once

#include <CLI/CLI.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct RenderOption;

// A flag of the option table (render/render_options.h) and what the command line gave it.
struct TableFlag {
    const RenderOption* option;
    CLI::Option* cli;
    std::string word;  // the value; empty for a switch
};

struct RenderArgs {
    std::string scene;  // empty: the built-in default scene
    std::string output = "render.png";
    std::vector<TableFlag> table_flags;  // the render settings, one per flag of the table
    std::optional<std::string> fog_evaluation;
    bool no_fog = false;
    int threads = 0;
    bool exr_half = false;
    bool png_linear = false;
    bool dither = false;
    std::optional<std::string> eye, look_at, up;
    std::optional<float> fov;
    std::optional<std::string> environment_map, background;
    float environment_intensity = 1.0f, environment_rotation = 0.0f;
    bool quiet = false;
    std::optional<double> checkpoint_every, preview_every;
    bool resume = false;
    std::optional<std::string> stats_json, map;
    bool stats = false, overlay = false;
    // The farm (docs/farm.md): one part of the job, or all of it over MPI.
    std::optional<std::string> part;  // "K/N"
    uint32_t first_pass = 0;
    bool mpi = false;
    double mpi_timeout = 30.0;  // seconds of silence after which a rank is lost
};

struct MergeArgs {
    std::vector<std::string> films;
    std::string output;
    bool exr_half = false, png_linear = false, dither = false, quiet = false;
};

struct GenLevelArgs {
    int rooms = 10;
    uint64_t seed = 1;
    std::string output = "level.json";
    bool mesh_only = false;
};

struct GenZonesArgs {
    std::string level;
    std::string output = "level.json";
    double voxel = 0.2;
    double opening = 0.8;
    std::optional<std::string> stats_json;
};

struct WalkArgs {
    std::string level;
    int frames = 100;
    std::optional<std::string> stats_json, output_pattern;
    std::string cull = "all";
    std::optional<int> width, height;
    int threads = 0;
    bool quiet = false;
    std::optional<std::string> part;  // "K/N": frames K, K + N, …
    bool mpi = false;
    double mpi_timeout = 30.0;
};

struct ViewArgs {
    RenderArgs render;  // the scene, its settings flags and camera: the view's start
    std::optional<std::string> replay, record, stats_json;
    std::vector<std::string> screenshots, captures;  // FRAME:FILE
};

struct InfoArgs {
    std::string scene;
};

void add_render_options(CLI::App& command, RenderArgs& args);
// The option table's command-line flags (render/render_options.h), but those in `except`.
void add_table_flags(CLI::App& command, RenderArgs& args,
                     std::initializer_list<std::string_view> except = {});
void add_info_options(CLI::App& command, InfoArgs& args);
void add_gen_level_options(CLI::App& command, GenLevelArgs& args);
void add_gen_zones_options(CLI::App& command, GenZonesArgs& args);
void add_walk_options(CLI::App& command, WalkArgs& args);
void add_merge_options(CLI::App& command, MergeArgs& args);
void add_view_options(CLI::App& command, ViewArgs& args);

// Each returns the process exit status; InputError propagates to main.
int run_render(const RenderArgs& args);
int run_info(const InfoArgs& args);
int run_gen_level(const GenLevelArgs& args);
int run_gen_zones(const GenZonesArgs& args);
int run_walk(const WalkArgs& args);
int run_merge(const MergeArgs& args);
int run_view(const ViewArgs& args);

}  // namespace glint
