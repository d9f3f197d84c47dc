// kernel_dispatch.h — recording one dispatch of a pipeline: the pipeline, its descriptor set and
// the TilePush constants bound, then a direct or an indirect dispatch.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu_types.h"
#include "vulkan/compute_pipeline.h"

namespace eclair {

// Workgroups covering n invocations along one axis.
std::uint32_t groupsFor(std::uint32_t n);

void dispatch(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, std::uint32_t x,
              std::uint32_t y);

// Which of the dispatches adaptive_args.comp wrote into AdaptiveControl: an invocation per item
// of the work list just built, or push.sampleLanes per item (the refinement).
enum class ListDispatch { Items, SampleLanes };

// Over the work list just built, with the arguments adaptive_args.comp wrote for `over` (and, for
// SampleLanes, for push.sampleLanes: a power of 2 up to 64, 0 counting as 1).
void dispatchIndirect(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, VkBuffer args,
                      ListDispatch over);

// Over the VkDispatchIndirectCommand at `offset` in `args` (CameraHitHead: offset 0).
void dispatchIndirectAt(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, VkBuffer args,
                        VkDeviceSize offset);

}  // namespace eclair
