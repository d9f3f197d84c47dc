#include "cpu_geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

namespace eclair::cpu {
namespace {

// Solutions of |o + t d - c|^2 = r^2 as a quadratic a t^2 + b t + c = 0, ascending.
bool solveSphere(const Sphere& s, const Ray& ray, double& tNear, double& tFar) {
    Vec3 oc = ray.origin - s.center;
    double a = glm::dot(ray.direction, ray.direction);
    double halfB = glm::dot(oc, ray.direction);
    double c = glm::dot(oc, oc) - s.radius * s.radius;
    double quarterDiscriminant = halfB * halfB - a * c;
    if (quarterDiscriminant < 0.0) return false;
    double root = std::sqrt(quarterDiscriminant);
    // q has the sign of -halfB, so neither root cancels catastrophically.
    double q = halfB > 0.0 ? -(halfB + root) : -(halfB - root);
    if (q == 0.0) return false;
    tNear = q / a;
    tFar = c / q;
    if (tNear > tFar) std::swap(tNear, tFar);
    return true;
}

std::optional<double> solvePlane(const Plane& p, const Ray& ray) {
    double along = glm::dot(ray.direction, p.normal);
    if (along == 0.0) return std::nullopt;
    return glm::dot(p.point - ray.origin, p.normal) / along;
}

Vec3 filterOf(const Scene& scene, std::uint32_t material) {
    const Material& m = scene.materials[material];
    return m.kt * m.diffuse;
}

}  // namespace

std::optional<SurfaceHit> nearestHit(const Scene& scene, const Ray& ray) {
    std::optional<SurfaceHit> best;
    auto consider = [&](double t, auto normalAt, std::uint32_t material) {
        if (!(t > 0.0) || (best && t >= best->t)) return;
        SurfaceHit hit;
        hit.t = t;
        hit.point = ray.origin + t * ray.direction;
        hit.outwardNormal = normalAt(hit.point);
        hit.material = material;
        best = hit;
    };
    for (const Sphere& s : scene.spheres) {
        double t0, t1;
        if (!solveSphere(s, ray, t0, t1)) continue;
        auto normal = [&](const Vec3& p) { return glm::normalize(p - s.center); };
        consider(t0 > 0.0 ? t0 : t1, normal, s.material);
    }
    for (const Plane& p : scene.planes) {
        if (auto t = solvePlane(p, ray)) {
            consider(*t, [&](const Vec3&) { return p.normal; }, p.material);
        }
    }
    return best;
}

Vec3 shadowTransmittance(const Scene& scene, const Ray& ray, double distance) {
    Vec3 light(1.0);
    auto cross = [&](double t, std::uint32_t material) {
        if (t > 0.0 && t < distance) light *= filterOf(scene, material);
    };
    for (const Sphere& s : scene.spheres) {
        double t0, t1;
        if (!solveSphere(s, ray, t0, t1)) continue;
        cross(t0, s.material);
        cross(t1, s.material);
    }
    for (const Plane& p : scene.planes) {
        if (auto t = solvePlane(p, ray)) cross(*t, p.material);
    }
    return light;
}

Vec3 spawnOrigin(const Vec3& p, const Vec3& n, double side) {
    double magnitude = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return p + (side * kSpawnEpsilon * (1.0 + magnitude)) * n;
}

}  // namespace eclair::cpu
