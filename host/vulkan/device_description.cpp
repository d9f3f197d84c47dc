#include "vulkan/device_description.h"

#include <exception>

namespace eclair {

std::string describeDevice(const DeviceInfo& d) {
    return d.name + ": type " + d.typeName() + ", Vulkan " + d.apiVersionString() + ", driver " + d.driver;
}

std::string describeDefaultDevice() {
    try {
        const std::vector<DeviceInfo> devices = VulkanContext::listDevices();
        return "Vulkan device: " + describeDevice(devices[chooseDevice(devices, "")]);
    } catch (const std::exception& e) {
        return std::string("Vulkan device: none (") + e.what() + ")";
    }
}

}  // namespace eclair
