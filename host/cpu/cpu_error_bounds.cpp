#include "cpu/cpu_error_bounds.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace eclair::cpu {

Vec3 spawnOrigin(const Vec3& p, const Vec3& error, const Vec3& n, double side) {
    const double distance = glm::dot(glm::abs(n), error);
    const Vec3 offset = (side * distance) * n;
    Vec3 origin = p + offset;
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0.0) origin[i] = std::nextafter(origin[i], inf);
        else if (offset[i] < 0.0) origin[i] = std::nextafter(origin[i], -inf);
    }
    return origin;
}

double shadowRayLength(const Vec3& origin, const Vec3& light) {
    const double length = glm::length(light - origin);
    const double scale = std::max({std::abs(light.x), std::abs(light.y), std::abs(light.z)});
    return length - gamma(16) * (length + scale);
}

}  // namespace eclair::cpu
