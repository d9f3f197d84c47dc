#include "vulkan/recorded_ray_tree.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "path_signature.h"
#include "scene/errors.h"

namespace eclair {
namespace {

Vec3 toDouble(const gpu::vec3& v) { return Vec3(v.x, v.y, v.z); }

// The material of surface `index` of primitive `kind` in `scene`.
const Material& materialOf(const Scene& scene, std::uint32_t kind, std::uint32_t index) {
    std::uint32_t material = 0;
    switch (kind) {
    case gpu::kPrimitiveSphere: material = scene.spheres.at(index).material; break;
    case gpu::kPrimitiveTriangle: material = scene.triangles.at(index).material; break;
    case gpu::kPrimitiveCone: material = scene.cones.at(index).material; break;
    default: material = scene.planes.at(index).material; break;
    }
    return scene.materials.at(material);
}

// A recorded light's sums as the CPU tree's LightTerm: means over the samples in front.
LightTerm lightTermOf(const gpu::RayTreeLightRecord& r, const Scene& scene, const Material& material) {
    LightTerm t;
    t.area = r.area != 0u;
    t.index = r.light;
    if (t.area) t.samples = scene.areaLights.at(r.light).samplesU * scene.areaLights.at(r.light).samplesV;
    t.samplesInFront = int(r.samplesInFront);
    t.samplesLit = int(r.samplesLit);
    const double k = r.samplesInFront > 0u ? 1.0 / r.samplesInFront : 1.0;
    t.nDotL = k * r.nDotL;
    t.vDotR = k * r.vDotR;
    t.attenuation = k * r.attenuation;
    t.transmittance = k * toDouble(r.transmittance);
    t.w = k * r.w;
    t.fresnel = r.samplesInFront > 0u && material.fresnel;
    t.diffuse = toDouble(r.diffuse);
    t.specular = toDouble(r.specular);
    return t;
}

// The light terms of every recorded node, point lights first, each in index order. A node shaded
// twice (a layer pass's own term first) keeps its last record of each light.
std::vector<std::vector<LightTerm>> lightTermsOf(const gpu::RayTreeLog& log, const Scene& scene) {
    std::vector<std::map<std::pair<std::uint32_t, std::uint32_t>, gpu::RayTreeLightRecord>> byNode(log.count);
    for (std::uint32_t i = 0; i < log.lightCount; ++i) {
        const gpu::RayTreeLightRecord& r = log.lights[i];
        ensure(r.node < log.count, "every recorded light term belongs to a recorded node");
        byNode[r.node][{r.area, r.light}] = r;
    }
    std::vector<std::vector<LightTerm>> terms(log.count);
    for (std::uint32_t n = 0; n < log.count; ++n) {
        const gpu::RayTreeRecord& node = log.nodes[n];
        if (node.t < 0.0f) continue;
        const std::uint32_t kind = (node.surface >> gpu::kSurfaceKindShift) & 3u;
        const Material& material = materialOf(scene, kind, node.surface & gpu::kSurfaceIndexMask);
        for (const auto& [key, record] : byNode[n]) terms[n].push_back(lightTermOf(record, scene, material));
    }
    return terms;
}

RayNode nodeOf(const gpu::RayTreeRecord& r, const Scene& scene, const Vec3& origin) {
    static const char* const kKinds[] = {"sphere", "triangle", "cone", "plane"};
    RayNode n;
    n.kind = r.kind == 2u ? RayNodeKind::Refracted : r.kind == 1u ? RayNodeKind::Reflected : RayNodeKind::Camera;
    n.depth = int(r.depth);
    n.weight = r.weight;
    n.origin = toDouble(r.origin) + origin;
    n.direction = toDouble(r.direction);
    n.hit = r.t >= 0.0f;
    if (!n.hit) return n;
    const std::uint32_t kind = (r.surface >> gpu::kSurfaceKindShift) & 3u;
    n.primitive = kKinds[kind];
    n.index = r.surface & gpu::kSurfaceIndexMask;
    n.material = materialOf(scene, kind, n.index).name;
    n.distance = r.t;
    n.ambient = toDouble(r.ambient);
    n.local = toDouble(r.local);
    n.kt = r.kt;
    n.mirrorFactor = r.mirrorFactor;
    n.refractFactor = r.refractFactor;
    n.totalInternalReflection = r.kt > 0.0f && r.refractFactor == 0.0f;
    return n;
}

}  // namespace

RayNode recordedRayTree(const gpu::RayTreeLog& log, const Scene& scene, const Vec3& origin) {
    if (log.count > gpu::kRayTreeCapacity) {
        throw UnsupportedError("the pixel's ray tree has " + std::to_string(log.count) + " nodes; the Vulkan recorder keeps " +
                               std::to_string(gpu::kRayTreeCapacity) + " (use --backend cpu or a smaller --max-depth)");
    }
    if (log.count == 0) throw UnsupportedError("the Vulkan kernel did not trace the recorded sample");
    if (log.lightCount > gpu::kRayTreeLightCapacity) {
        throw UnsupportedError("the pixel's ray tree has " + std::to_string(log.lightCount) +
                               " light terms (nodes x lights); the Vulkan recorder keeps " +
                               std::to_string(gpu::kRayTreeLightCapacity) +
                               " (use --backend cpu, fewer lights or a smaller --max-depth)");
    }
    std::vector<std::vector<LightTerm>> lights = lightTermsOf(log, scene);
    // Depth first, each parent before its children: place each record under its parent's path.
    std::map<std::uint32_t, RayNode*> byPath;
    RayNode root = nodeOf(log.nodes[0], scene, origin);
    root.lights = std::move(lights[0]);
    ensure(log.nodes[0].path == gpu::kSignatureRoot, "the first recorded node is the camera ray");
    byPath[gpu::kSignatureRoot] = &root;
    for (std::uint32_t i = 1; i < log.count; ++i) {
        const gpu::RayTreeRecord& r = log.nodes[i];
        const auto parent = byPath.find(r.path >> 1u);
        ensure(parent != byPath.end(), "every recorded node's parent was recorded before it");
        RayNode child = nodeOf(r, scene, origin);
        child.lights = std::move(lights[i]);
        RayNode& p = *parent->second;
        if (child.kind == RayNodeKind::Reflected && p.totalInternalReflection) child.kind = RayNodeKind::TirMirror;
        // Children in the CPU tree's order: the mirror child, then the refracted one.
        const bool mirror = (r.path & 1u) == 0u;
        auto at = mirror ? p.children.begin() : p.children.end();
        byPath[r.path] = &*p.children.insert(at, std::move(child));
        // The insert may move the siblings: their entries point into the vector again.
        for (std::size_t c = 0; c < p.children.size(); ++c) {
            const bool childMirror = p.children[c].kind != RayNodeKind::Refracted;
            byPath[childMirror ? gpu::signatureMirrorChild(r.path >> 1u) : gpu::signatureRefractedChild(r.path >> 1u)] =
                &p.children[c];
        }
    }
    return root;
}

gpu::RayTreeLog readRecordedTree(CommandRunner& runner, const GpuFrame& frame) {
    VkCommandBuffer cmd = runner.begin();
    readBack(cmd, frame.probes, frame.probesReadback, sizeof(gpu::RayTreeLog));
    runner.submitAndWait();
    gpu::RayTreeLog log{};
    frame.probesReadback.read(&log, sizeof log);
    return log;
}

}  // namespace eclair
