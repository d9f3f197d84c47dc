#include "gpu_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <vector>

#include "compute_pipeline.h"
#include "errors.h"
#include "gpu_scene.h"
#include "shaders/shader_sources.h"
#include "vulkan_buffer.h"
#include "vulkan_check.h"

namespace eclair {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// A device-local storage buffer holding `records` (at least one record: Vulkan has no empty
// buffers), plus the staging buffer its contents are copied from.
struct StagedBuffer {
    GpuBuffer device;
    GpuBuffer staging;
};

template <typename T>
StagedBuffer stageRecords(const VulkanContext& context, const std::vector<T>& records) {
    VkDeviceSize bytes = std::max<VkDeviceSize>(sizeof(T), records.size() * sizeof(T));
    if (bytes > context.limits().maxStorageBufferRange) {
        throw UnsupportedError("scene buffer of " + std::to_string(bytes) +
                               " bytes exceeds the device's maxStorageBufferRange");
    }
    StagedBuffer b{
        GpuBuffer(context, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  MemoryUse::DeviceLocal),
        GpuBuffer(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload)};
    // An empty buffer is one zero record (Vulkan has no zero-sized buffers).
    const T empty{};
    b.staging.write(records.empty() ? &empty : records.data(), bytes);
    return b;
}

// One primary command buffer from its own pool, submitted and waited on with a fence.
class CommandRunner {
public:
    explicit CommandRunner(const VulkanContext& context) : context_(context) {
        VkCommandPoolCreateInfo poolInfo{
            .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
            .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
            .queueFamilyIndex = context.queueFamily(),
        };
        VkCommandPool pool = VK_NULL_HANDLE;
        VK_CHECK(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &pool));
        pool_ = CommandPoolHandle(context.device(), pool);
        VkCommandBufferAllocateInfo alloc{
            .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
            .commandPool = pool,
            .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
            .commandBufferCount = 1,
        };
        VK_CHECK(vkAllocateCommandBuffers(context.device(), &alloc, &commands_));
        VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VkFence fence = VK_NULL_HANDLE;
        VK_CHECK(vkCreateFence(context.device(), &fenceInfo, nullptr, &fence));
        fence_ = FenceHandle(context.device(), fence);
    }

    VkCommandBuffer begin() {
        VK_CHECK(vkResetCommandBuffer(commands_, 0));
        VkCommandBufferBeginInfo info{
            .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
            .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT,
        };
        VK_CHECK(vkBeginCommandBuffer(commands_, &info));
        return commands_;
    }

    void submitAndWait() {
        VK_CHECK(vkEndCommandBuffer(commands_));
        VkFence fence = fence_.get();
        VK_CHECK(vkResetFences(context_.device(), 1, &fence));
        VkSubmitInfo submit{
            .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
            .commandBufferCount = 1,
            .pCommandBuffers = &commands_,
        };
        VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, fence));
        VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    }

private:
    const VulkanContext& context_;
    CommandPoolHandle pool_;             // frees commands_
    VkCommandBuffer commands_ = VK_NULL_HANDLE;
    FenceHandle fence_;
};

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkAccessFlags srcAccess,
                   VkAccessFlags dstAccess, VkPipelineStageFlags srcStage,
                   VkPipelineStageFlags dstStage) {
    VkBufferMemoryBarrier barrier{
        .sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER,
        .srcAccessMask = srcAccess,
        .dstAccessMask = dstAccess,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .buffer = buffer,
        .offset = 0,
        .size = VK_WHOLE_SIZE,
    };
    vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 1, &barrier, 0, nullptr);
}

}  // namespace

