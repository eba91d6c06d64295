#pragma once

#include <string>

#include "app/commands.h"
#include "io/image_io.h"
#include "render/render_job.h"
#include "render/render_settings.h"
#include "scene/scene.h"
#include "trace/progressive_renderer.h"

namespace glint {

// A render's job as the command line gives it: the scene with its overrides, the settings, how
// the image is written and the progressive options (render_command.cpp).
struct PreparedRender {
    Scene scene;
    RenderSettings settings;
    ImageWriteOptions write;
    ProgressiveOptions progressive;
};
// `report`: print the scene's warnings (an MPI rank other than 0 does not).
PreparedRender prepare_render(const RenderArgs& args, bool report);

// Throws InputError for a flag --part or --mpi cannot honour (statistics, maps, previews).
void check_farm_flags(const RenderArgs& args);
// "K/N" (0 ≤ K < N) of `flag`.
PartSpec parse_part(const std::string& text, const std::string& flag);
// The film a farm's part or chunk renders: `shares` of the job, nothing else.
PartialFilm render_film_of(const PreparedRender& job, const ShareSet& shares, Progress* progress);

int render_part(const RenderArgs& args, PreparedRender& job);
int render_with_mpi(const RenderArgs& args);  // mpi_commands.cpp; an error without MPI
int walk_with_mpi(const WalkArgs& args);

}  // namespace glint
