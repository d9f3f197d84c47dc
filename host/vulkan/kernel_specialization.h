// kernel_specialization.h — the specialization constants of the backend's pipelines (the kSpec*
// ids of shaders/gpu_types.h), all set in one place from the scene's features and settings, the
// render options, the device and the pass a pipeline runs. No Vulkan calls: testable anywhere.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gpu_types.h"
#include "scene/scene.h"
#include "scene/scene_features.h"
#include "vulkan/gpu_render_options.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/record_layout.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

// Indexed by the kSpec* ids.
using SpecializationValues = std::array<std::uint32_t, gpu::kSpecCount>;

// The features the kernel is compiled for: the scene's, or every one without options.specialise.
SceneFeatures kernelFeatures(const Scene& scene, const GpuRenderOptions& options);

// The gpu::kCoherence* bits of a render whose options leave them unset: on a CPU device Morton-
// ordered pixels and leaves queued for closest-hit and shadow rays, else none (not measured on a
// GPU). Measured on lavapipe by kernel instructions (docs/performance.md, "Leaves queued"): the
// bunny's camera rays 0.87 of the former walk's, with shadows 0.87; SPD scenes at 128 x 128
// 0.79 (rings-sf2) to 0.97 (tree-sf3, 32 primitives). The former default, speculative leaf
// batches for shadow rays in scenes of 256 primitives or more and for closest hits where they
// had spheres or cones, lost to the queue on every such scene measured; below 256 the plain walk
// lost to it too, except by 0.3 % on tree-sf3 without Morton pixels (with them: 0.97).
gpu::uint defaultCoherence(const DeviceInfo& device);

// The most consecutive samples of one pixel that the adaptive refinement traces in one dispatch,
// a lane each (kSpecSampleLanes): options.sampleLanes, else kDefaultSampleLanes where
// the device can shuffle within subgroups it divides, else 1 (a dispatch per sample index).
// Throws UnsupportedError for a value that is not a power of two dividing the fewest lanes the
// device's subgroups may have (DeviceInfo::minSubgroupSize, at most 64), or above 1 on a device
// without subgroup shuffles.
inline constexpr std::uint32_t kDefaultSampleLanes = 8;
std::uint32_t sampleLanesFor(const GpuRenderOptions& options, const DeviceInfo& device);

// Every specialization constant of a pipeline running `pass` (kPass*). Throws UnsupportedError
// when render.maxDepth needs a deeper pending-ray stack than the shader allows.
SpecializationValues specializationFor(const SceneFeatures& features, const RenderSettings& render,
                                       const GpuRenderOptions& options, const DeviceInfo& device, gpu::uint pass);

// The values of each pipeline a frame builds.
struct PipelineSpecializations {
    SpecializationValues tracer;   // kPassImage, or kPassAdaptiveBase with adaptive antialiasing
    SpecializationValues refiner;  // kPassAdaptiveRefine (used with adaptive antialiasing only)
    SpecializationValues cameraHits;  // kPassCameraHits (FramePlan::cameraHitsFirst only)
    SpecializationValues shadeHits;   // kPassShadeHits (FramePlan::cameraHitsFirst only)
    SpecializationValues lists;    // adaptive_detect.comp, adaptive_args.comp, camera_hit_args.comp: kPassImage
    // The values frozen into the SPIR-V before the driver sees it (vulkan/specialized_spirv.h);
    // false: the module as built with VkSpecializationInfo only (GpuRenderOptions::freezeSpirv).
    bool frozen = true;
};

PipelineSpecializations pipelineSpecializations(const Scene& scene, const GpuRenderOptions& options,
                                                const DeviceInfo& device);

// adaptive_detect.comp's values: `lists` with kSpecDetectMode = `mode` (kDetectBase or
// kDetectPropagate).
SpecializationValues detectionSpecialization(SpecializationValues lists, gpu::uint mode);

// The record arrays (their kBinding*) read as texels through kBindingBvhNodeTexels and on, in
// that order.
inline constexpr std::array<gpu::uint, gpu::kTexelBindingCount> kTexelRecordArrays{
    gpu::kBindingBvhNodes, gpu::kBindingPrimitives, gpu::kBindingMaterials, gpu::kBindingPointLights, gpu::kBindingPlanes};
static_assert(gpu::kBindingBvhNodeTexels == gpu::kBindingCount + 0 && gpu::kBindingPrimitiveTexels == gpu::kBindingCount + 1 &&
                  gpu::kBindingMaterialTexels == gpu::kBindingCount + 2 && gpu::kBindingPointLightTexels == gpu::kBindingCount + 3 &&
                  gpu::kBindingPlaneTexels == gpu::kBindingCount + 4,
              "kTexelRecordArrays[i] is read through binding kBindingCount + i");

// Texels of the largest of those arrays in `data`, or of `arrays` (their counts).
std::uint64_t largestRecordTexels(const GpuSceneData& data);
std::uint64_t largestRecordTexels(const std::vector<RecordArray>& arrays);

// Whether the pipelines fetch those arrays as texels (kSpecRecordTexels): options.recordTexels,
// else on for a CPU device; off for a chunked layout or an array of more than
// maxTexelBufferElements texels.
bool recordTexelsFor(const GpuRenderOptions& options, const DeviceInfo& device, bool chunkedLayout,
                     std::uint64_t largestTexels, std::uint64_t maxTexelBufferElements);

// Sets kSpecRecordTexels in every pipeline's values.
void setRecordTexels(PipelineSpecializations& specializations, bool on);

}  // namespace eclair
