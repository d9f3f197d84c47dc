// device_memory.h — what the device offers a frame (its memory heaps, what each has left, the
// buffer limits) and the check of a frame's footprint against it: a refusal that names the
// scene's size, what it needs and what the device has.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vulkan/frame_footprint.h"
#include "vulkan/gpu_render_options.h"
#include "vulkan/record_layout.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

struct DeviceMemory {
    std::string device;                      // its name, for messages
    BufferLimits limits;
    std::vector<std::uint64_t> heapBytes;    // each heap's size
    std::vector<std::uint64_t> heapAvailable;  // what each heap has left for this process
    std::array<std::uint32_t, 3> heapOf{};   // the heap of each MemoryUse, by its value
    bool budget = false;                     // heapAvailable from VK_EXT_memory_budget
};

// The device's, with GpuRenderOptions' test limits applied.
DeviceMemory deviceMemoryOf(const VulkanContext& context, const GpuRenderOptions& options);

// Throws UnsupportedError when a bound buffer exceeds limits.bindingRange, a buffer exceeds
// limits.bufferBytes, or the buffers of a heap exceed what it has left. `scene` is sceneSizeOf.
void checkFootprint(const FrameFootprint& footprint, const DeviceMemory& memory, const std::string& scene);

}  // namespace eclair
