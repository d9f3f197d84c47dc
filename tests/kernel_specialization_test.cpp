// kernel_specialization_test.cpp — the per-frame records the renderer sets up before tracing,
// each filled in one place: FrameUniforms (frameUniformsFor, through packScene) and the
// specialization constants of every pipeline (specializationFor), for each antialiasing mode and
// for the render options and device traits they carry.
#include <string>

#include <gtest/gtest.h>

#include "scene/errors.h"
#include "test_support.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/kernel_specialization.h"

namespace eclair {
namespace {

// One sphere under one point light, with `aa` as its render.aa object.
Scene sphereScene(const std::string& aa) {
    return test::sceneFromJson(R"({
      "camera": {"from": [0,0,-4], "at": [0,0,0], "fov": 60},
      "image": {"width": 40, "height": 30},
      "render": {"max_depth": 4, "aa": )" + aa + R"(},
      "materials": {"m": {"kd": 0.5}},
      "lights": [{"type": "point", "position": [0,4,-4], "intensity": [1,1,1]}],
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}]})");
}

DeviceInfo gpuDevice() { return DeviceInfo{.type = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, .subgroupAdd = true}; }

TEST(FrameUniforms, UniformAntialiasingAveragesItsSamplesWithTheScenesSeed) {
    const Scene s = sphereScene(R"({"mode": "uniform", "spp": 8, "seed": 7})");
    const GpuSceneData d = packScene(s);
    EXPECT_EQ(d.frame.samplesPerPixel, 8u);
    EXPECT_EQ(d.frame.sampleSeed, 7u);
    EXPECT_FLOAT_EQ(d.frame.aaThreshold, float(s.render.aa.threshold));
    EXPECT_EQ(d.frame.primitiveCount, 1u);
    EXPECT_EQ(d.frame.bvhNodeCount, d.bvhNodes.size());
    EXPECT_EQ(d.frame.pointLightCount, 1u);
    EXPECT_EQ(d.frame.width, 40u);
    EXPECT_EQ(d.frame.height, 30u);
    EXPECT_EQ(d.frame.maxDepth, 4u);

    const PipelineSpecializations p = pipelineSpecializations(s, GpuRenderOptions{}, gpuDevice());
    EXPECT_EQ(p.tracer[gpu::kSpecPass], gpu::kPassImage);
    EXPECT_EQ(p.tracer[gpu::kSpecSampling], 1u);
    EXPECT_EQ(p.tracer[gpu::kSpecStackSize], 5u);
    EXPECT_EQ(p.tracer[gpu::kSpecSpheres], 1u);
    EXPECT_EQ(p.tracer[gpu::kSpecTriangles], 0u);
    EXPECT_EQ(p.tracer[gpu::kSpecPointLights], 1u);
    EXPECT_EQ(p.tracer[gpu::kSpecShadows], 1u);
}

TEST(FrameUniforms, AdaptiveAntialiasingStartsFromItsBaseSamples) {
    const Scene s = sphereScene(R"({"mode": "adaptive", "base_spp": 4, "max_spp": 64, "threshold": 0.125, "seed": 3})");
    const GpuSceneData d = packScene(s);
    EXPECT_EQ(d.frame.samplesPerPixel, 4u);
    EXPECT_EQ(d.frame.sampleSeed, 3u);
    EXPECT_FLOAT_EQ(d.frame.aaThreshold, 0.125f);

    const PipelineSpecializations p = pipelineSpecializations(s, GpuRenderOptions{}, gpuDevice());
    EXPECT_EQ(p.tracer[gpu::kSpecPass], gpu::kPassAdaptiveBase);
    EXPECT_EQ(p.refiner[gpu::kSpecPass], gpu::kPassAdaptiveRefine);
    EXPECT_EQ(p.lists[gpu::kSpecPass], gpu::kPassImage);
    for (const SpecializationValues* v : {&p.tracer, &p.refiner, &p.lists}) {
        EXPECT_EQ((*v)[gpu::kSpecSampling], 1u);
        EXPECT_EQ((*v)[gpu::kSpecStackSize], 5u);
        EXPECT_EQ((*v)[gpu::kSpecSpheres], 1u);
    }
}

