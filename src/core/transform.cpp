#include "core/transform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace glint {

Transform Transform::from_matrix(const Mat4& m) { return {m, glm::inverse(m)}; }

Transform Transform::translate(Vec3 offset) {
    return {glm::translate(Mat4(1.0f), offset), glm::translate(Mat4(1.0f), -offset)};
}

Transform Transform::scale(Vec3 factors) {
    return {glm::scale(Mat4(1.0f), factors), glm::scale(Mat4(1.0f), 1.0f / factors)};
}

Transform Transform::rotate(float degrees, Vec3 axis) {
    Mat4 m = glm::rotate(Mat4(1.0f), glm::radians(degrees), glm::normalize(axis));
    return {m, glm::transpose(m)};
}

Bounds3 Transform::apply(const Bounds3& b) const {
    Bounds3 out;
    if (b.empty()) return out;
    for (int i = 0; i < 8; ++i) out.grow(point(b.corner(i)));
    return out;
}

}  // namespace glint
