#include "vulkan/kernel_specialization.h"

#include <algorithm>
#include <string>

#include "scene/errors.h"

namespace eclair {

SceneFeatures kernelFeatures(const Scene& scene, const GpuRenderOptions& options) {
    return options.specialise ? deriveFeatures(scene) : SceneFeatures::all();
}

namespace {

bool powerOfTwo(std::uint32_t n) { return n != 0 && (n & (n - 1)) == 0; }

// Lanes of one pixel live in one subgroup, whatever size the driver picks between
// minSubgroupSize and subgroupSize (powers of two), and a workgroup's 64 invocations hold whole pixels.
bool fitsSubgroups(std::uint32_t lanes, const DeviceInfo& device) {
    return powerOfTwo(lanes) && lanes < (1u << gpu::kLaneCounts) && device.subgroupShuffle && powerOfTwo(device.subgroupSize) &&
           powerOfTwo(device.minSubgroupSize) && device.subgroupSize <= 64 && device.minSubgroupSize % lanes == 0;
}

}  // namespace

std::uint32_t sampleLanesFor(const GpuRenderOptions& options, const DeviceInfo& device) {
    if (!options.sampleLanes) {
        const std::uint32_t lanes = std::min(kDefaultSampleLanes, device.minSubgroupSize);
        return fitsSubgroups(lanes, device) ? lanes : 1;
    }
    const std::uint32_t lanes = *options.sampleLanes;
    if (lanes == 1 || fitsSubgroups(lanes, device)) return lanes;
    throw UnsupportedError("sample lanes " + std::to_string(lanes) +
                           ": the adaptive refinement's lanes per pixel must be a power of two dividing the device's "
                           "subgroup size (" + std::to_string(device.minSubgroupSize) + (device.subgroupShuffle ? "" : ", and it has no subgroup shuffles") +
                           "); 1 traces a sample index per dispatch");
}

SpecializationValues specializationFor(const SceneFeatures& f, const RenderSettings& render,
                                       const GpuRenderOptions& options, const DeviceInfo& device, gpu::uint pass) {
    const unsigned stack = stackSizeFor(render.maxDepth);
    if (stack > gpu::kMaxStackSize) {
        throw UnsupportedError("render.max_depth " + std::to_string(render.maxDepth) + " needs a ray stack of " +
                               std::to_string(stack) + " entries; the Vulkan backend supports at most " +
                               std::to_string(gpu::kMaxStackSize) + " (max_depth " +
                               std::to_string(gpu::kMaxStackSize - 1) +
                               "); use --backend cpu or a smaller --max-depth");
    }
    const bool cpuDevice = device.type == VK_PHYSICAL_DEVICE_TYPE_CPU;
    SpecializationValues values{};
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
    values[gpu::kSpecPlanes] = f.planes;
    values[gpu::kSpecSubgroupCounters] = device.subgroupAdd;
    values[gpu::kSpecSampling] = render.aa.mode != AaMode::None;
    values[gpu::kSpecPass] = pass;
    values[gpu::kSpecLoopGuard] = cpuDevice;  // lavapipe cuts loops short past 65,535 iterations
    values[gpu::kSpecNaive] = options.naive;
    values[gpu::kSpecCountNodes] = options.countNodes;
    values[gpu::kSpecProbe] = options.probe;
    values[gpu::kSpecLayer] = options.layer;
    const gpu::uint coherence = options.coherence.value_or(0u);
    values[gpu::kSpecCoherence] =
        device.subgroupVote ? coherence : coherence & ~(gpu::kCoherencePacket | gpu::kCoherenceSpeculativeLeaves);
    values[gpu::kSpecOccluderCache] = options.occluderCache;
    values[gpu::kSpecSampleLanes] = sampleLanesFor(options, device);  // the refiner's and adaptive_args.comp's
    if (options.recordTree) {
        values[gpu::kSpecRecordTree] = 1;
        values[gpu::kSpecRecordPixel] = gpu::uint(options.recordTree->y) << 16 | gpu::uint(options.recordTree->x);
        values[gpu::kSpecRecordSample] = gpu::uint(std::max(options.recordTree->sample, 0));
    }
    return values;
}

gpu::uint defaultCoherence(const DeviceInfo& device) {
    if (device.type != VK_PHYSICAL_DEVICE_TYPE_CPU) return 0u;
    return gpu::kCoherenceMorton | gpu::kCoherenceClosestLeavesQueued | gpu::kCoherenceShadowLeavesQueued;
}

PipelineSpecializations pipelineSpecializations(const Scene& scene, const GpuRenderOptions& options,
                                                const DeviceInfo& device) {
    const SceneFeatures features = kernelFeatures(scene, options);
    const bool adaptive = scene.render.aa.mode == AaMode::Adaptive;
    GpuRenderOptions resolved = options;
    resolved.coherence = options.coherence.value_or(defaultCoherence(device));
    auto forPass = [&](gpu::uint pass) { return specializationFor(features, scene.render, resolved, device, pass); };
    return {.tracer = forPass(adaptive ? gpu::kPassAdaptiveBase : gpu::kPassImage),
            .refiner = forPass(gpu::kPassAdaptiveRefine),
            .cameraHits = forPass(gpu::kPassCameraHits),
            .shadeHits = forPass(gpu::kPassShadeHits),
            .lists = forPass(gpu::kPassImage),
            .frozen = options.freezeSpirv};
}

SpecializationValues detectionSpecialization(SpecializationValues lists, gpu::uint mode) {
    ensure(mode == gpu::kDetectBase || mode == gpu::kDetectPropagate, "a detection mode");
    lists[gpu::kSpecDetectMode] = mode;
    return lists;
}

std::uint64_t largestRecordTexels(const std::vector<RecordArray>& arrays) {
    std::uint64_t largest = 0;
    for (const RecordArray& a : arrays) {
        const std::uint64_t perRecord = a.binding == gpu::kBindingBvhNodes      ? gpu::kTexelsPerBvhNode
                                        : a.binding == gpu::kBindingPrimitives  ? gpu::kTexelsPerPrimitive
                                        : a.binding == gpu::kBindingMaterials   ? gpu::kTexelsPerMaterial
                                        : a.binding == gpu::kBindingPointLights ? gpu::kTexelsPerPointLight
                                        : a.binding == gpu::kBindingPlanes      ? gpu::kTexelsPerPlane
                                                                                : 0;
        largest = std::max(largest, a.count * perRecord);
    }
    return largest;
}

std::uint64_t largestRecordTexels(const GpuSceneData& data) { return largestRecordTexels(recordArraysOf(data, false)); }

bool recordTexelsFor(const GpuRenderOptions& options, const DeviceInfo& device, bool chunkedLayout,
                     std::uint64_t largestTexels, std::uint64_t maxTexelBufferElements) {
    const bool wanted = options.recordTexels.value_or(device.type == VK_PHYSICAL_DEVICE_TYPE_CPU);
    return wanted && !chunkedLayout && largestTexels <= maxTexelBufferElements;
}

void setRecordTexels(PipelineSpecializations& specializations, bool on) {
    for (SpecializationValues* v : {&specializations.tracer, &specializations.refiner,
                                    &specializations.cameraHits, &specializations.shadeHits, &specializations.lists}) {
        (*v)[gpu::kSpecRecordTexels] = on ? 1u : 0u;
    }
}

}  // namespace eclair
