#include "vulkan/gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "scene/bvh_references.h"
#include "scene/camera_basis.h"
#include "scene/camera_relative.h"
#include "scene/errors.h"

namespace eclair {
namespace {

float toFloat(double d) { return static_cast<float>(d); }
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

gpu::vec4 withW(const Vec3& v, double w) { return gpu::vec4(gpu::vec3(v), toFloat(w)); }

gpu::uint tagOf(PrimitiveKind kind, std::uint32_t material, bool smooth) {
    if (material > gpu::kPrimitiveMaterialMask) {
        throw UnsupportedError("material index " + std::to_string(material) +
                               " does not fit the Vulkan backend's primitive tag");
    }
    return (static_cast<gpu::uint>(kind) << gpu::kPrimitiveKindShift) |
           (smooth ? gpu::kPrimitiveSmoothBit : 0u) | material;
}

// The bounded primitives go into a BVH and are stored in its leaf order; planes stay outside.
void packPrimitives(const Scene& scene, std::uint32_t maxConePieces, const BvhSettings& settings, GpuSceneData& data) {
    static_assert(static_cast<gpu::uint>(PrimitiveKind::Sphere) == gpu::kPrimitiveSphere);
    static_assert(static_cast<gpu::uint>(PrimitiveKind::Triangle) == gpu::kPrimitiveTriangle);
    static_assert(static_cast<gpu::uint>(PrimitiveKind::Cone) == gpu::kPrimitiveCone);
    const std::vector<BvhReference> refs = bvhReferences(scene, boundedPrimitives(scene), {.maxPieces = maxConePieces});
    std::vector<Aabb> bounds;
    bounds.reserve(refs.size());
    for (const BvhReference& r : refs) bounds.push_back(r.bounds);
    Bvh bvh = buildBvh(bounds, settings);
    if (bvh.stats.depth >= int(gpu::kBvhStackSize)) {
        throw UnsupportedError("BVH depth " + std::to_string(bvh.stats.depth) +
                               " exceeds the shader's traversal stack of " +
                               std::to_string(gpu::kBvhStackSize));
    }
    data.bvhNodes.reserve(bvh.nodes.size());
    for (const BvhNode& node : bvh.nodes) data.bvhNodes.push_back(toGpuNode(node));
    data.bvhStats = bvh.stats;

    const bool smoothScene = std::any_of(scene.triangles.begin(), scene.triangles.end(),
                                         [](const Triangle& t) { return t.smooth; });
    data.primitives.reserve(refs.size());
    data.primitiveIds.reserve(refs.size());
    if (smoothScene) data.vertexNormals.resize(refs.size());
    for (std::uint32_t slot = 0; slot < bvh.order.size(); ++slot) {
        const BvhReference& piece = refs[bvh.order[slot]];
        const PrimitiveRef ref = piece.primitive;
        gpu::Primitive g{};
        switch (ref.kind) {
        case PrimitiveKind::Sphere: {
            const Sphere& s = scene.spheres[ref.index];
            g.a = toFloat(s.center);
            g.b = gpu::vec4(toFloat(s.radius), 0.0f, 0.0f, 0.0f);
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
            float start = 0.0f, end = 0.0f;
            conePieceRange(g.b.w, piece.piece, piece.pieces, start, end);
            g.c = gpu::vec4(toFloat(c.baseRadius), toFloat(c.apexRadius), start, end);
            g.tag = tagOf(ref.kind, c.material, false);
            break;
        }
        }
        data.primitives.push_back(g);
        data.primitiveIds.push_back(gpu::surfaceId(static_cast<gpu::uint>(ref.kind), ref.index));
    }
}

gpu::Material toGpu(const Material& m) {
    const double r0 = (m.ior - 1.0) / (m.ior + 1.0);
    return {.diffuse = toFloat(m.diffuse),
            .kd = toFloat(m.kd),
            .specular = toFloat(m.specular),
            .ks = toFloat(m.ks),
            .ka = toFloat(m.ka),
            .shininess = toFloat(m.shininess),
            .kr = toFloat(m.kr),
            .kt = toFloat(m.kt),
            .ior = toFloat(m.ior),
            .fresnelF0 = toFloat(r0 * r0),
            .fresnel = m.fresnel ? 1u : 0u};
}

gpu::Plane toGpu(const Plane& p) {
    return {.point = toFloat(p.point), .material = p.material, .normal = toFloat(p.normal)};
}

gpu::PointLight toGpu(const PointLight& l) {
    return {.position = toFloat(l.position), .intensity = toFloat(l.intensity), .attenuation = toFloat(l.attenuation)};
}

gpu::AreaLight toGpu(const AreaLight& l) {
    return {.corner = toFloat(l.corner),
            .samplesU = static_cast<gpu::uint>(l.samplesU),
            .edgeU = toFloat(l.edgeU),
            .samplesV = static_cast<gpu::uint>(l.samplesV),
            .edgeV = toFloat(l.edgeV),
            .sampleIntensity = toFloat(l.intensity / double(l.samplesU * l.samplesV)),
            .attenuation = toFloat(l.attenuation)};
}

// Each of the scene's records as its std430 record, in order.
template <typename Record>
auto packAll(const std::vector<Record>& records) {
    std::vector<decltype(toGpu(records.front()))> out;
    out.reserve(records.size());
    for (const Record& r : records) out.push_back(toGpu(r));
    return out;
}

}  // namespace

gpu::FrameUniforms frameUniformsFor(const Scene& scene, gpu::uint primitiveCount, gpu::uint bvhNodeCount) {
    const CameraBasis camera = cameraBasis(scene.camera, scene.width, scene.height);
    const Antialiasing& aa = scene.render.aa;
    const int samples = aa.mode == AaMode::Uniform ? aa.spp : aa.mode == AaMode::Adaptive ? aa.baseSpp : 1;
    return {.eye = toFloat4(scene.camera.from),
            .axisU = toFloat4(camera.u * (camera.tanHalfFov * camera.aspect)),
            .axisV = toFloat4(camera.v * camera.tanHalfFov),
            .axisW = toFloat4(camera.w),
            .background = toFloat4(scene.background),
            .ambient = toFloat4(scene.ambient),
            .rayAttenuation = toFloat(scene.render.rayAttenuation),
            .minWeight = toFloat(scene.render.minWeight),
            .width = static_cast<gpu::uint>(scene.width),
            .height = static_cast<gpu::uint>(scene.height),
            .maxDepth = static_cast<gpu::uint>(scene.render.maxDepth),
            .primitiveCount = primitiveCount,
            .planeCount = static_cast<gpu::uint>(scene.planes.size()),
            .pointLightCount = static_cast<gpu::uint>(scene.pointLights.size()),
            .areaLightCount = static_cast<gpu::uint>(scene.areaLights.size()),
            .bvhNodeCount = bvhNodeCount,
            .samplesPerPixel = static_cast<gpu::uint>(samples),
            .sampleSeed = aa.seed,
            .aaThreshold = toFloat(aa.threshold),
            .loopCanary = gpu::kLoopCanaryIterations,
            .aaStepDivisor = aa.steppedRefinement ? gpu::uint(gpu::kStepDivisor) : 0u};
}

Scene packedCoordinates(const Scene& scene, bool relative) { return relative ? cameraRelative(scene) : scene; }

GpuSceneData packScene(const Scene& world, bool relative, std::uint32_t maxConePieces, const BvhSettings& bvh) {
    const Scene scene = packedCoordinates(world, relative);
    GpuSceneData data;
    data.materials = packAll(scene.materials);
    packPrimitives(scene, maxConePieces, bvh, data);
    data.planes = packAll(scene.planes);
    data.pointLights = packAll(scene.pointLights);
    data.areaLights = packAll(scene.areaLights);
    data.frame = frameUniformsFor(scene, static_cast<gpu::uint>(data.primitives.size()),
                                  static_cast<gpu::uint>(data.bvhNodes.size()));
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

}  // namespace eclair
