#include "vulkan/gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "scene/bounded_primitives.h"
#include "scene/errors.h"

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

gpu::vec4 withW(const Vec3& v, double w) { return gpu::vec4(gpu::vec3(v), static_cast<float>(w)); }

gpu::uint tagOf(PrimitiveKind kind, std::uint32_t material, bool smooth) {
    if (material > gpu::kPrimitiveMaterialMask) {
        throw UnsupportedError("material index " + std::to_string(material) +
                               " does not fit the Vulkan backend's primitive tag");
    }
    return (static_cast<gpu::uint>(kind) << gpu::kPrimitiveKindShift) |
           (smooth ? gpu::kPrimitiveSmoothBit : 0u) | material;
}

// The bounded primitives go into a BVH and are stored in its leaf order; planes stay outside.
void packPrimitives(const Scene& scene, GpuSceneData& data) {
    static_assert(static_cast<gpu::uint>(PrimitiveKind::Sphere) == gpu::kPrimitiveSphere);
    static_assert(static_cast<gpu::uint>(PrimitiveKind::Triangle) == gpu::kPrimitiveTriangle);
    static_assert(static_cast<gpu::uint>(PrimitiveKind::Cone) == gpu::kPrimitiveCone);
    std::vector<PrimitiveRef> refs = boundedPrimitives(scene);
    Bvh bvh = buildBvh(boundsOf(scene, refs));
    if (bvh.stats.depth >= int(gpu::kBvhStackSize)) {
        throw UnsupportedError("BVH depth " + std::to_string(bvh.stats.depth) +
                               " exceeds the shader's traversal stack of " +
                               std::to_string(gpu::kBvhStackSize));
    }
    for (const BvhNode& node : bvh.nodes) data.bvhNodes.push_back(toGpuNode(node));
    data.bvhStats = bvh.stats;
    data.frame.bvhNodeCount = static_cast<gpu::uint>(data.bvhNodes.size());
    data.frame.primitiveCount = static_cast<gpu::uint>(refs.size());

    const bool smoothScene = std::any_of(scene.triangles.begin(), scene.triangles.end(),
                                         [](const Triangle& t) { return t.smooth; });
    data.primitives.reserve(refs.size());
    if (smoothScene) data.vertexNormals.resize(refs.size());
    for (std::uint32_t slot = 0; slot < bvh.order.size(); ++slot) {
        PrimitiveRef ref = refs[bvh.order[slot]];
        gpu::Primitive g{};
        switch (ref.kind) {
        case PrimitiveKind::Sphere: {
            const Sphere& s = scene.spheres[ref.index];
            g.a = toFloat(s.center);
            g.b = gpu::vec4(static_cast<float>(s.radius), 0.0f, 0.0f, 0.0f);
            g.tag = tagOf(ref.kind, s.material, false);
            break;
        }
        case PrimitiveKind::Triangle: {
            const Triangle& t = scene.triangles[ref.index];
            g.a = toFloat(t.vertex[0]);
            g.b = toFloat4(t.vertex[1]);
            g.c = toFloat4(t.vertex[2]);
            g.tag = tagOf(ref.kind, t.material, t.smooth);
            if (t.smooth) {
                data.vertexNormals[slot] = {toFloat4(t.normal[0]), toFloat4(t.normal[1]),
                                            toFloat4(t.normal[2])};
            }
            break;
        }
        case PrimitiveKind::Cone: {
            const Cone& c = scene.cones[ref.index];
            Vec3 axis = c.apex - c.base;
            double length = glm::length(axis);
            g.a = toFloat(c.base);
            g.b = withW(axis / length, length);
            g.c = gpu::vec4(static_cast<float>(c.baseRadius), static_cast<float>(c.apexRadius),
                            0.0f, 0.0f);
            g.tag = tagOf(ref.kind, c.material, false);
            break;
        }
        }
        data.primitives.push_back(g);
        data.primitiveIds.push_back(gpu::surfaceId(static_cast<gpu::uint>(ref.kind), ref.index));
    }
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
    f.primitiveCount = 0;  // set below with the BVH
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
    packPrimitives(scene, data);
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
    values[gpu::kSpecSpheres] = f.spheres;
    values[gpu::kSpecTriangles] = f.triangles;
    values[gpu::kSpecCones] = f.cones;
    values[gpu::kSpecSmoothNormals] = f.smoothNormals;
    return values;
}

}  // namespace eclair
