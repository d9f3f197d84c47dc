#include "scene/transform.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace eclair {

Transform Transform::placement(const Vec3& scale, const Vec3& rotationAxis, double degrees,
                               const Vec3& translation) {
    Transform t;
    glm::dmat3 s(1.0);
    s[0][0] = scale.x;
    s[1][1] = scale.y;
    s[2][2] = scale.z;
    glm::dmat3 r(1.0);
    if (degrees != 0.0) {
        // Rodrigues: R = cos I + sin [k]x + (1 - cos) k k^T, column-major.
        const Vec3 k = glm::normalize(rotationAxis);
        const double angle = degrees * std::numbers::pi / 180.0;
        const double c = std::cos(angle), sn = std::sin(angle), omc = 1.0 - c;
        r = glm::dmat3(c + k.x * k.x * omc, k.y * k.x * omc + k.z * sn, k.z * k.x * omc - k.y * sn,
                       k.x * k.y * omc - k.z * sn, c + k.y * k.y * omc, k.z * k.y * omc + k.x * sn,
                       k.x * k.z * omc + k.y * sn, k.y * k.z * omc - k.x * sn, c + k.z * k.z * omc);
    }
    t.linear = r * s;
    t.translation = translation;
    return t;
}

Vec3 Transform::normal(const Vec3& n) const {
    return glm::normalize(glm::transpose(glm::inverse(linear)) * n);
}

double Transform::determinant() const { return glm::determinant(linear); }

double Transform::uniformScale() const {
    // L = s R exactly when L^T L = s^2 I.
    const glm::dmat3 g = glm::transpose(linear) * linear;
    const double s2 = g[0][0];
    const double tolerance = 1e-12 * std::max(1.0, s2);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            double expected = i == j ? s2 : 0.0;
            if (std::abs(g[i][j] - expected) > tolerance) return 0.0;
        }
    }
    return std::sqrt(s2);
}

}  // namespace eclair
