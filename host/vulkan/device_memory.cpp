#include "vulkan/device_memory.h"

#include <algorithm>

#include "scene/errors.h"
#include "vulkan/gpu_buffer.h"

namespace eclair {
namespace {

constexpr VkBufferUsageFlags kStorageUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
constexpr VkBufferUsageFlags kUploadUsage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
constexpr VkBufferUsageFlags kReadbackUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;

std::string needName(const BufferNeed& b) { return (b.atLeast ? "at least " : "") + formatBytes(b.bytes); }

// The largest buffers of one heap, for the message.
std::string largestOf(std::vector<const BufferNeed*> buffers) {
    std::sort(buffers.begin(), buffers.end(), [](const BufferNeed* a, const BufferNeed* b) { return a->bytes > b->bytes; });
    std::string out;
    std::uint64_t rest = 0;
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        if (i < 4) out += (i ? "; " : "") + buffers[i]->name + " " + needName(*buffers[i]);
        else rest += buffers[i]->bytes;
    }
    if (rest != 0) out += "; the other " + std::to_string(buffers.size() - 4) + " buffers " + formatBytes(rest);
    return out;
}

}  // namespace

DeviceMemory deviceMemoryOf(const VulkanContext& context, const GpuRenderOptions& options) {
    const DeviceInfo& info = context.info();
    DeviceMemory m;
    m.device = info.name;
    m.limits.bindingRange = context.limits().maxStorageBufferRange;
    m.limits.bufferBytes = info.maxBufferBytes;
    m.limits.chunkBytes = options.testRecordBufferBytes != 0 ? std::min(options.testRecordBufferBytes, info.maxBufferBytes)
                                                              : info.maxBufferBytes;
    m.limits.deviceAddresses = info.deviceAddresses;
    const VkPhysicalDeviceMemoryProperties& memory = context.memory();
    for (std::uint32_t i = 0; i < memory.memoryHeapCount; ++i) m.heapBytes.push_back(memory.memoryHeaps[i].size);
    for (VkDeviceSize available : context.heapsAvailable()) {
        m.heapAvailable.push_back(options.testHeapBytes != 0 ? std::min<std::uint64_t>(available, options.testHeapBytes)
                                                             : available);
    }
    m.budget = info.memoryBudget;
    for (MemoryUse use : {MemoryUse::DeviceLocal, MemoryUse::Upload, MemoryUse::Readback}) {
        const VkBufferUsageFlags usage = use == MemoryUse::DeviceLocal ? kStorageUsage
                                         : use == MemoryUse::Upload    ? kUploadUsage
                                                                       : kReadbackUsage;
        m.heapOf[std::size_t(use)] = memory.memoryTypes[memoryTypeFor(context, usage, use)].heapIndex;
    }
    return m;
}

void checkFootprint(const FrameFootprint& footprint, const DeviceMemory& memory, const std::string& scene) {
    const BufferLimits& limits = memory.limits;
    for (const BufferNeed& b : footprint.buffers) {
        if (b.bound && b.bytes > limits.bindingRange) {
            throw UnsupportedError(
                "scene of " + scene + ": the " + b.name + " buffer needs " + needName(b) + ", beyond " +
                memory.device + "'s maxStorageBufferRange of " + formatBytes(limits.bindingRange) +
                (b.chunkable && !limits.deviceAddresses ? ", and the device lacks bufferDeviceAddress to split them" : "") +
                "; use --backend cpu");
        }
        if (!b.chunked && b.bytes > limits.bufferBytes) {
            throw UnsupportedError("scene of " + scene + ": the " + b.name + " buffer needs " + needName(b) +
                                   ", beyond " + memory.device + "'s largest buffer of " +
                                   formatBytes(limits.bufferBytes) + "; use --backend cpu");
        }
    }
    for (std::size_t heap = 0; heap < memory.heapAvailable.size(); ++heap) {
        std::vector<const BufferNeed*> buffers;
        std::uint64_t total = 0;
        bool atLeast = false;
        for (const BufferNeed& b : footprint.buffers) {
            if (memory.heapOf[std::size_t(b.use)] != heap) continue;
            buffers.push_back(&b);
            total += b.bytes;
            atLeast = atLeast || b.atLeast;
        }
        if (total <= memory.heapAvailable[heap]) continue;
        throw UnsupportedError("scene of " + scene + " needs " + (atLeast ? "at least " : "") + formatBytes(total) +
                               " of memory heap " + std::to_string(heap) + " (" + largestOf(buffers) + "), but " +
                               memory.device + "'s heap " + std::to_string(heap) + " has " +
                               formatBytes(memory.heapAvailable[heap]) +
                               (memory.heapAvailable[heap] != memory.heapBytes[heap]
                                    ? (memory.budget ? " left" : "") + std::string(" of its ") +
                                          formatBytes(memory.heapBytes[heap])
                                    : "") +
                               "; use --backend cpu or a smaller scene");
    }
}

}  // namespace eclair
