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
#include "scene/pixel_sampler.h"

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
      worldOrigin_(cameraRelativeOrigin(scene)),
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

namespace {

// The pixels' means of one layer.
LayerValues layerOf(RenderLayer layer, const std::vector<PixelLayerSums>& sums) {
    LayerValues out{layer, {}};
    out.values.reserve(sums.size() * std::size_t(renderLayerChannels(layer)));
    auto put = [&](const Vec3& v) {
        for (int k = 0; k < 3; ++k) out.values.push_back(float(v[k]));
    };
    for (const PixelLayerSums& p : sums) {
        const double perSample = 1.0 / std::max(p.samples, 1);
        switch (layer) {  // first-hit layers: 0 for a sample that missed
        case RenderLayer::Depth: out.values.push_back(float(p.depth * perSample)); break;
        case RenderLayer::Samples: out.values.push_back(float(p.samples)); break;
        case RenderLayer::Normal: put(p.normal * perSample); break;
        case RenderLayer::Albedo: put(p.albedo * perSample); break;
        default: put(p.term[int(layer)] * perSample); break;
        }
    }
    return out;
}

// The kind and index of a surface id (path_signature.h) as the ray tree names them.
void nameSurface(std::uint32_t surface, std::string& kind, std::uint32_t& index) {
    static const char* const kKinds[] = {"sphere", "triangle", "cone", "plane"};
    kind = kKinds[(surface >> gpu::kSurfaceKindShift) & 3u];
    index = surface & gpu::kSurfaceIndexMask;
}

// The area lights' records (from `first` on) hold sums over their samples in front: make them means.
void meanOfSamples(std::vector<LightTerm>& lights, std::size_t first) {
    for (std::size_t i = first; i < lights.size(); ++i) {
        LightTerm& record = lights[i];
        if (record.samplesInFront == 0) continue;
        const double k = 1.0 / record.samplesInFront;
        record.nDotL *= k;
        record.vDotR *= k;
        record.attenuation *= k;
        record.transmittance *= k;
        record.w *= k;
    }
}

// The tree's positions (ray origins, hit points) moved by `by`: from camera-relative to the scene's.
void translateTree(RayNode& node, const Vec3& by) {
    node.origin += by;
    if (node.hit) node.point += by;
    for (RayNode& child : node.children) translateTree(child, by);
}

// A child ray the tree shows but did not trace.
void addCutChild(RayNode& parent, RayNodeKind kind, double weight, const Ray& ray, RayCut cut) {
    RayNode& child = parent.children.emplace_back();
    child.kind = kind;
    child.depth = parent.depth + 1;
    child.weight = weight;
    child.origin = ray.origin;
    child.direction = ray.direction;
    child.cut = cut;
}

}  // namespace

RenderResult CpuRenderer::render(const RenderProgressCallback& progress, const std::vector<RenderLayer>& layers) const {
    return render(wholeImage(scene_.width, scene_.height), progress, layers);
}

