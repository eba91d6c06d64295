#pragma once

#include <cstdint>

#include "core/math.h"

namespace glint {

// Light from infinitely far away in every direction. With a map, an equirectangular image
// (Scene::textures[map], linear RGB radiance) scaled by `intensity` and turned by `rotation`
// about +y; without one, the scene's constant `background`.
//
// The map's convention is Blender's for a y-up world, so an image lights glint and Cycles
// alike: column u ∈ [0, 1) is the azimuth φ = 2π(u − ½) from +x towards +z (the image's centre
// looks along +x, its quarter to the right along +z), row v ∈ [0, 1) the polar angle θ = πv
// from +y (the top row is straight up). A positive rotation turns the map counter-clockwise
// seen from above (+x towards −z).
struct Environment {
    int32_t map = -1;
    float intensity = 1.0f;
    float rotation_degrees = 0.0f;

    bool has_map() const { return map >= 0; }
};

}  // namespace glint
