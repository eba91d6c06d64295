#pragma once

#include <string>

#include "core/ray.h"
#include "core/rng.h"
#include "film/image.h"
#include "trace/render_context.h"

namespace glint {

// The closed set of integrators; dispatched with a switch, not virtual calls, so the same code
// can later run on a GPU.
enum class IntegratorKind {
    kNormals,    // world-space shading normal of the first hit
    kDepth,      // distance from the eye to the first hit, in scene units; 0 where nothing is hit
    kRaycast,    // first hit with direct lighting and shadows
    kWhitted,    // recursive: mirror reflection, refraction with Fresnel, shadows
    kRaster,     // not a ray integrator: the scene drawn by the software rasterizer
    kPath,       // Monte Carlo path tracing with next-event estimation and MIS
    kLight,      // light tracing: paths from the lights, splatted through the camera
    kMlt,        // Metropolis light transport over path-traced paths (primary sample space)
    kRadiosity,  // diffuse global illumination solved on patches, shown by raster or raycast
};

// Throws InputError (naming `place`, e.g. "--integrator") for a name glint does not know.
IntegratorKind parse_integrator(const std::string& name, const std::string& file = "",
                                const std::string& place = "--integrator");
std::string integrator_names();  // for help texts and error messages
ImageContent integrator_content(IntegratorKind kind);

// The value one camera ray contributes to its pixel.
Color integrate(IntegratorKind kind, const RenderContext& context, const Ray& ray, Rng& rng);

}  // namespace glint
