#pragma once

#include "scene/camera.h"

namespace glint {

// A first-person camera: an eye, a heading (yaw about +y) and a pitch, with +y up. Built from
// any camera, which it gives back as it is until it first moves or turns; from then on it gives
// the Camera that `glint render --eye E --look-at E+forward --up 0,1,0 --fov F` makes, bit for
// bit, so a view can be reproduced offline.
class FlyCamera {
  public:
    // Without `keep_start`, camera() is built from the eye, heading and pitch from the first.
    explicit FlyCamera(const Camera& start, bool keep_start = true);

    // Moves by `right` (scene units, level), `up` (along +y) and `forward`: along the view, or
    // with `level` along its horizontal direction (walking keeps the eye's height).
    void move(float right, float up, float forward, bool level);
    // Turns by the given angles in radians; the pitch stays short of straight up or down.
    void turn(float yaw, float pitch);
    void set_eye(Vec3 eye);
    bool moved() const { return moved_; }  // since it was built: camera() is no longer the start

    Vec3 eye() const { return eye_; }
    Vec3 forward() const;
    Vec3 target() const { return eye_ + forward(); }
    float fov() const { return fov_; }
    Camera camera() const;

  private:
    Camera start_;
    bool moved_ = false;
    Vec3 eye_;
    float yaw_ = 0.0f, pitch_ = 0.0f;  // yaw 0 looks down −z
    float fov_, near_, far_;
};

}  // namespace glint
