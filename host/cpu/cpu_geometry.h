// cpu_geometry.h — the CPU reference's own ray/surface intersection, in double precision.
// Deliberately independent of the shaders (no shared code, and where it matters a different
// formulation), so a bug in either shows up as an image difference in the parity tests.
#pragma once

#include <optional>
#include <vector>

#include "cpu/cpu_ray.h"
#include "scene/bounded_primitives.h"
#include "scene/bvh_builder.h"
#include "scene/scene.h"

namespace eclair::cpu {

// A surface a shadow ray crossed (CpuRenderer::explainSample lists them).
struct ShadowCrossing {
    std::uint32_t surface = 0;  // gpu::surfaceId, as SurfaceHit::primitive
    std::uint32_t material = 0;
    int crossings = 0;
};

struct SurfaceHit {
    double t = 0.0;
    Vec3 point;          // on the surface to within `error` (re-projected for spheres and cones)
    Vec3 error{0.0};     // per-axis bound on point's absolute error (cpu_error_bounds.h)
    Vec3 outwardNormal;  // unit geometric normal, to the outside of the surface
    Vec3 shadingNormal;  // interpolated on smooth triangles, on the side of outwardNormal
    std::uint32_t material = 0;
    std::uint32_t primitive = 0;  // gpu::surfaceId (path_signature.h), for ray-tree hashes
};

// How the reference finds the primitives a ray meets: through its own walk of a BVH, or by
// testing every primitive (the oracle the BVH is tested against).
enum class PrimitiveSearch { Bvh, BruteForce };

class SceneGeometry {
public:
    explicit SceneGeometry(const Scene& scene, PrimitiveSearch search = PrimitiveSearch::Bvh);

    // Nearest surface with t > 0 along the ray.
    std::optional<SurfaceHit> nearestHit(const Ray& ray) const;

    // Per-channel fraction of light that survives from ray.origin to ray.origin + distance *
    // ray.direction: each surface crossed multiplies it by kt * Sd of that surface. With
    // `crossed`, also lists the surfaces crossed, in the order found.
    Vec3 shadowTransmittance(const Ray& ray, double distance, std::vector<ShadowCrossing>* crossed = nullptr) const;

    // Empty stats for brute force.
    const BvhStats& bvhStats() const { return bvh_.stats; }

private:
    struct Candidate {
        double t = 0.0;
        PrimitiveRef ref{};
        Vec3 weights{0.0};  // barycentric weights of a triangle hit
    };
    // Nearest crossing of one primitive in (0, tMax).
    bool intersect(PrimitiveRef ref, const Ray& ray, double tMax, Candidate& out) const;
    // Number of crossings of one primitive in (0, distance).
    int crossings(PrimitiveRef ref, const Ray& ray, double distance) const;
    std::uint32_t materialOf(PrimitiveRef ref) const;
    SurfaceHit surfaceAt(const Candidate& c, const Ray& ray) const;

    const Scene& scene_;
    PrimitiveSearch search_;
    std::vector<PrimitiveRef> primitives_;  // in BVH leaf order when searching a BVH
    Bvh bvh_;
};

}  // namespace eclair::cpu
