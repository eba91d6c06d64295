#include "viewer/fly_camera.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {
constexpr float kMaxPitch = 1.55f;  // radians, just short of π/2: `up` never meets the view axis
}

FlyCamera::FlyCamera(const Camera& start, bool keep_start)
    : start_(start),
      moved_(!keep_start),
      eye_(start.eye()),
      fov_(start.vertical_fov_degrees),
      near_(start.near_clip),
      far_(start.far_clip) {
    const Vec3 f = -glm::normalize(Vec3(start.world_from_view[2]));
    yaw_ = std::atan2(f.x, -f.z);
    pitch_ = std::clamp(std::asin(std::clamp(f.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
}

Vec3 FlyCamera::forward() const {
    const float c = std::cos(pitch_);
    return {c * std::sin(yaw_), std::sin(pitch_), -c * std::cos(yaw_)};
}

void FlyCamera::move(float right, float up, float forward, bool level) {
    const Vec3 ahead = level ? Vec3(std::sin(yaw_), 0.0f, -std::cos(yaw_)) : this->forward();
    const Vec3 side(std::cos(yaw_), 0.0f, std::sin(yaw_));
    set_eye(eye_ + right * side + up * Vec3(0.0f, 1.0f, 0.0f) + forward * ahead);
}

void FlyCamera::set_eye(Vec3 eye) {
    moved_ = moved_ || eye != eye_;
    eye_ = eye;
}

void FlyCamera::turn(float yaw, float pitch) {
    if (yaw == 0.0f && pitch == 0.0f) return;
    moved_ = true;
    yaw_ = std::remainder(yaw_ + yaw, 2.0f * float(M_PI));
    pitch_ = std::clamp(pitch_ + pitch, -kMaxPitch, kMaxPitch);
}

Camera FlyCamera::camera() const {
    if (!moved_) return start_;
    Camera camera = Camera::look_at(eye_, target(), Vec3(0.0f, 1.0f, 0.0f), fov_);
    camera.near_clip = near_;
    camera.far_clip = far_;
    return camera;
}

}  // namespace glint