// Base detection and propagation are a pipeline each (lavapipe runs a push constant's both sides):
// the same values but for kSpecDetectMode.
TEST(KernelSpecialization, DetectionModesArePipelinesThatDifferOnlyInTheirMode) {
    const Scene s = sphereScene(R"({"mode": "adaptive"})");
    const PipelineSpecializations p = pipelineSpecializations(s, GpuRenderOptions{}, gpuDevice());
    const SpecializationValues base = detectionSpecialization(p.lists, gpu::kDetectBase);
    const SpecializationValues propagate = detectionSpecialization(p.lists, gpu::kDetectPropagate);
    EXPECT_EQ(base[gpu::kSpecDetectMode], gpu::kDetectBase);
    EXPECT_EQ(propagate[gpu::kSpecDetectMode], gpu::kDetectPropagate);
    for (gpu::uint i = 0; i < gpu::kSpecCount; ++i) {
        if (i != gpu::kSpecDetectMode) {
            EXPECT_EQ(base[i], propagate[i]) << "constant " << i;
        }
    }
    EXPECT_THROW(detectionSpecialization(p.lists, 2u), std::logic_error);
}

TEST(FrameUniforms, WithoutAntialiasingEachPixelTracesItsCentreOnce) {
    const Scene s = sphereScene(R"({"mode": "none"})");
    EXPECT_EQ(packScene(s).frame.samplesPerPixel, 1u);
    const PipelineSpecializations p = pipelineSpecializations(s, GpuRenderOptions{}, gpuDevice());
    EXPECT_EQ(p.tracer[gpu::kSpecPass], gpu::kPassImage);
    EXPECT_EQ(p.tracer[gpu::kSpecSampling], 0u);
}

TEST(KernelSpecialization, CarriesTheRenderOptionsAndTheDevicesTraits) {
    const Scene s = sphereScene(R"({"mode": "none"})");
    const GpuRenderOptions plain{};
    const GpuRenderOptions lab{.specialise = false, .naive = gpu::kNaiveSphere | gpu::kNaiveSlab, .countNodes = true,
                               .probe = true};
    const SpecializationValues onGpu = specializationFor(kernelFeatures(s, plain), s.render, plain, gpuDevice(), gpu::kPassImage);
    EXPECT_EQ(onGpu[gpu::kSpecSubgroupCounters], 1u);
    EXPECT_EQ(onGpu[gpu::kSpecLoopGuard], 0u);
    EXPECT_EQ(onGpu[gpu::kSpecNaive], 0u);
    EXPECT_EQ(onGpu[gpu::kSpecCountNodes], 0u);
    EXPECT_EQ(onGpu[gpu::kSpecProbe], 0u);
    EXPECT_EQ(onGpu[gpu::kSpecCones], 0u);

    const DeviceInfo lavapipe{.type = VK_PHYSICAL_DEVICE_TYPE_CPU, .subgroupAdd = false};
    const SpecializationValues onCpu = specializationFor(kernelFeatures(s, lab), s.render, lab, lavapipe, gpu::kPassImage);
    EXPECT_EQ(onCpu[gpu::kSpecSubgroupCounters], 0u);
    EXPECT_EQ(onCpu[gpu::kSpecLoopGuard], 1u);
    EXPECT_EQ(onCpu[gpu::kSpecNaive], gpu::kNaiveSphere | gpu::kNaiveSlab);
    EXPECT_EQ(onCpu[gpu::kSpecCountNodes], 1u);
    EXPECT_EQ(onCpu[gpu::kSpecProbe], 1u);
    EXPECT_EQ(onCpu[gpu::kSpecCones], 1u);  // specialise off: every feature compiled in
    EXPECT_EQ(onCpu[gpu::kSpecRefraction], 1u);
}

