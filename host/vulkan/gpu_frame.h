// gpu_frame.h — everything one render needs on the device: the scene's records uploaded as
// their layout places them, the outputs with their readback copies, and the pipelines (made by
// FramePipelines) with every binding pointed at its buffer; plus the two setup steps before
// tracing, clearing the outputs and the warm-up dispatch.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vulkan/compute_pipeline.h"
#include "vulkan/frame_pipelines.h"
#include "vulkan/frame_plan.h"
#include "vulkan/gpu_buffer.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/kernel_specialization.h"
#include "vulkan/record_layout.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

struct GpuFrame {
    // Makes the scene's buffers as `layout` places the records and uploads them (through a
    // staging buffer of at most kUploadStagingBytes, freed afterwards), makes the outputs (minimal
    // buffers for those the plan does not use: every binding needs one) and takes the pipelines
    // (made for `layout`: the chunked kernel for a chunked one), every binding pointed at its
    // buffer. The sizes are frameFootprint's, which checkFootprint has checked against the device.
    GpuFrame(const VulkanContext& context, CommandRunner& runner, const GpuSceneData& data, const FramePlan& plan,
             const RecordLayout& layout, FramePipelines&& pipelines);

    FramePlan plan;
    RecordLayout layout;
    std::vector<GpuBuffer> scene;  // the frame uniforms and each record array: its records, or
                                   // the device addresses of its chunks; bindings in sceneBindings
    std::vector<gpu::uint> sceneBindings;
    std::vector<GpuBuffer> chunks;         // chunked layout: every chunk of every chunkable array
    std::vector<BufferViewHandle> recordTexels;  // unchunked layout: the kTexelRecordArrays' buffers
                                                 // as RGBA32UI texels, in that order
    GpuBuffer radiance, radianceReadback;  // kPassImage: one tile of (sum, count)
    GpuBuffer probes, probesReadback;      // probe: one tile of PixelProbes
    GpuBuffer counters, countersReadback;
    GpuBuffer pixelSamples, pixelLevels, workLists, adaptive;  // adaptive: the whole image
    GpuBuffer pixelsReadback, adaptiveReadback;
    GpuBuffer cameraHits;  // cameraHitsFirst: CameraHitHead, then one tile of CameraHits
    std::vector<std::unique_ptr<ComputePipeline>> pipelines;  // the roles below, in this order
    ComputePipeline* tracer = nullptr;    // kPassImage or kPassAdaptiveBase (none where every tile splits)
    ComputePipeline* cameraTracer = nullptr;  // split tiles (splitsTile): kPassCameraHits
    ComputePipeline* hitShader = nullptr;     // split tiles: kPassShadeHits
    ComputePipeline* hitArguments = nullptr;  // split tiles: camera_hit_args.comp
    ComputePipeline* refiner = nullptr;   // kPassAdaptiveRefine
    ComputePipeline* detector = nullptr;  // adaptive_detect.comp, kDetectBase
    ComputePipeline* propagator = nullptr;  // adaptive_detect.comp, kDetectPropagate
    ComputePipeline* arguments = nullptr; // adaptive_args.comp
    gpu::uint sampleLanes = 1;  // kSpecSampleLanes: the most consecutive samples a refinement dispatch traces per pixel
};

// Zeros the counters, levels and control.
void clearOutputs(CommandRunner& runner, const GpuFrame& frame);

// One empty dispatch per pipeline (a zero-sized tile: every invocation returns at once) so that a
// driver that compiles pipelines lazily (lavapipe JITs at first dispatch) does it during setup.
// The list passes see list counts of zero (detection in its list mode).
void warmUpPipelines(CommandRunner& runner, const GpuFrame& frame);

}  // namespace eclair
