#pragma once

#include "film/image.h"
#include "raster/frame_buffer.h"
#include "scene/camera.h"

namespace glint {

// Screen-space ambient occlusion of a frame whose colours are its world-space normals
// (NormalsShader's) and whose depth buffer is the rasterizer's: per pixel, eight directions of
// the normal's cosine-weighted hemisphere (turned by a 4 × 4 interleaved pattern) are marched
// in eight steps out to `radius`; a direction is occluded where a step lies behind the depth
// buffer, by less than `radius` (nearer surfaces are taken to be that thick). The share of
// unoccluded directions, blurred over the pattern's 4 × 4 pixels among neighbours of like depth
// and normal, is the estimate of the `ao` integrator's value; 1 where nothing was drawn.
void screen_space_ambient_occlusion(const FrameBuffer& frame, const Camera& camera, float aspect,
                                    float radius, Image& out);

}  // namespace glint
