#include "vulkan/vulkan_check.h"

#include <filesystem>

namespace eclair {

const char* toString(VkResult result) {
    switch (result) {
#define ECLAIR_RESULT(name) case name: return #name;
        ECLAIR_RESULT(VK_SUCCESS)
        ECLAIR_RESULT(VK_NOT_READY)
        ECLAIR_RESULT(VK_TIMEOUT)
        ECLAIR_RESULT(VK_EVENT_SET)
        ECLAIR_RESULT(VK_EVENT_RESET)
        ECLAIR_RESULT(VK_INCOMPLETE)
        ECLAIR_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        ECLAIR_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        ECLAIR_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        ECLAIR_RESULT(VK_ERROR_DEVICE_LOST)
        ECLAIR_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        ECLAIR_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        ECLAIR_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        ECLAIR_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        ECLAIR_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        ECLAIR_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        ECLAIR_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        ECLAIR_RESULT(VK_ERROR_FRAGMENTED_POOL)
        ECLAIR_RESULT(VK_ERROR_UNKNOWN)
        ECLAIR_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        ECLAIR_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        ECLAIR_RESULT(VK_ERROR_FRAGMENTATION)
        ECLAIR_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        ECLAIR_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
#undef ECLAIR_RESULT
        default: return "unknown VkResult";
    }
}

void checkVulkan(VkResult result, const char* call, CallSite at) {
    if (result == VK_SUCCESS) return;
    std::string where = std::filesystem::path(at.file).filename().string() + ":" + std::to_string(at.line);
    std::string what = std::string(call) + " failed with " + toString(result) + " (" +
                       std::to_string(static_cast<int>(result)) + ") at " + where;
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER) {
        what += ": no Vulkan driver found (install mesa-vulkan-drivers for lavapipe, or render with --backend cpu)";
    }
    throw VulkanError(result, what);
}

}  // namespace eclair
