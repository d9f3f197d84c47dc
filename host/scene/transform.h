// transform.h — an affine placement of imported geometry: scale, then rotate, then translate.
#pragma once

#include <glm/mat3x3.hpp>

#include "scene/scene.h"

namespace eclair {

struct Transform {
    glm::dmat3 linear{1.0};  // scale and rotation
    Vec3 translation{0.0};

    static Transform placement(const Vec3& scale, const Vec3& rotationAxis, double degrees,
                               const Vec3& translation);

    Vec3 point(const Vec3& p) const { return linear * p + translation; }
    Vec3 vector(const Vec3& v) const { return linear * v; }
    // Unit normal transformed by the inverse transpose.
    Vec3 normal(const Vec3& n) const;
    double determinant() const;
    // The common factor when the linear part is a rotation times a uniform scale; 0 otherwise.
    double uniformScale() const;
};

}  // namespace eclair
