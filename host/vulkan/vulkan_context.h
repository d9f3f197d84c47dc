// vulkan_context.h — a headless compute-only Vulkan instance and device.
//
// Device choice: "" or "auto" takes the first discrete GPU, else integrated, else virtual, else
// any other, the CPU (lavapipe) last; a number is an index into listDevices() (0-based); anything
// else is a case-insensitive substring of the device name. An impossible request throws
// UnsupportedError listing the devices; there is no silent fallback.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace eclair {

struct DeviceInfo {
    std::uint32_t index = 0;  // position in our enumeration order
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    std::uint32_t apiVersion = 0;
    std::string driver;       // driver name and info (Vulkan 1.2 driver properties)
    std::array<std::uint8_t, VK_UUID_SIZE> uuid{};
    bool compute = false;     // has a queue family with compute
    bool subgroupAdd = false; // subgroupAdd and subgroupElect in compute shaders (Vulkan 1.1)
    bool subgroupVote = false;  // subgroupAny and subgroupBallot in compute shaders (packet traversal)
    bool subgroupShuffle = false;  // subgroupShuffle in compute shaders (adaptive refinement's sample lanes)
    std::uint32_t subgroupSize = 1;  // VkPhysicalDeviceSubgroupProperties::subgroupSize (Vulkan 1.1)
    std::uint32_t minSubgroupSize = 1;  // the fewest lanes a kernel's subgroups may have (Vulkan 1.3), else subgroupSize
    bool deviceAddresses = false;  // bufferDeviceAddress (Vulkan 1.2): records split into chunks
    bool memoryBudget = false;     // VK_EXT_memory_budget: what each heap has left, not just its size
    VkDeviceSize maxAllocationBytes = 0;  // maxMemoryAllocationSize (Vulkan 1.1)
    VkDeviceSize maxBufferBytes = 0;      // the lesser of maxBufferSize (Vulkan 1.3) and maxAllocationBytes
    std::optional<unsigned> workerThreads;  // lavapipe: the threads it runs compute on (lavapipe_threads.h)

    std::string typeName() const;
    std::string uuidString() const;
    std::string apiVersionString() const;
};

struct ContextOptions {
    std::string device;       // "", "auto", an index or a name substring
    bool validation = false;  // enable VK_LAYER_KHRONOS_validation and record its messages
};

// Index into `devices` per the rules above; throws UnsupportedError with one reason per device.
std::size_t chooseDevice(const std::vector<DeviceInfo>& devices, const std::string& request);

class VulkanContext {
public:
    explicit VulkanContext(const ContextOptions& options = {});
    ~VulkanContext();
    VulkanContext(const VulkanContext&) = delete;
    VulkanContext& operator=(const VulkanContext&) = delete;

    // Every physical device the loader reports, without creating a logical device.
    static std::vector<DeviceInfo> listDevices();

    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    const DeviceInfo& info() const { return info_; }
    const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memory() const { return memory_; }
    // Bytes each memory heap can still give this process: VK_EXT_memory_budget's budget less its
    // usage where the device has the extension, else the heap's size.
    std::vector<VkDeviceSize> heapsAvailable() const;

    // Validation-layer warnings and errors since the last call (empty without validation).
    std::vector<std::string> takeValidationMessages();
    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
    // Whether validation includes synchronization validation (hazards between dispatches: the
    // missing barriers that lavapipe, which runs dispatches one after another, never shows).
    bool synchronizationValidationEnabled() const { return validationEnabled() && synchronizationValidation_; }

private:
    void release() noexcept;
    static VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(
        VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    bool synchronizationValidation_ = false;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t queueFamily_ = 0;
    DeviceInfo info_;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    std::mutex messagesMutex_;
    std::vector<std::string> messages_;
};

}  // namespace eclair
