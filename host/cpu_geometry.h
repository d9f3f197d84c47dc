// cpu_geometry.h — the CPU reference's own ray/surface intersection, in double precision.
// Deliberately independent of the shaders (no shared code), so a bug in either shows up as an
// image difference in the parity tests.
#pragma once

#include <optional>

#include "scene.h"

namespace eclair::cpu {

struct Ray {
    Vec3 origin;
    Vec3 direction;  // unit length
};

struct SurfaceHit {
    double t = 0.0;
    Vec3 point;
    Vec3 outwardNormal;  // unit geometric normal, to the outside of the surface
    std::uint32_t material = 0;
};

// Nearest surface with t > 0 along the ray.
std::optional<SurfaceHit> nearestHit(const Scene& scene, const Ray& ray);

// Per-channel fraction of light that survives from ray.origin to ray.origin + distance *
// ray.direction: each surface crossed multiplies it by kt * Sd of that surface.
Vec3 shadowTransmittance(const Scene& scene, const Ray& ray, double distance);

// Spawned rays start at p + side * n * kSpawnEpsilon * (1 + max|p_i|): the same scale-aware
// policy as the shaders (a test pins the two constants together).
inline constexpr double kSpawnEpsilon = 1.0e-4;
Vec3 spawnOrigin(const Vec3& p, const Vec3& n, double side);

}  // namespace eclair::cpu
