#include "gpu_scene.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "errors.h"

namespace eclair {
namespace {

gpu::vec3 toFloat(const Vec3& v) { return gpu::vec3(v); }
gpu::vec4 toFloat4(const Vec3& v) { return gpu::vec4(gpu::vec3(v), 0.0f); }

// Nearest float at or below / above each component.
gpu::vec3 roundDown(const Vec3& v) {
    gpu::vec3 f(v);
    for (int i = 0; i < 3; ++i) {
        if (double(f[i]) > v[i]) f[i] = std::nextafter(f[i], -std::numeric_limits<float>::infinity());
    }
    return f;
}
gpu::vec3 roundUp(const Vec3& v) {
    gpu::vec3 f(v);
    for (int i = 0; i < 3; ++i) {
        if (double(f[i]) < v[i]) f[i] = std::nextafter(f[i], std::numeric_limits<float>::infinity());
    }
    return f;
}

}  // namespace

GpuSceneData packScene(const Scene& scene) {
    GpuSceneData data;
    const Camera& c = scene.camera;
    Vec3 w = glm::normalize(c.at - c.from);
    Vec3 u = glm::normalize(glm::cross(w, c.up));
    Vec3 v = glm::cross(u, w);
    double tanHalf = std::tan(c.fov * std::numbers::pi / 360.0);
    double aspect = double(scene.width) / double(scene.height);

    gpu::FrameUniforms& f = data.frame;
    f.eye = toFloat4(c.from);
    f.axisU = toFloat4(u * (tanHalf * aspect));
    f.axisV = toFloat4(v * tanHalf);
    f.axisW = toFloat4(w);
    f.background = toFloat4(scene.background);
    f.ambient = toFloat4(scene.ambient);
    f.rayAttenuation = toFloat(scene.render.rayAttenuation);
    f.minWeight = static_cast<float>(scene.render.minWeight);
    f.width = static_cast<gpu::uint>(scene.width);
    f.height = static_cast<gpu::uint>(scene.height);
    f.maxDepth = static_cast<gpu::uint>(scene.render.maxDepth);
    f.sphereCount = static_cast<gpu::uint>(scene.spheres.size());
    f.planeCount = static_cast<gpu::uint>(scene.planes.size());
    f.pointLightCount = static_cast<gpu::uint>(scene.pointLights.size());
    f.areaLightCount = static_cast<gpu::uint>(scene.areaLights.size());

    for (const Material& m : scene.materials) {
        gpu::Material g{};
        g.diffuse = toFloat(m.diffuse);
        g.kd = static_cast<float>(m.kd);
        g.specular = toFloat(m.specular);
        g.ks = static_cast<float>(m.ks);
        g.ka = static_cast<float>(m.ka);
        g.shininess = static_cast<float>(m.shininess);
        g.kr = static_cast<float>(m.kr);
        g.kt = static_cast<float>(m.kt);
        g.ior = static_cast<float>(m.ior);
        double r0 = (m.ior - 1.0) / (m.ior + 1.0);
        g.fresnelF0 = static_cast<float>(r0 * r0);
        g.fresnel = m.fresnel ? 1u : 0u;
        data.materials.push_back(g);
    }
    // Spheres go into a BVH, in its leaf order; planes stay outside (they are unbounded).
    std::vector<Aabb> sphereBounds;
    for (const Sphere& s : scene.spheres) sphereBounds.push_back(boundsOf(s));
    Bvh bvh = buildBvh(sphereBounds);
    if (bvh.stats.depth >= int(gpu::kBvhStackSize)) {
        throw UnsupportedError("sphere BVH depth " + std::to_string(bvh.stats.depth) +
                               " exceeds the shader's traversal stack of " +
                               std::to_string(gpu::kBvhStackSize));
    }
    for (const BvhNode& node : bvh.nodes) data.bvhNodes.push_back(toGpuNode(node));
    data.bvhStats = bvh.stats;
    f.bvhNodeCount = static_cast<gpu::uint>(data.bvhNodes.size());
    for (std::uint32_t index : bvh.order) {
        const Sphere& s = scene.spheres[index];
        gpu::Sphere g{};
        g.center = toFloat(s.center);
        g.radius = static_cast<float>(s.radius);
        g.material = s.material;
        data.spheres.push_back(g);
    }
    for (const Plane& p : scene.planes) {
        gpu::Plane g{};
        g.point = toFloat(p.point);
        g.normal = toFloat(p.normal);
        g.material = p.material;
        data.planes.push_back(g);
    }
    for (const PointLight& l : scene.pointLights) {
        gpu::PointLight g{};
        g.position = toFloat(l.position);
        g.intensity = toFloat(l.intensity);
        g.attenuation = toFloat(l.attenuation);
        data.pointLights.push_back(g);
    }
    for (const AreaLight& l : scene.areaLights) {
        gpu::AreaLight g{};
        g.corner = toFloat(l.corner);
        g.edgeU = toFloat(l.edgeU);
        g.edgeV = toFloat(l.edgeV);
        g.samplesU = static_cast<gpu::uint>(l.samplesU);
        g.samplesV = static_cast<gpu::uint>(l.samplesV);
        g.sampleIntensity = toFloat(l.intensity / double(l.samplesU * l.samplesV));
        g.attenuation = toFloat(l.attenuation);
        data.areaLights.push_back(g);
    }
    return data;
}

gpu::BvhNode toGpuNode(const BvhNode& node) {
    gpu::BvhNode g{};
    auto box = [](const Aabb& b, gpu::vec3& lo, gpu::vec3& hi) {
        if (b.empty()) {
            lo = gpu::vec3(std::numeric_limits<float>::max());
            hi = gpu::vec3(-std::numeric_limits<float>::max());
        } else {
            lo = roundDown(b.min);
            hi = roundUp(b.max);
        }
    };
    box(node.bounds[0], g.leftMin, g.leftMax);
    box(node.bounds[1], g.rightMin, g.rightMax);
    g.leftRef = node.child[0];
    g.rightRef = node.child[1];
    return g;
}

std::array<std::uint32_t, gpu::kSpecCount> specializationFor(const SceneFeatures& f, int maxDepth) {
    unsigned stack = stackSizeFor(maxDepth);
    if (stack > gpu::kMaxStackSize) {
        throw UnsupportedError("render.max_depth " + std::to_string(maxDepth) +
                               " needs a ray stack of " + std::to_string(stack) +
                               " entries; the Vulkan backend supports at most " +
                               std::to_string(gpu::kMaxStackSize) + " (max_depth " +
                               std::to_string(gpu::kMaxStackSize - 1) +
                               "); use --backend cpu or a smaller --max-depth");
    }
    std::array<std::uint32_t, gpu::kSpecCount> values{};
    values[gpu::kSpecShadows] = f.shadows;
    values[gpu::kSpecTransparentShadows] = f.transparentShadows;
    values[gpu::kSpecReflection] = f.reflection;
    values[gpu::kSpecRefraction] = f.refraction;
    values[gpu::kSpecPointLights] = f.pointLights;
    values[gpu::kSpecAreaLights] = f.areaLights;
    values[gpu::kSpecLightAttenuation] = f.lightAttenuation;
    values[gpu::kSpecRayAttenuation] = f.rayAttenuation;
    values[gpu::kSpecFresnel] = f.fresnel;
    values[gpu::kSpecSpecular] = f.specular;
    values[gpu::kSpecStackSize] = stack;
    return values;
}

}  // namespace eclair
