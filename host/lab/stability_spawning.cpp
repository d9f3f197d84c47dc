#include "lab/stability_spawning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "cpu/cpu_renderer.h"
#include "path_signature.h"
#include "scene/camera_relative.h"
#include "scene/image_compare.h"

namespace eclair {
namespace {

using Real = long double;
using RealVec = glm::vec<3, Real>;
RealVec real(const Vec3& v) { return RealVec(Real(v.x), Real(v.y), Real(v.z)); }

double floatUlp(double x) {
    const float f = float(std::abs(x));
    return double(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
}

// Distance from c to the segment a-b, in long double.
Real segmentDistance(const RealVec& a, const RealVec& b, const RealVec& c) {
    const RealVec ab = b - a;
    const Real s = std::clamp(glm::dot(c - a, ab) / glm::dot(ab, ab), Real(0), Real(1));
    return glm::length(a + s * ab - c);
}

// Distance from c to the ray o + t d, t >= 0 (d unit), in long double.
Real rayDistance(const RealVec& o, const RealVec& d, const RealVec& c) {
    const Real t = std::max(Real(0), glm::dot(c - o, d));
    return glm::length(o + t * d - c);
}

}  // namespace

double occluderLeaks(const SceneRender& render, double offset) {
    const Vec3 c(offset);
    const double gap = 64.0 * floatUlp(std::max(1.0, std::abs(offset)));
    Scene s;
    s.width = 64;
    s.height = 48;
    s.camera = {c + Vec3(0, 0.5 * gap, 0), c + Vec3(0, -0.3 * gap, -gap), {0, 1, 0}, 40.0};
    s.render.maxDepth = 0;
    s.materials.push_back(matte());
    s.planes.push_back({c, {0, 1, 0}, 0});                    // the receiver
    s.planes.push_back({c + Vec3(0, gap, 0), {0, 1, 0}, 0});  // the occluder
    s.pointLights.push_back({c + Vec3(0, 10, 0), Vec3(1.0), {1, 0, 0}});
    const RenderResult r = render(s);
    long lit = 0;
    for (const glm::vec3& p : r.image.pixels) lit += p.x > 1.0f / 255.0f;
    return 100.0 * double(lit) / double(r.image.pixels.size());
}

double contactShadowErrors(const SceneRender& render, double offset) {
    const Vec3 c(offset);
    Scene s;
    s.width = 64;
    s.height = 48;
    s.camera = {c + Vec3(0.1, 0.35, -2.6), c + Vec3(0, 0, -0.6), {0, 1, 0}, 50.0};
    s.ambient = Vec3(1.0);
    s.render.maxDepth = 0;
    Material blue = emitting();
    blue.diffuse = {0, 0, 1};
    s.materials = {matte(), blue};
    const Vec3 centre = c + Vec3(0, 1, 0), light = c + Vec3(0.2, 8, 0.1);
    s.planes.push_back({c, {0, 1, 0}, 0});
    s.spheres.push_back({centre, 1.0, 1});
    s.pointLights.push_back({light, Vec3(1.0), {1, 0, 0}});
    const RenderResult r = render(s);
    const Real tie = 1e-6;
    long wrong = 0, counted = 0;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            const RealVec o = real(s.camera.from), d = real(cameraDirection(s, x, y));
            if (d.y >= 0) continue;  // above the horizon
            const Real toSphere = rayDistance(o, d, real(centre));
            if (toSphere < 1 + tie) continue;  // the sphere, or its silhouette
            const RealVec onPlane = o + ((real(c).y - o.y) / d.y) * d;
            const Real toShadowRay = segmentDistance(onPlane, real(light), real(centre));
            if (std::abs(toShadowRay - 1) < tie) continue;  // the shadow's edge
            ++counted;
            const bool lit = toShadowRay > 1;
            wrong += lit != (r.image.at(x, y).x > 1.0f / 255.0f);
        }
    }
    return counted ? 100.0 * double(wrong) / double(counted) : 0.0;
}

