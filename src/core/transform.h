#pragma once

#include "core/bounds.h"
#include "core/math.h"

namespace glint {

// An affine transform with its inverse kept beside it, so that rays can move into object space
// and normals back out (by the inverse transpose) without inverting per query.
struct Transform {
    Mat4 matrix{1.0f};
    Mat4 inverse{1.0f};

    static Transform from_matrix(const Mat4& m);
    static Transform translate(Vec3 offset);
    static Transform scale(Vec3 factors);
    static Transform rotate(float degrees, Vec3 axis);

    Transform operator*(const Transform& rhs) const {
        return {matrix * rhs.matrix, rhs.inverse * inverse};
    }

    GLINT_HD Vec3 point(Vec3 p) const { return Vec3(matrix * Vec4(p, 1.0f)); }
    GLINT_HD Vec3 vector(Vec3 v) const { return Vec3(matrix * Vec4(v, 0.0f)); }
    // Normals transform by the inverse transpose; the result is not normalised.
    GLINT_HD Vec3 normal(Vec3 n) const { return Vec3(glm::transpose(inverse) * Vec4(n, 0.0f)); }
    GLINT_HD Vec3 inverse_point(Vec3 p) const { return Vec3(inverse * Vec4(p, 1.0f)); }
    GLINT_HD Vec3 inverse_vector(Vec3 v) const { return Vec3(inverse * Vec4(v, 0.0f)); }

    Bounds3 apply(const Bounds3& b) const;
    // Mirroring transforms flip triangle winding, which matters for front faces.
    bool flips_handedness() const { return glm::determinant(Mat3(matrix)) < 0.0f; }
};

}  // namespace glint
