#pragma once

#include "core/math.h"
#include "core/named_values.h"

namespace glint {

// How the camera maps directions to the image. Perspective is a pinhole, or a thin lens where
// the aperture is open; orthographic looks along parallel rays; equirectangular sees the whole
// sphere around the eye (longitude across, latitude down), for ray methods only.
enum class Projection : uint8_t { kPerspective, kOrthographic, kEquirectangular };

inline constexpr NamedValue<Projection> kProjectionNames[] = {
    {"perspective", Projection::kPerspective},
    {"orthographic", Projection::kOrthographic},
    {"equirectangular", Projection::kEquirectangular}};

// The camera. View space is right-handed, y up, looking down −z.
struct Camera {
    Mat4 world_from_view{1.0f};
    Projection projection = Projection::kPerspective;
    float vertical_fov_degrees = 45.0f;  // perspective
    float ortho_height = 2.0f;           // orthographic: the view's height in scene units
    // A thin lens (perspective only): its radius (0: a pinhole) and the distance along the view
    // direction of the plane in focus.
    float aperture_radius = 0.0f;
    float focus_distance = 1.0f;
    float near_clip = 0.01f;
    float far_clip = 10000.0f;

    static Camera look_at(Vec3 eye, Vec3 target, Vec3 up, float vertical_fov_degrees);

    Vec3 eye() const { return Vec3(world_from_view[3]); }
    Mat4 view_from_world() const { return glm::inverse(world_from_view); }
    // OpenGL convention: clip z in [−w, w] between the near and far planes. Equirectangular has
    // none; it is given its perspective's, which only the rasterizer (which refuses it) would use.
    Mat4 clip_from_view(float image_aspect) const;
    bool is_pinhole() const {
        return projection == Projection::kPerspective && aperture_radius == 0.0f;
    }
};

}  // namespace glint
