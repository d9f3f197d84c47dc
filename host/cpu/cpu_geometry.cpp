#include "cpu/cpu_geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "cpu/cpu_bvh_traversal.h"
#include "cpu/cpu_error_bounds.h"
#include "path_signature.h"

namespace eclair::cpu {
namespace {

static_assert(gpu::kBvhMaxFirst <= gpu::kSurfaceIndexMask, "every primitive's index fits a surface id");
static_assert(static_cast<std::uint32_t>(PrimitiveKind::Cone) < gpu::kSurfacePlane, "planes are a kind of their own");

// Ascending solutions of a t^2 + 2 halfB t + c = 0; the root that would cancel is taken from the
// product of the roots instead. False without real roots.
bool solveQuadratic(double a, double halfB, double c, double& t0, double& t1) {
    if (a == 0.0) {
        if (halfB == 0.0) return false;
        t0 = t1 = -c / (2.0 * halfB);
        return true;
    }
    double quarterDiscriminant = halfB * halfB - a * c;
    if (quarterDiscriminant < 0.0) return false;
    double q = -(halfB + std::copysign(std::sqrt(quarterDiscriminant), halfB));
    if (q == 0.0) {
        t0 = t1 = 0.0;
        return true;
    }
    t0 = q / a;
    t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

bool solveSphere(const Sphere& s, const Ray& ray, double& tNear, double& tFar) {
    Vec3 oc = ray.origin - s.center;
    return solveQuadratic(glm::dot(ray.direction, ray.direction), glm::dot(oc, ray.direction),
                          glm::dot(oc, oc) - s.radius * s.radius, tNear, tFar);
}

// Triangle by the watertight test of Woop, Benthin and Wald (JCGT 2013), in double: the vertices
// are moved into a frame where the ray is the +z axis through the origin, each vertex once, so
// that the 2D edge functions of two triangles sharing an edge (or a vertex) are computed from the
// same numbers. An edge function is the difference of two rounded products, whose sign is exact
// for those numbers, so a ray cannot pass between triangles at an edge or at a vertex. (A 3D
// signed-volume test, det(p - o, q - o, d), is exact per edge but not at vertices: around a
// shared vertex its rounded signs can be inconsistent, and the watertightness test caught rays
// passing through.) A hit has all three of one sign (zeros allowed); the weights are the
// barycentric coordinates.
bool solveTriangle(const Triangle& tri, const Ray& ray, double& t, Vec3& weights) {
    const Vec3& d = ray.direction;
    const Vec3 magnitude = glm::abs(d);
    const int z = magnitude.x > magnitude.y ? (magnitude.x > magnitude.z ? 0 : 2)
                                            : (magnitude.y > magnitude.z ? 1 : 2);
    int x = (z + 1) % 3, y = (z + 2) % 3;
    if (d[z] < 0.0) std::swap(x, y);  // keep the handedness
    const double shearX = d[x] / d[z], shearY = d[y] / d[z], scaleZ = 1.0 / d[z];

    struct Projected {
        double x, y, z;
    };
    auto project = [&](const Vec3& vertex) {
        const Vec3 p = vertex - ray.origin;
        return Projected{p[x] - shearX * p[z], p[y] - shearY * p[z], scaleZ * p[z]};
    };
    const Projected a = project(tri.vertex[0]), b = project(tri.vertex[1]), c = project(tri.vertex[2]);
    const double e0 = c.x * b.y - c.y * b.x;  // opposite vertex 0
    const double e1 = a.x * c.y - a.y * c.x;
    const double e2 = b.x * a.y - b.y * a.x;
    const bool anyNegative = e0 < 0.0 || e1 < 0.0 || e2 < 0.0;
    const bool anyPositive = e0 > 0.0 || e1 > 0.0 || e2 > 0.0;
    if (anyNegative && anyPositive) return false;
    const double sum = e0 + e1 + e2;
    if (sum == 0.0) return false;  // the ray lies in the triangle's plane
    weights = Vec3(e0, e1, e2) / sum;
    t = weights.x * a.z + weights.y * b.z + weights.z * c.z;
    return true;
}

// An orthonormal frame with the cone's axis as z: the surface is x^2 + y^2 = (rb + k z)^2 for
// 0 <= z <= length.
struct ConeFrame {
    Vec3 x, y, z;
    double length, slope;
};

ConeFrame frameOf(const Cone& cone) {
    ConeFrame f;
    Vec3 axis = cone.apex - cone.base;
    f.length = glm::length(axis);
    f.z = axis / f.length;
    Vec3 helper = std::abs(f.z.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    f.x = glm::normalize(glm::cross(helper, f.z));
    f.y = glm::cross(f.z, f.x);
    f.slope = (cone.apexRadius - cone.baseRadius) / f.length;
    return f;
}

// Roots with their validity (inside the cone's height range).
bool solveCone(const Cone& cone, const Ray& ray, double t[2], bool valid[2]) {
    const ConeFrame f = frameOf(cone);
    const Vec3 rel = ray.origin - cone.base;
    const Vec3 o{glm::dot(rel, f.x), glm::dot(rel, f.y), glm::dot(rel, f.z)};
    const Vec3 d{glm::dot(ray.direction, f.x), glm::dot(ray.direction, f.y),
                 glm::dot(ray.direction, f.z)};
    const double radiusAtOrigin = cone.baseRadius + f.slope * o.z;
    const double a = d.x * d.x + d.y * d.y - f.slope * f.slope * d.z * d.z;
    const double halfB = o.x * d.x + o.y * d.y - f.slope * d.z * radiusAtOrigin;
    const double c = o.x * o.x + o.y * o.y - radiusAtOrigin * radiusAtOrigin;
    if (!solveQuadratic(a, halfB, c, t[0], t[1])) return false;
    for (int i = 0; i < 2; ++i) {
        const double z = o.z + t[i] * d.z;
        valid[i] = z >= 0.0 && z <= f.length;
    }
    return true;
}

Vec3 coneNormal(const Cone& cone, const Vec3& p) {
    const ConeFrame f = frameOf(cone);
    const Vec3 rel = p - cone.base;
    const double x = glm::dot(rel, f.x), y = glm::dot(rel, f.y), z = glm::dot(rel, f.z);
    // Gradient of x^2 + y^2 - r(z)^2, halved.
    const Vec3 gradient = x * f.x + y * f.y - f.slope * (cone.baseRadius + f.slope * z) * f.z;
    const double length = glm::length(gradient);
    if (length == 0.0) return f.slope < 0.0 ? f.z : -f.z;  // the tip of a pointed cone
    return gradient / length;
}

std::optional<double> solvePlane(const Plane& p, const Ray& ray) {
    double along = glm::dot(ray.direction, p.normal);
    if (along == 0.0) return std::nullopt;
    return glm::dot(p.point - ray.origin, p.normal) / along;
}

// The hit point moved along its radius onto the sphere, with its error bound: pbrt's
// re-projection, gamma(5) |p - c| per component, plus the rounding of adding the centre back.
Vec3 reprojectOntoSphere(const Sphere& s, const Vec3& p, Vec3& error) {
    const Vec3 f = p - s.center;
    const double length = glm::length(f);
    const Vec3 onSurface = length > 0.0 ? f * (s.radius / length) : f;
    const Vec3 point = s.center + onSurface;
    error = gamma(6) * glm::abs(onSurface) + gamma(2) * glm::abs(point);
    return point;
}

// The hit point moved across the axis onto the cone, its height kept, with its error bound: the
// rounding of the frame (a few u of the height and the radius) and of adding the base back. At
// the tip of a pointed cone there is no direction to move along: the point stays, and its
// distance from the surface, |radial| - r(h) computed, enters the bound.
Vec3 reprojectOntoCone(const Cone& cone, const Vec3& p, Vec3& error) {
    const ConeFrame f = frameOf(cone);
    const Vec3 rel = p - cone.base;
    const double x = glm::dot(rel, f.x), y = glm::dot(rel, f.y), z = glm::dot(rel, f.z);
    const double radial = std::sqrt(x * x + y * y), radius = cone.baseRadius + f.slope * z;
    const double scale = std::abs(z) + std::abs(radius) + radial;
    if (radial == 0.0) {
        error = Vec3(std::abs(radius) + gamma(16) * scale) + gamma(2) * glm::abs(p);
        return p;
    }
    const double s = radius / radial;
    const Vec3 point = cone.base + (z * f.z + (s * x) * f.x + (s * y) * f.y);
    error = Vec3(gamma(16) * scale) + gamma(2) * (glm::abs(point) + glm::abs(cone.base));
    return point;
}

// The triangle's point at these barycentric weights, with pbrt's bound gamma(7) sum |w_i v_i|.
Vec3 interpolateTriangle(const Triangle& t, const Vec3& w, Vec3& error) {
    const Vec3 a = w.x * t.vertex[0], b = w.y * t.vertex[1], c = w.z * t.vertex[2];
    error = gamma(7) * (glm::abs(a) + glm::abs(b) + glm::abs(c));
    return a + b + c;
}

// A plane hit o + t d: its distance from the plane is off by the rounding of t's numerator
// dot(point - o, n) (of the size of |point| + |o| along n) and of o + t d (|p| along n). Only that
// distance matters for spawning along n, so the bound is returned along n: |n| e, whose
// dot(|n|, .) is e. The margin also covers a spawned ray's own plane test from there.
Vec3 planeHitError(const Plane& plane, const Vec3& origin, const Vec3& p) {
    const Vec3 n = glm::abs(plane.normal);
    const double e = gamma(8) * (glm::dot(n, glm::abs(plane.point)) + glm::dot(n, glm::abs(origin)) +
                                 glm::dot(n, glm::abs(p)));
    return e * n;
}

}  // namespace

SceneGeometry::SceneGeometry(const Scene& scene, PrimitiveSearch search)
    : scene_(scene), search_(search), primitives_(boundedPrimitives(scene)) {
    if (search_ == PrimitiveSearch::Bvh) {
        bvh_ = buildBvh(boundsOf(scene, primitives_));
        std::vector<PrimitiveRef> ordered;
        ordered.reserve(primitives_.size());
        for (std::uint32_t index : bvh_.order) ordered.push_back(primitives_[index]);
        primitives_ = std::move(ordered);
    }
}

bool SceneGeometry::intersect(PrimitiveRef ref, const Ray& ray, double tMax, Candidate& out) const {
    double t = 0.0;
    Vec3 weights(0.0);
    switch (ref.kind) {
    case PrimitiveKind::Sphere: {
        double t0, t1;
        if (!solveSphere(scene_.spheres[ref.index], ray, t0, t1)) return false;
        t = t0 > 0.0 ? t0 : t1;
        break;
    }
    case PrimitiveKind::Triangle:
        if (!solveTriangle(scene_.triangles[ref.index], ray, t, weights)) return false;
        break;
    case PrimitiveKind::Cone: {
        double roots[2];
        bool valid[2];
        if (!solveCone(scene_.cones[ref.index], ray, roots, valid)) return false;
        t = valid[0] && roots[0] > 0.0 ? roots[0] : (valid[1] ? roots[1] : -1.0);
        break;
    }
    }
    if (!(t > 0.0 && t < tMax)) return false;
    out = {t, ref, weights};
    return true;
}

int SceneGeometry::crossings(PrimitiveRef ref, const Ray& ray, double distance) const {
    auto inside = [&](double t) { return t > 0.0 && t < distance; };
    switch (ref.kind) {
    case PrimitiveKind::Sphere: {
        double t0, t1;
        if (!solveSphere(scene_.spheres[ref.index], ray, t0, t1)) return 0;
        return int(inside(t0)) + int(inside(t1));
    }
    case PrimitiveKind::Triangle: {
        double t;
        Vec3 weights;
        return solveTriangle(scene_.triangles[ref.index], ray, t, weights) && inside(t) ? 1 : 0;
    }
    case PrimitiveKind::Cone: {
        double roots[2];
        bool valid[2];
        if (!solveCone(scene_.cones[ref.index], ray, roots, valid)) return 0;
        return int(valid[0] && inside(roots[0])) + int(valid[1] && inside(roots[1]));
    }
    }
    return 0;
}

std::uint32_t SceneGeometry::materialOf(PrimitiveRef ref) const {
    switch (ref.kind) {
    case PrimitiveKind::Sphere: return scene_.spheres[ref.index].material;
    case PrimitiveKind::Triangle: return scene_.triangles[ref.index].material;
    case PrimitiveKind::Cone: return scene_.cones[ref.index].material;
    }
    return 0;
}

SurfaceHit SceneGeometry::surfaceAt(const Candidate& c, const Ray& ray) const {
    SurfaceHit hit;
    hit.t = c.t;
    hit.point = ray.origin + c.t * ray.direction;
    hit.material = materialOf(c.ref);
    hit.primitive = gpu::surfaceId(static_cast<std::uint32_t>(c.ref.kind), c.ref.index);
    switch (c.ref.kind) {
    case PrimitiveKind::Sphere: {
        const Sphere& s = scene_.spheres[c.ref.index];
        hit.point = reprojectOntoSphere(s, hit.point, hit.error);
        hit.outwardNormal = glm::normalize(hit.point - s.center);
        break;
    }
    case PrimitiveKind::Cone: {
        const Cone& cone = scene_.cones[c.ref.index];
        hit.point = reprojectOntoCone(cone, hit.point, hit.error);
        hit.outwardNormal = coneNormal(cone, hit.point);
        break;
    }
    case PrimitiveKind::Triangle: {
        const Triangle& t = scene_.triangles[c.ref.index];
        hit.point = interpolateTriangle(t, c.weights, hit.error);
        hit.outwardNormal =
            glm::normalize(glm::cross(t.vertex[1] - t.vertex[0], t.vertex[2] - t.vertex[0]));
        break;
    }
    }
    hit.shadingNormal = hit.outwardNormal;
    if (c.ref.kind == PrimitiveKind::Triangle && scene_.triangles[c.ref.index].smooth) {
        const Triangle& t = scene_.triangles[c.ref.index];
        Vec3 n = c.weights.x * t.normal[0] + c.weights.y * t.normal[1] + c.weights.z * t.normal[2];
        double length = glm::length(n);
        if (length > 0.0) {
            n /= length;
            hit.shadingNormal = glm::dot(n, hit.outwardNormal) < 0.0 ? -n : n;
        }
    }
    return hit;
}

std::optional<SurfaceHit> SceneGeometry::nearestHit(const Ray& ray) const {
    double tMax = std::numeric_limits<double>::infinity();
    std::optional<Candidate> best;
    Candidate candidate;
    auto test = [&](std::uint32_t first, std::uint32_t count, double& limit) {
        for (std::uint32_t i = first; i < first + count; ++i) {
            if (intersect(primitives_[i], ray, limit, candidate)) {
                best = candidate;
                limit = candidate.t;
            }
        }
    };
    if (search_ == PrimitiveSearch::Bvh) {
        walkBvhNearestFirst(bvh_, ray, tMax, test);
    } else {
        test(0, static_cast<std::uint32_t>(primitives_.size()), tMax);
    }

    std::optional<SurfaceHit> hit;
    if (best) hit = surfaceAt(*best, ray);
    for (std::size_t i = 0; i < scene_.planes.size(); ++i) {
        const Plane& p = scene_.planes[i];
        std::optional<double> t = solvePlane(p, ray);
        if (!t || !(*t > 0.0) || *t >= tMax) continue;
        tMax = *t;
        SurfaceHit planeHit;
        planeHit.t = *t;
        planeHit.point = ray.origin + *t * ray.direction;
        planeHit.error = planeHitError(p, ray.origin, planeHit.point);
        planeHit.outwardNormal = p.normal;
        planeHit.shadingNormal = p.normal;
        planeHit.material = p.material;
        planeHit.primitive = gpu::surfaceId(gpu::kSurfacePlane, static_cast<std::uint32_t>(i));
        hit = planeHit;
    }
    return hit;
}

Vec3 SceneGeometry::shadowTransmittance(const Ray& ray, double distance, std::vector<ShadowCrossing>* crossed) const {
    Vec3 light(1.0);
    auto filter = [&](std::uint32_t surface, std::uint32_t material, int times) {
        const Material& m = scene_.materials[material];
        for (int i = 0; i < times; ++i) light *= m.kt * m.diffuse;
        if (crossed && times > 0) crossed->push_back({surface, material, times});
    };
    for (std::size_t i = 0; i < scene_.planes.size(); ++i) {
        const Plane& p = scene_.planes[i];
        std::optional<double> t = solvePlane(p, ray);
        if (t && *t > 0.0 && *t < distance) filter(gpu::surfaceId(gpu::kSurfacePlane, std::uint32_t(i)), p.material, 1);
    }
    auto test = [&](std::uint32_t first, std::uint32_t count) {
        for (std::uint32_t i = first; i < first + count && light != Vec3(0.0); ++i) {
            const PrimitiveRef ref = primitives_[i];
            filter(gpu::surfaceId(static_cast<std::uint32_t>(ref.kind), ref.index), materialOf(ref),
                   crossings(ref, ray, distance));
        }
        return light != Vec3(0.0);  // keep walking while light gets through
    };
    if (light == Vec3(0.0)) return light;
    if (search_ == PrimitiveSearch::Bvh) {
        walkBvhAll(bvh_, ray, distance, test);
    } else {
        test(0, static_cast<std::uint32_t>(primitives_.size()));
    }
    return light;
}

}  // namespace eclair::cpu
