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
};

struct InfoArgs {
    std::string scene;
};

void add_render_options(CLI::App& command, RenderArgs& args);
void add_info_options(CLI::App& command, InfoArgs& args);

// Each returns the process exit status; InputError propagates to main.
int run_render(const RenderArgs& args);
int run_info(const InfoArgs& args);

}  // namespace glint
