#pragma once

#include "core/ray.h"
#include "scene/camera.h"

namespace glint {

// Primary rays for a width × height image. A perspective or orthographic ray goes through its
// point of the image on the near plane, un-projected from clip space into world space, so the
// ray tracer sees exactly what the rasterizer's projection shows; a thin lens moves its origin
// across the aperture and aims it at the same point of the plane in focus; equirectangular rays
// leave the eye in the direction of their longitude and latitude.
class CameraRays {
  public:
    CameraRays(const Camera& camera, int width, int height);

    // film_position in pixels: (0, 0) is the top-left corner of the image, (width, height) the
    // bottom-right; pixel (x, y) covers [x, x+1) × [y, y+1). lens_sample in [0, 1)² picks the
    // point of the aperture (unused by a pinhole). The direction is unit length.
    Ray generate(Vec2 film_position, Vec2 lens_sample = Vec2(0.5f)) const;
    // Whether rays read their lens sample: pixel loops draw one only then, so that a closed
    // aperture gives the pinhole's image exactly.
    bool uses_lens() const { return camera_.aperture_radius > 0.0f; }

  private:
    Camera camera_;
    glm::dmat4 world_from_clip_;
    glm::dmat3 world_from_view_directions_;
    Vec3 eye_;
    double width_, height_;
};

}  // namespace glint
