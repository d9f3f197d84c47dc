// cpu_renderer.h — the reference renderer: the lecture's recursive ray tree in double precision,
// multithreaded over rows. Shares the Scene with the Vulkan backend, nothing else.
#pragma once

#include "cpu_geometry.h"
#include "render_result.h"
#include "scene.h"

namespace eclair {

class CpuRenderer {
public:
    // threads = 0: one per hardware thread. Builds the reference's BVH unless brute force.
    explicit CpuRenderer(const Scene& scene, unsigned threads = 0,
                         cpu::PrimitiveSearch search = cpu::PrimitiveSearch::Bvh);

    RenderResult render() const;

    const cpu::SceneGeometry& geometry() const { return geometry_; }

    // The radiance of one camera ray through pixel (x, y)'s centre (for tests).
    Vec3 tracePixel(int x, int y, RayCounts& counts) const;

private:
    // Intensity returned along `ray`, a node of the ray tree at `depth` with path `weight`.
    Vec3 trace(const cpu::Ray& ray, int depth, double weight, RayCounts& counts) const;
    // A child ray: traced only while its weight is positive and >= min_weight.
    Vec3 traceChild(const cpu::Ray& ray, int depth, double weight, RayCounts& counts,
                    std::uint64_t RayCounts::*kind) const;
    // ka Sd Ia + sum over light samples of f(d) Il (kd Sd N.L + W Ss (V.R)^n), shadowed.
    // Shadow rays start at shadowOrigin; n is the shading normal facing v.
    Vec3 localIllumination(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n, const Vec3& v,
                           const Material& m, RayCounts& counts) const;
    Vec3 lightSample(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n, const Vec3& v,
                     const Material& m,
                     const Vec3& position, const Vec3& intensity, const Vec3& attenuation,
                     RayCounts& counts) const;
    cpu::Ray cameraRay(int x, int y) const;

    const Scene& scene_;
    unsigned threads_;
    cpu::SceneGeometry geometry_;
    Vec3 u_, v_, w_;   // camera basis
    double tanHalfFov_;
};

}  // namespace eclair
