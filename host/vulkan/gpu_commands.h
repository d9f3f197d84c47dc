// gpu_commands.h — small helpers of the Vulkan backend: one-shot command buffers submitted and
// waited on, buffer barriers and copies back to the host.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "scene/errors.h"
#include "vulkan/gpu_buffer.h"
#include "vulkan/vulkan_context.h"
#include "vulkan/vulkan_handles.h"

namespace eclair {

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

// Every compute shader write before `cmd`'s next commands, visible to every compute shader
// access and indirect-argument read after (a global memory barrier).
void computeMemoryBarrier(VkCommandBuffer cmd);

// Copies the first `bytes` of `from` (all of it by default) into the host-visible `to` at the
// end of `cmd`, after every shader write to `from` and visible to the host once the fence signals.
void readBack(VkCommandBuffer cmd, const GpuBuffer& from, const GpuBuffer& to, VkDeviceSize bytes = VK_WHOLE_SIZE);

}  // namespace eclair