// On CPU devices every scene's walks queue their leaves and pixels go in Morton order (neither
// needs subgroup operations); GPUs keep the plain walk; an explicit choice stands.
TEST(KernelSpecialization, CpuDevicesQueueLeavesAndOrderPixelsInMortonOrderByDefault) {
    const Scene small = sphereScene(R"({"mode": "none"})");
    Scene large = small;
    large.spheres.resize(300, small.spheres[0]);
    const DeviceInfo lavapipe{.type = VK_PHYSICAL_DEVICE_TYPE_CPU, .subgroupAdd = true, .subgroupVote = true};
    const DeviceInfo noVote{.type = VK_PHYSICAL_DEVICE_TYPE_CPU, .subgroupAdd = true, .subgroupVote = false};
    const gpu::uint queued = gpu::kCoherenceMorton | gpu::kCoherenceClosestLeavesQueued | gpu::kCoherenceShadowLeavesQueued;
    EXPECT_EQ(defaultCoherence(lavapipe), queued);
    EXPECT_EQ(defaultCoherence(gpuDevice()), 0u);  // not measured on a GPU
    auto coherenceOf = [](const Scene& s, const GpuRenderOptions& o, const DeviceInfo& d) {
        const PipelineSpecializations p = pipelineSpecializations(s, o, d);
        EXPECT_EQ(p.tracer[gpu::kSpecCoherence], p.shadeHits[gpu::kSpecCoherence]);
        return p.tracer[gpu::kSpecCoherence];
    };
    for (const Scene* s : {&small, static_cast<const Scene*>(&large)}) {
        EXPECT_EQ(coherenceOf(*s, {}, lavapipe), queued);
        EXPECT_EQ(coherenceOf(*s, {}, noVote), queued);
        EXPECT_EQ(coherenceOf(*s, {}, gpuDevice()), 0u);
    }
    EXPECT_EQ(coherenceOf(large, {.coherence = 0u}, lavapipe), 0u);
    const gpu::uint speculative = gpu::kCoherenceShadowLeafBatches | gpu::kCoherenceSpeculativeLeaves;
    EXPECT_EQ(coherenceOf(small, {.coherence = speculative}, lavapipe), speculative);
    EXPECT_EQ(coherenceOf(small, {.coherence = speculative}, noVote),  // speculation needs subgroupAny
              gpu::kCoherenceShadowLeafBatches);
}

// The refinement's sample lanes: 8 by default where subgroups of 8 or more can shuffle, the
// subgroup's size where it is smaller (the least the driver may pick: Intel's SIMD8 under a
// reported 32), 1 without shuffles; a request the device cannot honour is refused by name, not
// traced with a pixel's lanes split over subgroups.
TEST(KernelSpecialization, SampleLanesFitTheDevicesSubgroups) {
    auto device = [](std::uint32_t size, std::uint32_t least, bool shuffle = true) {
        return DeviceInfo{.type = VK_PHYSICAL_DEVICE_TYPE_CPU, .subgroupShuffle = shuffle, .subgroupSize = size,
                          .minSubgroupSize = least};
    };
    const DeviceInfo lavapipe = device(8, 8), nvidia = device(32, 32), narrow = device(4, 4);
    const DeviceInfo noShuffle = device(8, 8, false), odd = device(12, 12), intel = device(32, 8), mali = device(16, 4);
    EXPECT_EQ(sampleLanesFor({}, lavapipe), kDefaultSampleLanes);
    EXPECT_EQ(sampleLanesFor({}, nvidia), kDefaultSampleLanes);
    EXPECT_EQ(sampleLanesFor({}, narrow), 4u);
    EXPECT_EQ(sampleLanesFor({}, noShuffle), 1u);
    EXPECT_EQ(sampleLanesFor({}, odd), 1u);
    EXPECT_EQ(sampleLanesFor({}, intel), 8u);
    EXPECT_EQ(sampleLanesFor({}, mali), 4u);
    EXPECT_THROW(sampleLanesFor({.sampleLanes = 16u}, intel), UnsupportedError) << "SIMD8 would split a pixel";
    EXPECT_EQ(sampleLanesFor({.sampleLanes = 32u}, nvidia), 32u);
    EXPECT_EQ(sampleLanesFor({.sampleLanes = 1u}, noShuffle), 1u);
    for (std::uint32_t bad : {0u, 3u, 16u}) {
        EXPECT_THROW(sampleLanesFor({.sampleLanes = bad}, lavapipe), UnsupportedError) << bad;
    }
    EXPECT_THROW(sampleLanesFor({.sampleLanes = 2u}, noShuffle), UnsupportedError);
    try {
        sampleLanesFor({.sampleLanes = 16u}, lavapipe);
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find("sample lanes 16"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("subgroup size (8)"), std::string::npos) << e.what();
    }
    // The refiner and adaptive_args.comp (the lists' pipeline) read the same value.
    const Scene s = sphereScene(R"({"mode": "adaptive"})");
    const PipelineSpecializations p = pipelineSpecializations(s, {.sampleLanes = 4u}, lavapipe);
    EXPECT_EQ(p.refiner[gpu::kSpecSampleLanes], 4u);
    EXPECT_EQ(p.lists[gpu::kSpecSampleLanes], 4u);
}

}  // namespace
}  // namespace eclair
