#include "vulkan/gpu_buffer.h"

#include <cstring>
#include <optional>

#include "scene/errors.h"
#include "vulkan/vulkan_check.h"

namespace eclair {

std::uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& memory,
                               std::uint32_t typeBits, VkMemoryPropertyFlags required,
                               VkMemoryPropertyFlags preferred) {
    std::optional<std::uint32_t> fallback;
    for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
        if (!(typeBits & (1u << i))) continue;
        VkMemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
        if ((flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (!fallback) fallback = i;
    }
    if (!fallback) throw UnsupportedError("no Vulkan memory type has the required properties");
    return *fallback;
}

namespace {

BufferHandle createBuffer(VkDevice device, VkDeviceSize size, VkBufferUsageFlags usage) {
    VkBufferCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
        .size = size,
        .usage = usage,
        .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
    };
    return VK_CREATE(BufferHandle, vkCreateBuffer, device, info);
}

// The memory type for `use` among those `buffer` accepts.
std::uint32_t memoryTypeOf(const VulkanContext& context, VkBuffer buffer, MemoryUse use, VkMemoryRequirements& needs) {
    vkGetBufferMemoryRequirements(context.device(), buffer, &needs);
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (use) {
        case MemoryUse::DeviceLocal: required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
        case MemoryUse::Upload:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            break;
        case MemoryUse::Readback:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            break;
    }
    return chooseMemoryType(context.memory(), needs.memoryTypeBits, required, preferred);
}

}  // namespace

std::uint32_t memoryTypeFor(const VulkanContext& context, VkBufferUsageFlags usage, MemoryUse use) {
    const BufferHandle probe = createBuffer(context.device(), 16, usage);
    VkMemoryRequirements needs{};
    return memoryTypeOf(context, probe.get(), use, needs);
}

GpuBuffer::GpuBuffer(const VulkanContext& context, VkDeviceSize size, VkBufferUsageFlags usage,
                     MemoryUse use)
    : device_(context.device()), size_(size) {
    buffer_ = createBuffer(device_, size, usage);
    VkMemoryRequirements needs{};
    const std::uint32_t type = memoryTypeOf(context, buffer_.get(), use, needs);
    coherent_ = context.memory().memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

    VkMemoryAllocateFlagsInfo addressed{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO,
                                        .flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT};
    VkMemoryAllocateInfo alloc{
        .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
        .pNext = (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) ? &addressed : nullptr,
        .allocationSize = needs.size,
        .memoryTypeIndex = type,
    };
    memory_ = VK_CREATE(MemoryHandle, vkAllocateMemory, device_, alloc);
    VK_CHECK(vkBindBufferMemory(device_, buffer_.get(), memory_.get(), 0));
    if (use != MemoryUse::DeviceLocal) {
        VK_CHECK(vkMapMemory(device_, memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_));
    }
}

VkDeviceAddress GpuBuffer::deviceAddress() const {
    VkBufferDeviceAddressInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO, .buffer = buffer_.get()};
    return vkGetBufferDeviceAddress(device_, &info);
}

void GpuBuffer::write(const void* data, std::size_t bytes, std::size_t offset) {
    ensure(mapped_ != nullptr, "GpuBuffer::write on a buffer that is not host-visible");
    ensure(offset + bytes <= size_, "GpuBuffer::write past the end");
    std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
}

void GpuBuffer::read(void* data, std::size_t bytes, std::size_t offset) const {
    ensure(mapped_ != nullptr, "GpuBuffer::read on a buffer that is not host-visible");
    ensure(offset + bytes <= size_, "GpuBuffer::read past the end");
    if (!coherent_) {
        VkMappedMemoryRange range{
            .sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE,
            .memory = memory_.get(),
            .offset = 0,
            .size = VK_WHOLE_SIZE,
        };
        VK_CHECK(vkInvalidateMappedMemoryRanges(device_, 1, &range));
    }
    std::memcpy(data, static_cast<const char*>(mapped_) + offset, bytes);
}

}  // namespace eclair
