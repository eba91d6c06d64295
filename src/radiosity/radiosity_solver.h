#pragma once

#include <array>
#include <functional>
#include <vector>

#include "accel/accelerator.h"
#include "core/progress.h"
#include "radiosity/patch_mesh.h"
#include "scene/scene.h"

namespace glint {

// Progressive refinement radiosity (`radiosity`).
struct RadiositySettings {
    float patch_size = 0.0f;  // longest patch edge in scene units; 0: 1/12 of the scene's extent
    float threshold = 1e-3f;  // stop when the unshot power is below this share of the emitted
    int max_shots = 200000;   // and in any case after this many shots
};

struct RadiositySolution {
    std::vector<Color> radiance;                        // per patch, emission included
    std::vector<std::array<Color, 3>> corner_radiance;  // per patch: smoothed to its vertices
    int shots = 0;
    double residual = 0.0;  // unshot power over emitted power (luminance) when it stopped
    bool converged = false;
    bool stopped = false;  // stop_requested ended it before it converged or ran out of shots
    double seconds = 0.0;
    // Power bookkeeping (W, per channel) of the emissive patches: what they emitted, what the
    // patches absorbed, what left the scene (shot but received by no patch), and what is still
    // unshot. Punctual lights add to absorbed and unshot but not to emitted (their light that
    // misses every patch is not counted).
    glm::dvec3 emitted{0.0}, absorbed{0.0}, escaped{0.0}, unshot{0.0};
};

// The accelerator over the patch mesh's triangles that the solver casts its visibility rays
// with (and the raycast view looks the solution up with).
Scene patch_scene(const PatchMesh& mesh);

// Progressive refinement radiosity (Cohen et al. 1988): punctual lights first light the patches
// directly; then, again and again, the patch with the most unshot power shoots it to every
// patch it sees, until the unshot power is below settings.threshold of the emitted power or
// settings.max_shots patches have shot.
//
// The form factor from a receiver j to a shooter i is the point-to-patch factor at j's centroid,
// F ≈ Σ_s V(c_j, y_s) cosθ_j cosθ_s (A_i/S) / (π r² + A_i/S) over S points y_s of i (the
// centroids of its 1, 4 or 16 midpoint sub-triangles as j is far or near: the disc
// approximation of Wallace et al. 1989, finite as r → 0), each visibility V one ray through
// `visibility`. A shooter's factors are computed once, in parallel over receivers, and kept
// while they fit in memory, so a patch that shoots again pays no rays.
//
// `stop_requested` (Ctrl-C) is asked after every shot: the solution so far is a valid
// one, only darker where light has not yet bounced.
RadiositySolution solve_radiosity(const PatchMesh& mesh, const Scene& scene,
                                  const Accelerator& visibility, const RadiositySettings& settings,
                                  Progress* progress = nullptr,
                                  const std::function<bool()>& stop_requested = {});

}  // namespace glint
