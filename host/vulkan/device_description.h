// device_description.h — a Vulkan device in one line, for `eclair devices`, --version and the
// render statistics.
#pragma once

#include <string>

#include "vulkan/vulkan_context.h"

namespace eclair {

// "llvmpipe (LLVM 15.0.6, 256 bits): type CPU, Vulkan 1.3.230, driver llvmpipe Mesa 22.3.6 ..."
std::string describeDevice(const DeviceInfo& device);

// "Vulkan device: <the automatic choice, described>", or why there is none ("Vulkan device: none
// (no Vulkan driver found ...)"). Never throws: --version must work without a device.
std::string describeDefaultDevice();

}  // namespace eclair
