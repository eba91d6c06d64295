#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace glint {

struct RenderArgs {
    std::string scene;  // empty: the built-in default scene
    std::string output = "render.png";
    std::optional<int> width, height, spp, max_depth, light_samples;
    std::string accelerator = "embree";
    std::optional<std::string> integrator, shading, fog_evaluation, filter, sampler;
    std::optional<uint64_t> seed;
    int threads = 0;
    float exposure = 0.0f;
    std::string tone_map = "clamp";
    bool exr_half = false;
    bool png_linear = false;
    bool dither = false;
    std::optional<std::string> eye, look_at, up;
    std::optional<float> fov;
    bool quiet = false;
    bool no_next_event = false;
    std::optional<double> checkpoint_every, preview_every;
    bool resume = false;
    std::optional<float> mlt_large_step, mlt_sigma, patch_size, radiosity_threshold;
    std::optional<int> mlt_bootstrap, mlt_chains;
    std::optional<std::string> radiosity_view;
    std::optional<std::string> cull, stats_json, map;
    bool stats = false, overlay = false;
};

struct GenLevelArgs {
    int rooms = 10;
    uint64_t seed = 1;
    std::string output = "level.json";
};

struct WalkArgs {
    std::string level;
    int frames = 100;
    std::optional<std::string> stats_json, output_pattern;
    std::string cull = "all";
    std::optional<int> width, height;
    int threads = 0;
    bool quiet = false;
};

struct InfoArgs {
    std::string scene;
};

void add_render_options(CLI::App& command, RenderArgs& args);
void add_info_options(CLI::App& command, InfoArgs& args);
void add_gen_level_options(CLI::App& command, GenLevelArgs& args);
void add_walk_options(CLI::App& command, WalkArgs& args);

// Each returns the process exit status; InputError propagates to main.
int run_render(const RenderArgs& args);
int run_info(const InfoArgs& args);
int run_gen_level(const GenLevelArgs& args);
int run_walk(const WalkArgs& args);

}  // namespace glint
