// frame_footprint.h — every buffer one render allocates, with its bytes and its memory use,
// computed from record counts: before the BVH is built (a lower bound on its nodes) so that a
// scene the device cannot hold is refused before any long work, and again exactly after packing.
// Pure C++: no Vulkan calls (device_memory.h checks a footprint against the device).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "vulkan/frame_plan.h"
#include "vulkan/gpu_buffer.h"
#include "vulkan/record_layout.h"

namespace eclair {

struct BufferNeed {
    std::string name;
    std::uint64_t bytes = 0;
    MemoryUse use = MemoryUse::DeviceLocal;
    bool bound = false;   // shown whole through one binding: at most maxStorageBufferRange
    bool atLeast = false;  // `bytes` is a lower bound
    bool chunkable = false;  // a record array that could be split into chunks
    bool chunked = false;    // split into chunks, each within BufferLimits::chunkBytes
};

struct FrameFootprint {
    RecordLayout layout;
    std::vector<BufferNeed> buffers;  // the chunks of an array as one entry
    std::uint64_t hostRecordBytes = 0;  // the packed records in host memory (GpuSceneData)
    std::uint64_t uploadBytes = 0;      // staged to the device: records, chunk addresses, uniforms
};

FrameFootprint frameFootprint(const std::vector<RecordArray>& arrays, const FramePlan& plan,
                              const BufferLimits& limits);

// "10,000,000 spheres, 0 triangles, 0 cones, 1 plane at 48x40" for messages.
std::string sceneSizeOf(const Scene& scene);

// "457.8 MiB (480,000,000 bytes)", or "160 bytes" below 1 KiB, for messages.
std::string formatBytes(std::uint64_t bytes);

}  // namespace eclair
