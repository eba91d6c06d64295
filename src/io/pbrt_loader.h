#pragma once

#include <string>

#include "core/diagnostics.h"
#include "io/render_section.h"
#include "scene/scene.h"

namespace glint {

// Imports a pbrt-v4 scene (docs/scene-format.md, "pbrt-v4 scenes"): the subset the Bitterli
// scenes use and a little more — shapes trianglemesh, plymesh and sphere; materials diffuse,
// coateddiffuse, conductor, dielectric and interface; diffuse area lights, point, distant and
// constant infinite lights; the perspective camera; Film resolution, Sampler pixelsamples and
// Integrator maxdepth (into `render`); Transform, ConcatTransform, Translate, Scale, Rotate,
// LookAt, Identity, ReverseOrientation, AttributeBegin/End, Include. Everything else is warned
// about once by name; malformed input is an InputError naming the file and line.
void load_pbrt(const std::string& path, Scene& scene, Diagnostics& diagnostics,
               RenderSection* render);
// The same for a scene held in memory, `source` naming it in messages and `folder` the place
// its Include and plymesh file names are relative to.
void load_pbrt_from_string(const std::string& text, const std::string& source,
                           const std::string& folder, Scene& scene, Diagnostics& diagnostics,
                           RenderSection* render);

}  // namespace glint
