#include "cpu/cpu_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include <glm/geometric.hpp>

#include "scene/camera_relative.h"

#include "cpu/cpu_error_bounds.h"
#include "path_signature.h"

namespace eclair {
namespace {

using cpu::Ray;

// f(d) = min(1, 1 / (a0 + a1 d + a2 d^2)).
double attenuationAt(const Vec3& a, double d) {
    double denominator = a.x + a.y * d + a.z * d * d;
    return denominator <= 1.0 ? 1.0 : 1.0 / denominator;
}

// Folds a value into a ray-tree hash (the order of values matters).
void mixHash(std::uint32_t& h, std::uint32_t value) { h ^= value + 0x9e3779b9u + (h << 6) + (h >> 2); }

// Mirror direction of d about n.
Vec3 mirror(const Vec3& d, const Vec3& n) { return d - 2.0 * glm::dot(d, n) * n; }

// Snell's law: d travels from a medium with index n1 into one with n2, eta = n1 / n2, and n
// faces d's side. Empty on total internal reflection.
std::optional<Vec3> refraction(const Vec3& d, const Vec3& n, double eta) {
    double cosI = -glm::dot(d, n);
    double sin2T = eta * eta * (1.0 - cosI * cosI);
    if (sin2T >= 1.0) return std::nullopt;
    double cosT = std::sqrt(1.0 - sin2T);
    return glm::normalize(eta * d + (eta * cosI - cosT) * n);
}

}  // namespace

CpuRenderer::CpuRenderer(const Scene& scene, unsigned threads, cpu::PrimitiveSearch search)
    : scene_(cameraRelative(scene)),
      threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())),
      geometry_(scene_, search),
      camera_(cameraBasis(scene_.camera, scene_.width, scene_.height)) {}

Ray CpuRenderer::cameraRay(double fx, double fy) const { return {scene_.camera.from, camera_.direction(fx, fy)}; }

Vec3 CpuRenderer::traceSample(double fx, double fy, Tally& tally) const {
    ++tally.counts.camera;
    return trace(cameraRay(fx, fy), 0, gpu::kSignatureRoot, 1.0, tally);
}

Vec3 CpuRenderer::tracePixel(int x, int y, Tally& tally) const { return traceSample(x + 0.5, y + 0.5, tally); }

std::string CpuRenderer::deviceName() const { return "CPU reference (" + std::to_string(threads_) + " threads, double)"; }

RenderResult CpuRenderer::render(const RenderProgressCallback& progress) const {
    return render(wholeImage(scene_.width, scene_.height), progress);
}

