// vulkan_check.h — every Vulkan call is checked; a failure throws VulkanError naming the call,
// the result and the source location, in release builds too.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "scene/errors.h"

namespace eclair {

struct VulkanError : DeviceError {
    VulkanError(VkResult r, const std::string& what) : DeviceError(what), result(r) {}
    VkResult result;
};

const char* toString(VkResult result);

// Where a checked call is written. (__FILE__ and __LINE__ rather than std::source_location:
// Debian's Clang 14, which builds the sanitized test subset, lacks it.)
struct CallSite {
    const char* file;
    int line;
};
#define ECLAIR_CALL_SITE (::eclair::CallSite{__FILE__, __LINE__})

void checkVulkan(VkResult result, const char* call, CallSite at);

#define VK_CHECK(call) ::eclair::checkVulkan((call), #call, ECLAIR_CALL_SITE)

}  // namespace eclair
