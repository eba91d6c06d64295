#pragma once

#include "core/ray.h"
#include "scene/camera.h"

namespace glint {

// Primary rays for a width × height image. The ray for a point of the image goes from the eye
// through that point on the near plane, un-projected from clip space into world space, so the
// ray tracer sees exactly what the rasterizer's projection shows.
class CameraRays {
  public:
    CameraRays(const Camera& camera, int width, int height);

    // film_position in pixels: (0, 0) is the top-left corner of the image, (width, height) the
    // bottom-right; pixel (x, y) covers [x, x+1) × [y, y+1). The direction is unit length.
    Ray generate(Vec2 film_position) const;

  private:
    glm::dmat4 world_from_clip_;
    Vec3 eye_;
    double width_, height_;
};

}  // namespace glint
