#include "vulkan/kernel_dispatch.h"

#include <cstddef>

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
    if (over == ListDispatch::SampleLanes) offset = offsetof(gpu::AdaptiveControl, refineDispatchX);
    if (over == ListDispatch::DenseBlocks) offset = offsetof(gpu::AdaptiveControl, denseDispatchX);
    dispatchIndirectAt(cmd, p, push, args, offset);
}

void dispatchIndirectAt(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, VkBuffer args,
                        VkDeviceSize offset) {
    bindForDispatch(cmd, p, push);
    vkCmdDispatchIndirect(cmd, args, offset);
}

}  // namespace eclair