RenderResult CpuRenderer::render(const PixelWindow& window, const RenderProgressCallback& progress,
                                 const std::vector<RenderLayer>& layers) const {
    auto start = std::chrono::steady_clock::now();
    RenderResult result;
    result.window = window;
    result.image = Image(window.width(), window.height());
    LayerSums sums(layers.empty() ? 0 : result.image.pixels.size());
    LayerSums* s = layers.empty() ? nullptr : &sums;
    switch (scene_.render.aa.mode) {
    case AaMode::None: renderCentres(result, progress, s); break;
    case AaMode::Uniform: renderUniform(result, progress, s); break;
    case AaMode::Adaptive: renderAdaptive(result, progress, s); break;
    }
    for (RenderLayer layer : layers) result.layers.push_back(layerOf(layer, sums));
    result.device = deviceName();
    result.bvh = geometry_.bvhStats();
    result.setupSeconds = result.bvh.buildMilliseconds * 1e-3;
    result.renderSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

Vec3 CpuRenderer::traceChild(const Ray& ray, int depth, std::uint32_t path, double weight, Tally& tally,
                             std::uint64_t RayCounts::*kind, RayNodeKind nodeKind) const {
    if (!(weight > 0.0)) return Vec3(0.0);
    RayNode* parent = tally.node;
    if (weight < scene_.render.minWeight) {
        if (parent) addCutChild(*parent, nodeKind, weight, ray, RayCut::MinWeight);
        return Vec3(0.0);
    }
    ++(tally.counts.*kind);
    if (weight >= scene_.render.aa.threshold) mixHash(tally.hash, kind == &RayCounts::reflected ? 1u : 2u);
    if (!parent) return trace(ray, depth, path, weight, tally);
    addCutChild(*parent, nodeKind, weight, ray, RayCut::None);
    tally.node = &parent->children.back();
    Vec3 intensity = trace(ray, depth, path, weight, tally);
    tally.node = parent;
    return intensity;
}

Vec3 CpuRenderer::trace(const Ray& ray, int depth, std::uint32_t path, double weight, Tally& tally) const {
    std::optional<cpu::SurfaceHit> hit = geometry_.nearestHit(ray);
    RayNode* node = tally.node;
    SampleTerms* terms = depth == 0 ? tally.terms : nullptr;
    // Only rays that weigh at least the adaptive threshold enter the hash: what a lighter ray
    // sees cannot move the pixel by the threshold.
    const bool hashed = weight >= scene_.render.aa.threshold;
    if (hashed) mixHash(tally.hash, hit ? hit->primitive : 0xFFFFFFFFu);
    if (!hit) {
        tally.signature += gpu::signatureNode(path, gpu::kSignatureMiss, 0u);
        if (node) node->intensity = scene_.background;
        if (terms) terms->term[int(RenderLayer::Background)] = scene_.background;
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
    LocalTerms parts;
    Vec3 local = localIllumination(hit->point, above, n, v, m, tally, parts);
    if (hashed) mixHash(tally.hash, tally.shadowBits);
    tally.signature += gpu::signatureNode(path, hit->primitive, tally.shadowBits);
    if (node) {
        node->hit = true;
        nameSurface(hit->primitive, node->primitive, node->index);
        node->material = m.name;
        node->distance = hit->t;
        node->point = hit->point;
        node->normal = n;
        node->ambient = parts.ambient;
        node->local = local;
        node->kt = m.kt;
    }
    if (terms) {
        terms->hit = true;
        terms->depth = hit->t;
        terms->normal = n;
        terms->albedo = m.diffuse;
        terms->term[int(RenderLayer::Ambient)] = (1.0 - m.kt) * parts.ambient;
        terms->term[int(RenderLayer::Diffuse)] = (1.0 - m.kt) * parts.diffuse;
        terms->term[int(RenderLayer::Specular)] = (1.0 - m.kt) * parts.specular;
    }

    // I = (1 - kt) (local + kr I_mirror) + kt I_refracted; on total internal reflection the
    // refracted ray is the mirror ray, which then carries weight (1 - kt) kr + kt.
    Vec3 intensity = (1.0 - m.kt) * local;
    if (depth < scene_.render.maxDepth || node) {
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
        const RayNodeKind mirrorKind = m.kt > 0.0 && !refracted ? RayNodeKind::TirMirror : RayNodeKind::Reflected;
        Ray mirrorRay{above, glm::normalize(mirror(ray.direction, n))};
        Ray refractRay{cpu::spawnOrigin(hit->point, hit->error, ng, -1.0), refracted.value_or(Vec3(0.0))};
        if (node) {
            node->mirrorFactor = mirrorFactor;
            node->refractFactor = refractFactor;
            node->totalInternalReflection = mirrorKind == RayNodeKind::TirMirror;
        }
        if (depth < scene_.render.maxDepth) {
            Vec3 mirrored = traceChild(mirrorRay, depth + 1, gpu::signatureMirrorChild(path),
                                       weight * mirrorFactor, tally, &RayCounts::reflected, mirrorKind);
            intensity += mirrorFactor * mirrored;
            Vec3 transmitted(0.0);
            if (refracted) {
                transmitted = traceChild(refractRay, depth + 1, gpu::signatureRefractedChild(path),
                                         weight * refractFactor, tally, &RayCounts::refracted, RayNodeKind::Refracted);
                intensity += refractFactor * transmitted;
            }
            if (node) {
                node->reflected = mirrored;
                node->refracted = transmitted;
            }
            if (terms) {
                terms->term[int(RenderLayer::Reflection)] = mirrorFactor * mirrored;
                terms->term[int(RenderLayer::Refraction)] = refractFactor * transmitted;
            }
        } else {
            if (mirrorFactor > 0.0) addCutChild(*node, mirrorKind, weight * mirrorFactor, mirrorRay, RayCut::MaxDepth);
            if (refracted) addCutChild(*node, RayNodeKind::Refracted, weight * refractFactor, refractRay, RayCut::MaxDepth);
        }
    }
    // A child ray's intensity is attenuated over the distance from its parent's hit.
    if (depth > 0) {
        const double f = attenuationAt(scene_.render.rayAttenuation, hit->t);
        intensity *= f;
        if (node) node->rayAttenuation = f;
    }
    if (node) node->intensity = intensity;
    return intensity;
}

Vec3 CpuRenderer::localIllumination(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n,
                                    const Vec3& v, const Material& m, Tally& tally, LocalTerms& parts) const {
    parts.ambient = m.ka * m.diffuse * scene_.ambient;
    Vec3 colour = parts.ambient;
    RayNode* node = tally.node;
    for (std::size_t i = 0; i < scene_.pointLights.size(); ++i) {
        const PointLight& light = scene_.pointLights[i];
        LightTerm* record = node ? &node->lights.emplace_back() : nullptr;
        if (record) {
            record->index = std::uint32_t(i);
            record->attenuation = 0.0;
            record->transmittance = Vec3(0.0);
        }
        colour += lightSample(p, shadowOrigin, n, v, m, light.position, light.intensity, light.attenuation, tally,
                              parts, record);
        tally.shadowBits = (tally.shadowBits << 1) | std::uint32_t(tally.blocked);  // hard edges only
    }
    for (std::size_t a = 0; a < scene_.areaLights.size(); ++a) {
        const AreaLight& light = scene_.areaLights[a];
        LightTerm* record = node ? &node->lights.emplace_back() : nullptr;
        if (record) {
            record->area = true;
            record->index = std::uint32_t(a);
            record->samples = light.samplesU * light.samplesV;
            record->attenuation = 0.0;
            record->transmittance = Vec3(0.0);
        }
        Vec3 sampleIntensity = light.intensity / double(light.samplesU * light.samplesV);
        for (int j = 0; j < light.samplesV; ++j) {
            for (int i = 0; i < light.samplesU; ++i) {
                Vec3 position = light.corner + ((i + 0.5) / light.samplesU) * light.edgeU +
                                ((j + 0.5) / light.samplesV) * light.edgeV;
                colour += lightSample(p, shadowOrigin, n, v, m, position, sampleIntensity, light.attenuation, tally,
                                      parts, record);
            }
        }
    }
    if (node) meanOfSamples(node->lights, scene_.pointLights.size());
    return colour;
}

Vec3 CpuRenderer::lightSample(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n,
                              const Vec3& v, const Material& m,
                              const Vec3& position, const Vec3& intensity,
                              const Vec3& attenuation, Tally& tally, LocalTerms& parts, LightTerm* record) const {
    Vec3 toLight = position - p;
    double distance = glm::length(toLight);
    if (!(distance > 0.0)) return Vec3(0.0);
    Vec3 l = toLight / distance;
    double nDotL = glm::dot(n, l);
    tally.blocked = false;
    if (nDotL <= 0.0) {  // the light is behind the surface
        if (record && !record->area) record->nDotL = nDotL;
        return Vec3(0.0);
    }

    Vec3 visible(1.0);
    std::vector<cpu::ShadowCrossing> crossed;
    if (scene_.render.shadows) {
        ++tally.counts.shadow;
        visible = geometry_.shadowTransmittance({shadowOrigin, l}, cpu::shadowRayLength(shadowOrigin, position),
                                                record ? &crossed : nullptr);
        tally.blocked = visible == Vec3(0.0);
    }

    Vec3 r = 2.0 * nDotL * n - l;
    double vDotR = std::min(1.0, glm::dot(v, r));
    double w = m.ks;
    if (m.fresnel) {
        const double r0 = (m.ior - 1.0) / (m.ior + 1.0);
        const double f0 = r0 * r0;
        w = f0 + (1.0 - f0) * std::pow(1.0 - nDotL, 5.0);
    }
    const double f = attenuationAt(attenuation, distance);
    Vec3 diffuse = m.kd * nDotL * m.diffuse;
    Vec3 specular(0.0);
    if (vDotR > 0.0) specular = w * std::pow(vDotR, m.shininess) * m.specular;
    if (visible == Vec3(0.0)) diffuse = specular = Vec3(0.0);
    const Vec3 light = f * intensity * visible;
    parts.diffuse += light * diffuse;
    parts.specular += light * specular;
    if (record) {
        ++record->samplesInFront;
        if (visible != Vec3(0.0)) ++record->samplesLit;
        record->nDotL += nDotL;
        record->vDotR += vDotR;
        record->attenuation += f;
        record->transmittance += visible;
        record->w += w;
        record->fresnel = m.fresnel;
        record->diffuse += light * diffuse;
        record->specular += light * specular;
        if (!crossed.empty()) {
            record->occluders.clear();
            for (const cpu::ShadowCrossing& c : crossed) {
                ShadowOccluder& o = record->occluders.emplace_back();
                nameSurface(c.surface, o.primitive, o.index);
                o.material = scene_.materials[c.material].name;
                o.crossings = c.crossings;
            }
        }
    }
    if (visible == Vec3(0.0)) return Vec3(0.0);
    return f * intensity * visible * (diffuse + specular);
}

glm::dvec2 CpuRenderer::samplePosition(int x, int y, int sample) const {
    if (sample < 0) return {x + 0.5, y + 0.5};
    glm::dvec2 o = sampleOffset(std::uint32_t(x), std::uint32_t(y), std::uint32_t(sample), scene_.render.aa.seed);
    return {x + o.x, y + o.y};
}

Vec3 CpuRenderer::traceTerms(double fx, double fy, SampleTerms& terms) const {
    Tally tally;
    tally.terms = &terms;
    return traceSample(fx, fy, tally);
}

ExplainedSample CpuRenderer::explainSample(int x, int y, int sample) const {
    ExplainedSample e;
    e.x = x;
    e.y = y;
    e.sample = sample;
    const glm::dvec2 film = samplePosition(x, y, sample);
    e.filmX = film.x;
    e.filmY = film.y;
    const Ray ray = cameraRay(film.x, film.y);
    e.root.origin = ray.origin;
    e.root.direction = ray.direction;
    Tally tally;
    tally.node = &e.root;
    e.root.intensity = trace(ray, 0, gpu::kSignatureRoot, 1.0, tally);
    translateTree(e.root, worldOrigin_);
    return e;
}

}  // namespace eclair
