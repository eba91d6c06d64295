#include "io/gltf_texture_transform.h"

#include <cmath>

#include "io/gltf_values.h"

namespace glint {

namespace {

Vec2 pair_or(const tinygltf::Value& e, const char* key, double fallback) {
    glm::dvec2 v(fallback);
    if (e.Has(key) && e.Get(key).IsArray() && e.Get(key).ArrayLen() == 2)
        for (int i = 0; i < 2; ++i)
            if (e.Get(key).Get(i).IsNumber() || e.Get(key).Get(i).IsInt())
                v[i] = e.Get(key).Get(i).GetNumberAsDouble();
    return Vec2(v);
}

}  // namespace

Mat3 gltf_texture_transform(const tinygltf::Value& extension) {
    if (!extension.IsObject()) return Mat3(1.0f);
    const Vec2 offset = pair_or(extension, "offset", 0.0), scale = pair_or(extension, "scale", 1.0);
    const float r = float(gltf_number_or(extension, "rotation", 0.0));
    const Mat3 translation(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const Mat3 rotation(std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1);
    const Mat3 scaling(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    const Mat3 m = translation * rotation * scaling;
    for (int c = 0; c < 3; ++c)
        if (!is_finite(m[c])) return Mat3(1.0f);
    return m;
}

}  // namespace glint
