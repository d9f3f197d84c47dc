// cpu_error_bounds.h — how far the reference's double hit points may be from their surfaces, and
// where spawned rays start (pbrt's error bounds, in double): a hit carries a conservative
// per-axis bound on its point's absolute error, and a spawned ray starts that far off the
// surface along the geometric normal, rounded one double further away per component.
#pragma once

#include <limits>

#include "scene/scene.h"

namespace eclair::cpu {

// gamma(n) = n u / (1 - n u), u = 2^-53: the relative error bound of n rounded double operations.
constexpr double gamma(int n) {
    constexpr double u = std::numeric_limits<double>::epsilon() * 0.5;
    return n * u / (1.0 - n * u);
}

// The origin of a ray spawned from hit point p, whose per-axis absolute error is at most
// `error`, on side `side` (+1: the side n points to, -1: the other) of a surface with unit
// geometric normal n: p + side * n * dot(|n|, error), each component then moved one double
// further from the surface.
Vec3 spawnOrigin(const Vec3& p, const Vec3& error, const Vec3& n, double side);

// How far a shadow ray from `origin` to a light at `light` is traced: the distance, less a bound
// on the rounding of it and of an occluder's distance there, so a surface the light sits on does
// not shadow it.
double shadowRayLength(const Vec3& origin, const Vec3& light);

}  // namespace eclair::cpu