RenderResult GpuRenderer::render(const Scene& scene, const GpuRenderOptions& options) {
    const std::uint32_t tile =
        options.tileSize != 0 ? options.tileSize
                              : (context_.info().type == VK_PHYSICAL_DEVICE_TYPE_CPU ? 128u : 512u);
    ensure(tile >= gpu::kWorkgroupSize, "tile size smaller than a workgroup");
    const auto setupStart = Clock::now();
    const SceneFeatures features = options.specialise ? deriveFeatures(scene) : SceneFeatures::all();
    auto specialization = specializationFor(features, scene.render.maxDepth);
    specialization[gpu::kSpecSubgroupCounters] = context_.info().subgroupAdd ? 1u : 0u;
    const GpuSceneData data = packScene(scene);
    const VulkanContext& context = context_;

    // Scene buffers, by binding.
    std::vector<StagedBuffer> sceneBuffers;
    std::vector<gpu::uint> sceneBindings;
    auto stage = [&](gpu::uint binding, const auto& records) {
        sceneBuffers.push_back(stageRecords(context, records));
        sceneBindings.push_back(binding);
    };
    stage(gpu::kBindingFrame, std::vector<gpu::FrameUniforms>{data.frame});
    stage(gpu::kBindingMaterials, data.materials);
    stage(gpu::kBindingPrimitives, data.primitives);
    stage(gpu::kBindingPlanes, data.planes);
    stage(gpu::kBindingPointLights, data.pointLights);
    stage(gpu::kBindingAreaLights, data.areaLights);
    stage(gpu::kBindingBvhNodes, data.bvhNodes);
    stage(gpu::kBindingVertexNormals, data.vertexNormals);

    // Per-tile output: radiance of one tile and the ray counters, with their readback copies.
    const VkDeviceSize tileBytes = VkDeviceSize(tile) * tile * sizeof(gpu::vec4);
    GpuBuffer radiance(context, tileBytes,
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       MemoryUse::DeviceLocal);
    GpuBuffer radianceReadback(context, tileBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    GpuBuffer counters(context, sizeof(gpu::RayCounters),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       MemoryUse::DeviceLocal);
    GpuBuffer countersReadback(context, sizeof(gpu::RayCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               MemoryUse::Readback);

    ComputePipeline pipeline(context, {.spirv = whittedShaderSpirv(),
                                       .storageBufferCount = gpu::kBindingCount,
                                       .pushConstantBytes = sizeof(gpu::TilePush),
                                       .specialization = specialization});
    std::vector<VkBuffer> bindings(gpu::kBindingCount, VK_NULL_HANDLE);
    for (std::size_t i = 0; i < sceneBuffers.size(); ++i) {
        bindings[sceneBindings[i]] = sceneBuffers[i].device.handle();
    }
    bindings[gpu::kBindingImage] = radiance.handle();
    bindings[gpu::kBindingCounters] = counters.handle();
    ensure(std::none_of(bindings.begin(), bindings.end(), [](VkBuffer b) { return b == VK_NULL_HANDLE; }),
           "every binding has a buffer");
    pipeline.bindBuffers(bindings);

    // Upload: copy every staging buffer to its device buffer.
    CommandRunner runner(context);
    VkCommandBuffer cmd = runner.begin();
    for (StagedBuffer& b : sceneBuffers) {
        VkBufferCopy region{.srcOffset = 0, .dstOffset = 0, .size = b.device.size()};
        vkCmdCopyBuffer(cmd, b.staging.handle(), b.device.handle(), 1, &region);
        // Barrier to ensure the copies land before any dispatch reads the scene.
        bufferBarrier(cmd, b.device.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    }
    runner.submitAndWait();

    // One empty dispatch (a zero-sized tile: every invocation returns at once) so that a driver
    // that compiles the pipeline lazily (lavapipe JITs at first dispatch) does it during setup.
    cmd = runner.begin();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline());
    {
        VkDescriptorSet set = pipeline.descriptorSet();
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
        gpu::TilePush empty{.origin = {0, 0}, .extent = {0, 0}};
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof empty, &empty);
        vkCmdDispatch(cmd, 1, 1, 1);
    }
    runner.submitAndWait();

    RenderResult result;
    result.device = context.info().name;
    result.bvh = data.bvhStats;
    result.image = Image(scene.width, scene.height);
    result.setupSeconds = secondsSince(setupStart);
    const auto renderStart = Clock::now();

    std::vector<gpu::vec4> tilePixels(std::size_t(tile) * tile);
    const auto width = static_cast<std::uint32_t>(scene.width);
    const auto height = static_cast<std::uint32_t>(scene.height);
    for (std::uint32_t y0 = 0; y0 < height; y0 += tile) {
        for (std::uint32_t x0 = 0; x0 < width; x0 += tile) {
            gpu::TilePush push{.origin = {x0, y0},
                               .extent = {std::min(tile, width - x0), std::min(tile, height - y0)}};
            cmd = runner.begin();
            vkCmdFillBuffer(cmd, counters.handle(), 0, VK_WHOLE_SIZE, 0);
            // Barrier to ensure the counters are zero before the shader adds to them.
            bufferBarrier(cmd, counters.handle(), VK_ACCESS_TRANSFER_WRITE_BIT,
                          VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                          VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline());
            VkDescriptorSet set = pipeline.descriptorSet();
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
            vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
            const std::uint32_t groupsX = (push.extent.x + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize;
            const std::uint32_t groupsY = (push.extent.y + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize;
            vkCmdDispatch(cmd, groupsX, groupsY, 1);
            // Barrier to ensure the shader's writes are done before they are copied out.
            for (VkBuffer b : {radiance.handle(), counters.handle()}) {
                bufferBarrier(cmd, b, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                              VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
            }
            const VkDeviceSize usedBytes = VkDeviceSize(push.extent.x) * push.extent.y * sizeof(gpu::vec4);
            VkBufferCopy pixelsRegion{.srcOffset = 0, .dstOffset = 0, .size = usedBytes};
            vkCmdCopyBuffer(cmd, radiance.handle(), radianceReadback.handle(), 1, &pixelsRegion);
            VkBufferCopy countersRegion{.srcOffset = 0, .dstOffset = 0, .size = sizeof(gpu::RayCounters)};
            vkCmdCopyBuffer(cmd, counters.handle(), countersReadback.handle(), 1, &countersRegion);
            // Barrier to ensure the copies are visible to the host once the fence signals.
            for (VkBuffer b : {radianceReadback.handle(), countersReadback.handle()}) {
                bufferBarrier(cmd, b, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT,
                              VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT);
            }
            runner.submitAndWait();

            radianceReadback.read(tilePixels.data(), usedBytes);
            for (std::uint32_t y = 0; y < push.extent.y; ++y) {
                for (std::uint32_t x = 0; x < push.extent.x; ++x) {
                    const gpu::vec4& p = tilePixels[std::size_t(y) * push.extent.x + x];
                    result.image.at(int(x0 + x), int(y0 + y)) = glm::vec3(p);
                }
            }
            gpu::RayCounters c{};
            countersReadback.read(&c, sizeof c);
            result.rays += RayCounts{c.camera, c.shadow, c.reflected, c.refracted};
        }
    }
    result.renderSeconds = secondsSince(renderStart);
    return result;
}

}  // namespace eclair
