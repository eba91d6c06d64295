#pragma once

#include <cstdint>

#include "film/film.h"
#include "trace/render_context.h"

namespace glint {

// Light tracing, the "rays from the sun" direction: paths start on the lights (chosen by power),
// bounce by BSDF sampling in importance mode, and every vertex is connected to the pinhole
// camera through a shadow ray, its contribution splatted into the pixel it projects to. The
// light sources' own points are connected too (emitters seen directly); point lights are not
// (a camera ray never hits them either). Paths scatter at most settings.max_depth times, as in
// `path`, so the two converge to the same image.
//
// trace() follows a range of globally numbered paths, each with its own random stream, and
// splats them into one of the film's lanes; LightTracingPasses traces width × height paths a
// pass over the lanes, summed in lane order, so the image does not depend on the thread count.
class LightTracer {
  public:
    explicit LightTracer(const RenderContext& context);

    // Adds the splats of paths [first, first + count) (global path numbers) to `film`'s lane
    // `lane`; returns nothing else, so passes can be accumulated and checkpointed.
    void trace(uint64_t first, uint64_t count, uint64_t seed, Film& film, int lane) const;

  private:
    struct Splat {
        Film& film;
        int lane;
    };
    void trace_one(uint64_t path, uint64_t seed, const Splat& splat) const;
    // Splats a vertex at x (geometric normal ng) whose radiance towards the eye is
    // `radiance_to_eye(to_eye)`, when the eye sees it.
    template <typename F>
    void connect_to_camera(Vec3 x, Vec3 ng, const Splat& splat, F&& radiance_to_eye) const;

    const RenderContext& ctx_;
    Mat4 clip_from_world_, view_from_world_;
    float film_area_;  // of the image plane at distance 1 from the eye
    Vec3 eye_;
};

}  // namespace glint