BackendPair thinSlabFlips(GpuRenderer* gpu, double offset, const GpuRenderOptions& options) {
    const Vec3 c(offset);
    Scene s = sphereScene(c, 1.0, Camera{c + Vec3(0, 0, -3), c + Vec3(0.15, 0.1, 0), {0, 1, 0}, 20.0}, 9);
    s.spheres.clear();
    s.render.maxDepth = 4;
    Material glass;
    glass.ka = 0.1;
    glass.kd = glass.ks = glass.kr = 0.0;
    glass.kt = 0.9;
    glass.ior = 1.5;
    s.materials.insert(s.materials.begin(), glass);  // 0: glass, 1: the target's emitting()
    s.planes.push_back({c, {0, 0, -1}, 0});                       // front face: outside is z < 0
    s.planes.push_back({c + Vec3(0, 0, 1e-4), {0, 0, 1}, 0});  // back face, 1e-4 behind
    s.planes.push_back({c + Vec3(0, 0, 2), {0, 0, -1}, 1});       // the target
    using namespace gpu;
    const uint inside = signatureRefractedChild(kSignatureRoot), beyond = signatureRefractedChild(inside);
    const uint expected = signatureNode(kSignatureRoot, surfaceId(kSurfacePlane, 0u), 0u) +
                          signatureNode(inside, surfaceId(kSurfacePlane, 1u), 0u) +
                          signatureNode(beyond, surfaceId(kSurfacePlane, 2u), 0u);
    auto percent = [](long wrong, std::size_t n) { return 100.0 * double(wrong) / double(n); };
    BackendPair e;
    const std::vector<std::uint32_t> reference = CpuRenderer(s).pixelSignatures();
    e.cpu = percent(std::count_if(reference.begin(), reference.end(), [&](std::uint32_t v) { return v != expected; }),
                    reference.size());
    if (!gpu) return e;
    GpuRenderOptions probing = options;
    probing.probe = true;
    const RenderResult r = gpu->render(s, probing);
    e.vulkan = percent(std::count_if(r.probes.begin(), r.probes.end(), [&](const PixelProbe& p) { return p.signature != expected; }),
                       r.probes.size());
    return e;
}

SpawnOffsetShares spawnOffsetShares(GpuRenderer& gpu, Scene scene, const GpuRenderOptions& options) {
    scene.render.aa.mode = AaMode::None;
    GpuRenderOptions probing = options;
    probing.probe = true;
    const RenderResult r = gpu.render(scene, probing);
    SpawnOffsetShares shares;
    shares.spawned = r.rays.shadow + r.rays.reflected + r.rays.refracted;
    if (shares.spawned == 0) return shares;
    shares.within8 = 100.0 * double(r.spawnsWithin8Ulps) / double(shares.spawned);
    shares.within64 = 100.0 * double(r.spawnsWithin64Ulps) / double(shares.spawned);
    return shares;
}

BackendPair translationDrift(GpuRenderer* gpu, const Scene& scene, const Vec3& by, const GpuRenderOptions& options) {
    const Scene moved = translatedScene(scene, by);
    BackendPair e;
    {
        const CpuRenderer a(scene), b(moved);
        const Image ia = a.render().image, ib = b.render().image;
        const std::vector<std::uint32_t> paths = a.pixelSignatures();
        auto edge = [&](int x, int y) {
            const std::uint32_t own = paths[std::size_t(y) * std::size_t(scene.width) + std::size_t(x)];
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int u = x + dx, v = y + dy;
                    if (u < 0 || v < 0 || u >= scene.width || v >= scene.height) continue;
                    if (paths[std::size_t(v) * std::size_t(scene.width) + std::size_t(u)] != own) return true;
                }
            }
            return false;
        };
        e.cpu = 0.0;
        for (int y = 0; y < scene.height; ++y) {
            for (int x = 0; x < scene.width; ++x) {
                if (edge(x, y)) continue;
                const glm::vec3 p = ia.at(x, y), q = ib.at(x, y);
                for (int k = 0; k < 3; ++k) {
                    e.cpu = std::max(e.cpu, std::abs(double(q[k]) - double(p[k])) / std::max(std::abs(double(p[k])), 1e-3));
                }
            }
        }
    }
    if (!gpu) return e;
    e.vulkan = 100.0 * compareImages(gpu->render(moved, options).image, gpu->render(scene, options).image).fractionOver1();
    return e;
}

}  // namespace eclair
