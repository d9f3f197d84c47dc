#include "scene/camera_basis.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace eclair {

CameraBasis cameraBasis(const Camera& camera, int width, int height) {
    CameraBasis b;
    b.w = glm::normalize(camera.at - camera.from);
    b.u = glm::normalize(glm::cross(b.w, camera.up));
    b.v = glm::cross(b.u, b.w);
    b.tanHalfFov = std::tan(camera.fov * std::numbers::pi / 360.0);
    b.width = double(width);
    b.height = double(height);
    b.aspect = b.width / b.height;
    return b;
}

Vec3 CameraBasis::direction(double fx, double fy) const {
    const double sx = (2.0 * fx / width - 1.0) * aspect;
    const double sy = 1.0 - 2.0 * fy / height;
    return glm::normalize(w + tanHalfFov * (sx * u + sy * v));
}

CameraBasis::FilmPoint CameraBasis::film(const Vec3& d) const {
    const double z = glm::dot(d, w);
    if (!(z > 0.0)) return {0.0, 0.0, z};
    const double sx = glm::dot(d, u) / (z * tanHalfFov), sy = glm::dot(d, v) / (z * tanHalfFov);
    return {(sx / aspect + 1.0) * 0.5 * width, (1.0 - sy) * 0.5 * height, z};
}

}  // namespace eclair
