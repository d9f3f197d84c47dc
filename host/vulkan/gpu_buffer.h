// gpu_buffer.h — a VkBuffer with its own memory. Device-local buffers are filled and read
// through host-visible staging buffers by copy commands, which is right on discrete GPUs and
// costs one memcpy on lavapipe, where all memory is host-visible.
#pragma once

#include <cstddef>

#include "vulkan/vulkan_context.h"
#include "vulkan/vulkan_handles.h"

namespace eclair {

enum class MemoryUse {
    DeviceLocal,  // fastest for the shader; not necessarily mappable
    Upload,       // host-visible and coherent: staging for uploads
    Readback,     // host-visible, cached where possible: staging for readback
};

class GpuBuffer {
public:
    GpuBuffer() = default;
    // With VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT in `usage`, the memory is allocated for
    // device addresses too (the device must have bufferDeviceAddress enabled).
    GpuBuffer(const VulkanContext& context, VkDeviceSize size, VkBufferUsageFlags usage,
              MemoryUse use);

    VkBuffer handle() const { return buffer_.get(); }
    VkDeviceSize size() const { return size_; }
    // The buffer's device address (a buffer made with VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT).
    VkDeviceAddress deviceAddress() const;

    // Host access (Upload / Readback buffers only). read() invalidates non-coherent memory first.
    void write(const void* data, std::size_t bytes, std::size_t offset = 0);
    void read(void* data, std::size_t bytes, std::size_t offset = 0) const;

private:
    VkDevice device_ = VK_NULL_HANDLE;
    BufferHandle buffer_;
    MemoryHandle memory_;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = false;
};

// Index of a memory type allowed by `typeBits` that has all `required` flags, preferring one
// that also has `preferred`; throws UnsupportedError when there is none.
std::uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& memory,
                               std::uint32_t typeBits, VkMemoryPropertyFlags required,
                               VkMemoryPropertyFlags preferred);

// The memory type GpuBuffer allocates a buffer of `usage` for `use` from, without allocating:
// a 16-byte buffer of that usage tells which types it accepts (the same for every size).
std::uint32_t memoryTypeFor(const VulkanContext& context, VkBufferUsageFlags usage, MemoryUse use);

}  // namespace eclair
