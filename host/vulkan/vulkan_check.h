// vulkan_check.h — every Vulkan call is checked; a failure throws VulkanError naming the call,
// the result and the source location, in release builds too.
#pragma once

#include <source_location>
#include <string>

#include <vulkan/vulkan.h>

#include "scene/errors.h"

namespace eclair {

struct VulkanError : DeviceError {
    VulkanError(VkResult r, const std::string& what) : DeviceError(what), result(r) {}
    VkResult result;
};

const char* toString(VkResult result);

void checkVulkan(VkResult result, const char* call,
                 std::source_location at = std::source_location::current());

#define VK_CHECK(call) ::eclair::checkVulkan((call), #call)

}  // namespace eclair
