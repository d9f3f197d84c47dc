// gpu_commands.h — small helpers of the Vulkan backend: staged uploads, one-shot command
// buffers submitted and waited on, buffer barriers and copies back to the host.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "scene/errors.h"
#include "vulkan/gpu_buffer.h"
#include "vulkan/vulkan_context.h"
#include "vulkan/vulkan_handles.h"

namespace eclair {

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
    explicit CommandRunner(const VulkanContext& context);
    VkCommandBuffer begin();
    void submitAndWait();

private:
    const VulkanContext& context_;
    CommandPoolHandle pool_;             // frees commands_
    VkCommandBuffer commands_ = VK_NULL_HANDLE;
    FenceHandle fence_;
};

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkAccessFlags srcAccess,
                   VkAccessFlags dstAccess, VkPipelineStageFlags srcStage,
                   VkPipelineStageFlags dstStage);

// Shader writes to `buffer` done before later dispatches read or add to it (compute to compute).
void computeBarrier(VkCommandBuffer cmd, VkBuffer buffer);

// Copies the first `bytes` of `from` (all of it by default) into the host-visible `to` at the
// end of `cmd`, after every shader write to `from` and visible to the host once the fence signals.
void readBack(VkCommandBuffer cmd, const GpuBuffer& from, const GpuBuffer& to, VkDeviceSize bytes = VK_WHOLE_SIZE);

}  // namespace eclair
