// gpu_frame.h — everything one render needs on the device: the staged scene, the outputs with
// their readback copies, and the pipelines with every binding pointed at its buffer; plus the
// two setup steps before tracing, the upload and the warm-up dispatch.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "scene/scene.h"
#include "vulkan/compute_pipeline.h"
#include "vulkan/gpu_buffer.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_render_options.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/kernel_specialization.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

// The shape of one render: image size, tile side and which outputs the trace mode needs.
struct FramePlan {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t tile = 0;  // pixels per tile side, at least one workgroup
    bool adaptive = false;   // render.aa mode adaptive: whole-image pixel samples and work lists
    bool probe = false;      // GpuRenderOptions::probe: PixelProbes instead of radiance
};

// Tile side: options.tileSize, else 128 on a CPU device and 512 on a GPU. Throws
// UnsupportedError for probes with antialiasing.
FramePlan planFrame(const Scene& scene, const GpuRenderOptions& options, const DeviceInfo& device);

struct GpuFrame {
    // Stages the scene, makes the outputs (minimal buffers for those the plan does not use: every
    // binding needs one) and the pipelines. Throws UnsupportedError when a buffer exceeds the
    // device's maxStorageBufferRange.
    GpuFrame(const VulkanContext& context, const GpuSceneData& data, const FramePlan& plan,
             const PipelineSpecializations& specializations);

    FramePlan plan;
    std::vector<StagedBuffer> scene;  // with their bindings in sceneBindings
    std::vector<gpu::uint> sceneBindings;
    GpuBuffer radiance, radianceReadback;  // kPassImage: one tile of (sum, count)
    GpuBuffer probes, probesReadback;      // probe: one tile of PixelProbes
    GpuBuffer counters, countersReadback;
    GpuBuffer pixelSamples, pixelLevels, workLists, adaptive;  // adaptive: the whole image
    GpuBuffer pixelsReadback, adaptiveReadback;
    std::vector<std::unique_ptr<ComputePipeline>> pipelines;  // the roles below, in this order
    ComputePipeline* tracer = nullptr;    // kPassImage or kPassAdaptiveBase
    ComputePipeline* refiner = nullptr;   // kPassAdaptiveRefine
    ComputePipeline* detector = nullptr;  // adaptive_detect.comp
    ComputePipeline* arguments = nullptr; // adaptive_args.comp
};

// Copies the staged scene to its device buffers and zeros the counters, levels and control.
void uploadFrame(CommandRunner& runner, const GpuFrame& frame);

// One empty dispatch per pipeline (a zero-sized tile: every invocation returns at once) so that a
// driver that compiles pipelines lazily (lavapipe JITs at first dispatch) does it during setup.
// The list passes see list counts of zero (detection in its list mode).
void warmUpPipelines(CommandRunner& runner, const GpuFrame& frame);

}  // namespace eclair
