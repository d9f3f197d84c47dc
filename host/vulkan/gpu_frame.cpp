#include "vulkan/gpu_frame.h"

#include <algorithm>
#include <span>
#include <string>

#include "scene/errors.h"
#include "shader_sources.h"
#include "vulkan/kernel_dispatch.h"

namespace eclair {
namespace {

constexpr VkBufferUsageFlags kStorage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

GpuBuffer storageBuffer(const VulkanContext& context, VkDeviceSize bytes, VkBufferUsageFlags extraUsage = 0) {
    return GpuBuffer(context, bytes, kStorage | extraUsage, MemoryUse::DeviceLocal);
}

GpuBuffer readbackBuffer(const VulkanContext& context, VkDeviceSize bytes) {
    return GpuBuffer(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
}

// The scene's records, each in a device buffer with its staging copy. The primitive ids only
// serve probes.
void stageScene(const VulkanContext& context, const GpuSceneData& data, GpuFrame& f) {
    auto stage = [&](gpu::uint binding, const auto& records) {
        f.scene.push_back(stageRecords(context, records));
        f.sceneBindings.push_back(binding);
    };
    stage(gpu::kBindingFrame, std::vector<gpu::FrameUniforms>{data.frame});
    stage(gpu::kBindingMaterials, data.materials);
    stage(gpu::kBindingPrimitives, data.primitives);
    stage(gpu::kBindingPlanes, data.planes);
    stage(gpu::kBindingPointLights, data.pointLights);
    stage(gpu::kBindingAreaLights, data.areaLights);
    stage(gpu::kBindingBvhNodes, data.bvhNodes);
    stage(gpu::kBindingVertexNormals, data.vertexNormals);
    stage(gpu::kBindingPrimitiveIds, f.plan.probe ? data.primitiveIds : std::vector<gpu::uint>{});
}

// The radiance of one tile (no AA, uniform) or the whole image's pixel samples and work lists
// (adaptive), the probes of one tile, the ray counters, and their readback copies.
void makeOutputs(const VulkanContext& context, GpuFrame& f) {
    const FramePlan& plan = f.plan;
    const VkDeviceSize tilePixels = VkDeviceSize(plan.tile) * plan.tile;
    const VkDeviceSize tileBytes = plan.adaptive ? 16 : tilePixels * sizeof(gpu::vec4);
    const VkDeviceSize imagePixels = plan.adaptive ? VkDeviceSize(plan.width) * plan.height : 1;
    f.radiance = storageBuffer(context, tileBytes);
    f.radianceReadback = readbackBuffer(context, tileBytes);
    const VkDeviceSize probeBytes = (plan.probe ? tilePixels : 1) * sizeof(gpu::PixelProbe);
    f.probes = storageBuffer(context, probeBytes);
    if (plan.probe) f.probesReadback = readbackBuffer(context, probeBytes);
    f.counters = storageBuffer(context, sizeof(gpu::RayCounters));
    f.countersReadback = readbackBuffer(context, sizeof(gpu::RayCounters));
    f.pixelSamples = storageBuffer(context, imagePixels * sizeof(gpu::PixelSamples));
    f.pixelLevels = storageBuffer(context, imagePixels * sizeof(gpu::uint));
    f.workLists = storageBuffer(context, 2 * imagePixels * sizeof(gpu::uint));
    f.adaptive = storageBuffer(context, sizeof(gpu::AdaptiveControl), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    if (plan.adaptive) {
        f.pixelsReadback = readbackBuffer(context, f.pixelSamples.size());
        f.adaptiveReadback = readbackBuffer(context, sizeof(gpu::AdaptiveControl));
    }
    if (f.pixelSamples.size() > context.limits().maxStorageBufferRange) {
        throw UnsupportedError("adaptive antialiasing at " + std::to_string(plan.width) + "x" +
                               std::to_string(plan.height) +
                               " needs a pixel buffer beyond the device's maxStorageBufferRange");
    }
}

// The buffer of every binding, by binding number.
std::vector<VkBuffer> bindingsOf(const GpuFrame& f) {
    std::vector<VkBuffer> bindings(gpu::kBindingCount, VK_NULL_HANDLE);
    for (std::size_t i = 0; i < f.scene.size(); ++i) bindings[f.sceneBindings[i]] = f.scene[i].device.handle();
    bindings[gpu::kBindingImage] = f.radiance.handle();
    bindings[gpu::kBindingCounters] = f.counters.handle();
    bindings[gpu::kBindingPixelSamples] = f.pixelSamples.handle();
    bindings[gpu::kBindingPixelLevels] = f.pixelLevels.handle();
    bindings[gpu::kBindingWorkLists] = f.workLists.handle();
    bindings[gpu::kBindingAdaptive] = f.adaptive.handle();
    bindings[gpu::kBindingProbes] = f.probes.handle();
    ensure(std::none_of(bindings.begin(), bindings.end(), [](VkBuffer b) { return b == VK_NULL_HANDLE; }),
           "every binding has a buffer");
    return bindings;
}

void makePipelines(const VulkanContext& context, const PipelineSpecializations& values, GpuFrame& f) {
    const std::vector<VkBuffer> bindings = bindingsOf(f);
    auto pipeline = [&](std::span<const std::uint32_t> spirv, const SpecializationValues& specialization) {
        f.pipelines.push_back(std::make_unique<ComputePipeline>(
            context, ComputePipelineDesc{.spirv = spirv,
                                         .storageBufferCount = gpu::kBindingCount,
                                         .pushConstantBytes = sizeof(gpu::TilePush),
                                         .specialization = specialization}));
        f.pipelines.back()->bindBuffers(bindings);
        return f.pipelines.back().get();
    };
    f.tracer = pipeline(whittedShaderSpirv(), values.tracer);
    if (f.plan.adaptive) {
        f.refiner = pipeline(whittedShaderSpirv(), values.refiner);
        f.detector = pipeline(adaptiveDetectShaderSpirv(), values.lists);
        f.arguments = pipeline(adaptiveArgsShaderSpirv(), values.lists);
    }
}

}  // namespace

FramePlan planFrame(const Scene& scene, const GpuRenderOptions& options, const DeviceInfo& device) {
    const std::uint32_t automaticTile = device.type == VK_PHYSICAL_DEVICE_TYPE_CPU ? 128u : 512u;
    const FramePlan plan{.width = static_cast<std::uint32_t>(scene.width),
                         .height = static_cast<std::uint32_t>(scene.height),
                         .tile = options.tileSize != 0 ? options.tileSize : automaticTile,
                         .adaptive = scene.render.aa.mode == AaMode::Adaptive,
                         .probe = options.probe};
    ensure(plan.tile >= gpu::kWorkgroupSize, "tile size smaller than a workgroup");
    if (plan.probe && scene.render.aa.mode != AaMode::None) {
        throw UnsupportedError("probing pixels needs render.aa mode \"none\"");
    }
    return plan;
}

GpuFrame::GpuFrame(const VulkanContext& context, const GpuSceneData& data, const FramePlan& framePlan,
                   const PipelineSpecializations& specializations)
    : plan(framePlan) {
    stageScene(context, data, *this);
    makeOutputs(context, *this);
    makePipelines(context, specializations, *this);
}

void uploadFrame(CommandRunner& runner, const GpuFrame& frame) {
    VkCommandBuffer cmd = runner.begin();
    for (const StagedBuffer& b : frame.scene) {
        VkBufferCopy region{.srcOffset = 0, .dstOffset = 0, .size = b.device.size()};
        vkCmdCopyBuffer(cmd, b.staging.handle(), b.device.handle(), 1, &region);
        // Barrier to ensure the copies land before any dispatch reads the scene.
        bufferBarrier(cmd, b.device.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    }
    for (const GpuBuffer* b : {&frame.counters, &frame.pixelLevels, &frame.adaptive}) {
        vkCmdFillBuffer(cmd, b->handle(), 0, VK_WHOLE_SIZE, 0);
        // Barrier to ensure the zeros are in place before any shader adds to them.
        bufferBarrier(cmd, b->handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    }
    runner.submitAndWait();
}

void warmUpPipelines(CommandRunner& runner, const GpuFrame& frame) {
    VkCommandBuffer cmd = runner.begin();
    for (const auto& p : frame.pipelines) dispatch(cmd, *p, gpu::TilePush{.mode = gpu::kDetectPropagate}, 1, 1);
    runner.submitAndWait();
}

}  // namespace eclair
