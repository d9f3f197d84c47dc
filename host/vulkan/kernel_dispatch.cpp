#include "vulkan/kernel_dispatch.h"

#include <algorithm>
#include <bit>
#include <cstddef>

#include "scene/errors.h"

namespace eclair {
namespace {

// Binds the pipeline, its buffers and the push constants for the dispatch that follows.
void bindForDispatch(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline());
    VkDescriptorSet set = p.descriptorSet();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout(), 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
}

}  // namespace

std::uint32_t groupsFor(std::uint32_t n) { return (n + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize; }

void dispatch(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, std::uint32_t x,
              std::uint32_t y) {
    bindForDispatch(cmd, p, push);
    vkCmdDispatch(cmd, x, y, 1);
}

void dispatchIndirect(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, VkBuffer args,
                      ListDispatch over) {
    VkDeviceSize offset = offsetof(gpu::AdaptiveControl, dispatchX);
    if (over != ListDispatch::Items) {
        // The command for push.sampleLanes = 2^i lanes a pixel is element i.
        const std::uint32_t lanes = std::max(push.sampleLanes, 1u);
        ensure(std::has_single_bit(lanes) && lanes < (1u << gpu::kLaneCounts), "a dispatch's sample lanes are a power of 2 up to 64");
        const VkDeviceSize element = VkDeviceSize(std::countr_zero(lanes)) * sizeof(gpu::DispatchCommand);
        offset = offsetof(gpu::AdaptiveControl, refineDispatch) + element;
    }
    dispatchIndirectAt(cmd, p, push, args, offset);
}

void dispatchIndirectAt(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, VkBuffer args,
                        VkDeviceSize offset) {
    bindForDispatch(cmd, p, push);
    vkCmdDispatchIndirect(cmd, args, offset);
}

}  // namespace eclair
