#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/bounds.h"
#include "core/parallel.h"
#include "raster/frame_buffer.h"
#include "raster/g_buffer.h"
#include "scene/light.h"
#include "shading/fog_context.h"

namespace glint {

struct ShaderUniforms;

// What light culling left the lighting pass to do.
struct LightCullingStats {
    uint64_t pixels = 0;             // lit: something was drawn there
    uint64_t light_evaluations = 0;  // over the lit pixels, the lights each was shaded with
    // Of those, the lights that reach the pixel: what exact culling would leave. Counted only
    // when the stats are asked for.
    uint64_t lights_in_range = 0;
    uint32_t most_lights_in_a_tile = 0;  // in one cluster
};

// Appends to `out`, in increasing order, those of `candidates` (indices into `lights`; null:
// all of them) that may light a point inside `bounds`: directional lights and lights of
// unlimited range everywhere, point and spot lights where the sphere of their range meets the
// box (sample_light gives nothing past the range), with a margin for the rounding of distances.
void lights_reaching(const std::vector<Light>& lights, const std::vector<uint32_t>* candidates,
                     const Bounds3& bounds, std::vector<uint32_t>& out);

// Screen tiles of this many pixels on a side share one list of lights.
inline constexpr int kLightTileSize = 16;

// The lighting pass of deferred shading: every pixel of `target` something was drawn in gets
// the colour PhongShader (fogged as FoggedShader does, where `fog` is given) gives the surface
// the G-buffer holds there, in the same arithmetic. The punctual lights are culled per cluster:
// a tile (kLightTileSize) cut into slices of its depth range, against the box around the
// cluster's points, from a list cut for the tile, itself cut from one for the 4 × 4 tiles
// around it. The area lights and the environment light every pixel. `u` is everything but
// the material, which each pixel names. `group_done`, when given, is called with each group of
// tiles once it is lit (in parallel, on the thread that lit it, which may write its pixels).
void light_g_buffer(const GBuffer& g, const ShaderUniforms& u, const SceneFog* fog,
                    FrameBuffer& target, const std::function<void(const Tile&)>& group_done,
                    LightCullingStats* stats);

}  // namespace glint