RenderResult CpuRenderer::render(const PixelWindow& window, const RenderProgressCallback& progress) const {
    auto start = std::chrono::steady_clock::now();
    RenderResult result;
    result.window = window;
    result.image = Image(window.width(), window.height());
    switch (scene_.render.aa.mode) {
    case AaMode::None: renderCentres(result, progress); break;
    case AaMode::Uniform: renderUniform(result, progress); break;
    case AaMode::Adaptive: renderAdaptive(result, progress); break;
    }
    result.device = deviceName();
    result.bvh = geometry_.bvhStats();
    result.setupSeconds = result.bvh.buildMilliseconds * 1e-3;
    result.renderSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

Vec3 CpuRenderer::traceChild(const Ray& ray, int depth, std::uint32_t path, double weight, Tally& tally,
                             std::uint64_t RayCounts::*kind) const {
    if (!(weight > 0.0) || weight < scene_.render.minWeight) return Vec3(0.0);
    ++(tally.counts.*kind);
    if (weight >= scene_.render.aa.threshold) mixHash(tally.hash, kind == &RayCounts::reflected ? 1u : 2u);
    return trace(ray, depth, path, weight, tally);
}

Vec3 CpuRenderer::trace(const Ray& ray, int depth, std::uint32_t path, double weight, Tally& tally) const {
    std::optional<cpu::SurfaceHit> hit = geometry_.nearestHit(ray);
    // Only rays that weigh at least the adaptive threshold enter the hash: what a lighter ray
    // sees cannot move the pixel by the threshold.
    const bool hashed = weight >= scene_.render.aa.threshold;
    if (hashed) mixHash(tally.hash, hit ? hit->primitive : 0xFFFFFFFFu);
    if (!hit) {
        tally.signature += gpu::signatureNode(path, gpu::kSignatureMiss, 0u);
        return scene_.background;
    }

    // Surfaces are two-sided: the normals are turned to face the incoming ray. The geometric
    // normal decides inside/outside and the side spawned rays start on; the shading normal
    // lights the point and bends the child rays, unless it faces away from the viewer.
    const Material& m = scene_.materials[hit->material];
    const Vec3 v = -ray.direction;
    const bool entering = glm::dot(ray.direction, hit->outwardNormal) < 0.0;
    const Vec3 ng = entering ? hit->outwardNormal : -hit->outwardNormal;
    Vec3 n = entering ? hit->shadingNormal : -hit->shadingNormal;
    if (glm::dot(n, v) <= 0.0) n = ng;
    tally.shadowBits = 0;
    const Vec3 above = cpu::spawnOrigin(hit->point, hit->error, ng, +1.0);
    Vec3 local = localIllumination(hit->point, above, n, v, m, tally);
    if (hashed) mixHash(tally.hash, tally.shadowBits);
    tally.signature += gpu::signatureNode(path, hit->primitive, tally.shadowBits);

    // I = (1 - kt) (local + kr I_mirror) + kt I_refracted; on total internal reflection the
    // refracted ray is the mirror ray, which then carries weight (1 - kt) kr + kt.
    Vec3 intensity = (1.0 - m.kt) * local;
    if (depth < scene_.render.maxDepth) {
        double mirrorFactor = (1.0 - m.kt) * m.kr;
        double refractFactor = m.kt;
        std::optional<Vec3> refracted;
        if (m.kt > 0.0) {
            refracted = refraction(ray.direction, n, entering ? 1.0 / m.ior : m.ior);
            if (!refracted) {
                mirrorFactor += refractFactor;
                refractFactor = 0.0;
            }
        }
        Ray mirrorRay{above, glm::normalize(mirror(ray.direction, n))};
        intensity += mirrorFactor * traceChild(mirrorRay, depth + 1, gpu::signatureMirrorChild(path),
                                               weight * mirrorFactor, tally, &RayCounts::reflected);
        if (refracted) {
            Ray refractRay{cpu::spawnOrigin(hit->point, hit->error, ng, -1.0), *refracted};
            intensity += refractFactor * traceChild(refractRay, depth + 1, gpu::signatureRefractedChild(path),
                                                    weight * refractFactor, tally, &RayCounts::refracted);
        }
    }
    // A child ray's intensity is attenuated over the distance from its parent's hit.
    if (depth > 0) intensity *= attenuationAt(scene_.render.rayAttenuation, hit->t);
    return intensity;
}

Vec3 CpuRenderer::localIllumination(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n,
                                    const Vec3& v, const Material& m, Tally& tally) const {
    Vec3 colour = m.ka * m.diffuse * scene_.ambient;
    for (const PointLight& light : scene_.pointLights) {
        colour += lightSample(p, shadowOrigin, n, v, m, light.position, light.intensity, light.attenuation, tally);
        tally.shadowBits = (tally.shadowBits << 1) | std::uint32_t(tally.blocked);  // hard edges only
    }
    for (const AreaLight& light : scene_.areaLights) {
        Vec3 sampleIntensity = light.intensity / double(light.samplesU * light.samplesV);
        for (int j = 0; j < light.samplesV; ++j) {
            for (int i = 0; i < light.samplesU; ++i) {
                Vec3 position = light.corner + ((i + 0.5) / light.samplesU) * light.edgeU +
                                ((j + 0.5) / light.samplesV) * light.edgeV;
                colour += lightSample(p, shadowOrigin, n, v, m, position, sampleIntensity, light.attenuation, tally);
            }
        }
    }
    return colour;
}

Vec3 CpuRenderer::lightSample(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n,
                              const Vec3& v, const Material& m,
                              const Vec3& position, const Vec3& intensity,
                              const Vec3& attenuation, Tally& tally) const {
    Vec3 toLight = position - p;
    double distance = glm::length(toLight);
    if (!(distance > 0.0)) return Vec3(0.0);
    Vec3 l = toLight / distance;
    double nDotL = glm::dot(n, l);
    tally.blocked = false;
    if (nDotL <= 0.0) return Vec3(0.0);  // the light is behind the surface

    Vec3 visible(1.0);
    if (scene_.render.shadows) {
        ++tally.counts.shadow;
        visible = geometry_.shadowTransmittance({shadowOrigin, l}, cpu::shadowRayLength(shadowOrigin, position));
        tally.blocked = visible == Vec3(0.0);
        if (visible == Vec3(0.0)) return Vec3(0.0);
    }

    Vec3 diffuse = m.kd * nDotL * m.diffuse;
    Vec3 r = 2.0 * nDotL * n - l;
    double vDotR = std::min(1.0, glm::dot(v, r));
    Vec3 specular(0.0);
    if (vDotR > 0.0) {
        double w = m.ks;
        if (m.fresnel) {
            const double r0 = (m.ior - 1.0) / (m.ior + 1.0);
            const double f0 = r0 * r0;
            w = f0 + (1.0 - f0) * std::pow(1.0 - nDotL, 5.0);
        }
        specular = w * std::pow(vDotR, m.shininess) * m.specular;
    }
    return attenuationAt(attenuation, distance) * intensity * visible * (diffuse + specular);
}

}  // namespace eclair
