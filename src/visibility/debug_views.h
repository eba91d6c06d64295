#pragma once

#include "film/image.h"
#include "scene/camera.h"
#include "scene/visibility_level.h"
#include "visibility/culler.h"

namespace glint {

// Blends the level's portals and anti-portals over a frame rendered from `camera`, without depth
// test, so that hidden ones show too: open portals green, shut ones red, the anti-portals the
// culler used this frame orange, the others blue.
void draw_level_overlay(Image& frame, const Camera& camera, const VisibilityLevel& level,
                        const VisibilityCuller& culler);

// A top-down (x–z) map of the level, `size` pixels on its longer side: every zone outlined and
// filled (green where visible, dark where not); portals (green open, red shut), anti-portals
// (orange used, blue not); the camera (white) with the edges of its horizontal field of view.
Image level_map(const VisibilityLevel& level, const Camera& camera, float aspect,
                const VisibilityCuller& culler, int size = 1024);

}  // namespace glint
