#include "vulkan/vulkan_context.h"

#include <algorithm>
#include <optional>
#include <utility>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "scene/errors.h"
#include "vulkan/lavapipe_threads.h"
#include "vulkan/vulkan_check.h"

namespace eclair {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// An instance for enumeration and compute; no surface extensions (headless).
VkInstance createInstance(const std::vector<const char*>& layers,
                          const std::vector<const char*>& extensions,
                          const void* next) {
    chooseLavapipeThreads();  // before llvmpipe reads LP_NUM_THREADS (lavapipe_threads.h)
    VkApplicationInfo app{
        .sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
        .pApplicationName = "eclair",
        .applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
        .pEngineName = "eclair",
        .engineVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
        .apiVersion = VK_API_VERSION_1_2,
    };
    VkInstanceCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
        .pNext = next,
        .pApplicationInfo = &app,
        .enabledLayerCount = static_cast<std::uint32_t>(layers.size()),
        .ppEnabledLayerNames = layers.data(),
        .enabledExtensionCount = static_cast<std::uint32_t>(extensions.size()),
        .ppEnabledExtensionNames = extensions.data(),
    };
    VkInstance instance = VK_NULL_HANDLE;
    VK_CHECK(vkCreateInstance(&info, nullptr, &instance));
    return instance;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    std::uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VkResult r = vkEnumeratePhysicalDevices(instance, &count, devices.data());
    if (r != VK_INCOMPLETE) VK_CHECK(r);
    devices.resize(count);
    return devices;
}

std::optional<std::uint32_t> computeFamily(VkPhysicalDevice device) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (std::uint32_t i = 0; i < count; ++i) {
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return i;
    }
    return std::nullopt;
}

// Whether `name` is among the extensions that `enumerate` (a vkEnumerate*ExtensionProperties
// call, named `call` in errors, taking the count and the array) lists. A list that grew between
// the two calls (VK_INCOMPLETE) is searched as far as it was written.
template <typename Enumerate>
bool listsExtension(Enumerate enumerate, const char* call, const char* name) {
    std::uint32_t count = 0;
    checkVulkan(enumerate(&count, nullptr), call, ECLAIR_CALL_SITE);
    std::vector<VkExtensionProperties> extensions(count);
    const VkResult r = enumerate(&count, extensions.data());
    if (r != VK_INCOMPLETE) checkVulkan(r, call, ECLAIR_CALL_SITE);
    return std::any_of(extensions.begin(), extensions.begin() + count,
                       [&](const VkExtensionProperties& e) { return std::string(e.extensionName) == name; });
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
    return listsExtension([&](std::uint32_t* count, VkExtensionProperties* properties) {
        return vkEnumerateDeviceExtensionProperties(device, nullptr, count, properties);
    }, "vkEnumerateDeviceExtensionProperties", name);
}

DeviceInfo describe(VkPhysicalDevice device, std::uint32_t index) {
    VkPhysicalDeviceSubgroupSizeControlProperties sizeControl{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_SIZE_CONTROL_PROPERTIES};
    VkPhysicalDeviceMaintenance4Properties maintenance4{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES, .pNext = &sizeControl};
    VkPhysicalDeviceMaintenance3Properties maintenance3{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceSubgroupProperties subgroup{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES,
                                                .pNext = &maintenance3};
    VkPhysicalDeviceIDProperties id{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ID_PROPERTIES,
                                    .pNext = &subgroup};
    VkPhysicalDeviceDriverProperties driver{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES, .pNext = &id};
    VkPhysicalDeviceProperties basic{};
    vkGetPhysicalDeviceProperties(device, &basic);
    DeviceInfo info;
    info.index = index;
    info.name = basic.deviceName;
    info.type = basic.deviceType;
    info.apiVersion = basic.apiVersion;
    info.maxAllocationBytes = basic.limits.maxStorageBufferRange;
    info.maxBufferBytes = basic.limits.maxStorageBufferRange;
    if (basic.apiVersion >= VK_API_VERSION_1_2) {
        if (basic.apiVersion >= VK_API_VERSION_1_3) maintenance3.pNext = &maintenance4;
        VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                          .pNext = &driver};
        vkGetPhysicalDeviceProperties2(device, &props);
        info.maxAllocationBytes = maintenance3.maxMemoryAllocationSize;
        info.maxBufferBytes = basic.apiVersion >= VK_API_VERSION_1_3
                                  ? std::min(maintenance4.maxBufferSize, info.maxAllocationBytes)
                                  : info.maxAllocationBytes;
        VkPhysicalDeviceBufferDeviceAddressFeatures addresses{
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_BUFFER_DEVICE_ADDRESS_FEATURES};
        VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &addresses};
        vkGetPhysicalDeviceFeatures2(device, &features);
        info.deviceAddresses = addresses.bufferDeviceAddress == VK_TRUE;
        info.memoryBudget = hasDeviceExtension(device, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);
        info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
        if (driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE) {
            info.workerThreads = lavapipeThreads(std::getenv("LP_NUM_THREADS"))
                                     .value_or(lavapipeDefaultThreads(std::thread::hardware_concurrency()));
        }
        std::copy(std::begin(id.deviceUUID), std::end(id.deviceUUID), info.uuid.begin());
        const VkSubgroupFeatureFlags needed = VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
        info.subgroupAdd = (subgroup.supportedOperations & needed) == needed &&
                           (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0;
        const VkSubgroupFeatureFlags vote = VK_SUBGROUP_FEATURE_VOTE_BIT | VK_SUBGROUP_FEATURE_BALLOT_BIT;
        info.subgroupVote = (subgroup.supportedOperations & vote) == vote &&
                            (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0;
        info.subgroupShuffle = (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_SHUFFLE_BIT) != 0 &&
                               (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0;
        info.subgroupSize = std::max(1u, subgroup.subgroupSize);
        // A driver may compile a kernel for fewer lanes than subgroupSize (Vulkan 1.3: the least it uses).
        info.minSubgroupSize = basic.apiVersion >= VK_API_VERSION_1_3 && sizeControl.minSubgroupSize > 0
                                   ? std::min(info.subgroupSize, sizeControl.minSubgroupSize)
                                   : info.subgroupSize;
    } else {
        info.driver = "driver version " + std::to_string(basic.driverVersion);
    }
    info.compute = computeFamily(device).has_value();
    return info;
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 4;
        default: return 3;
    }
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string deviceList(const std::vector<DeviceInfo>& devices) {
    std::string out;
    for (const DeviceInfo& d : devices) {
        out += "\n  " + std::to_string(d.index) + ": " + d.name + " (" + d.typeName() +
               (d.compute ? "" : ", no compute queue") + ")";
    }
    return out.empty() ? " (none)" : out;
}

bool hasLayer(const char* name) {
    std::uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    VkResult r = vkEnumerateInstanceLayerProperties(&count, layers.data());
    if (r != VK_INCOMPLETE) VK_CHECK(r);
    return std::any_of(layers.begin(), layers.begin() + count,
                       [&](const VkLayerProperties& l) { return std::string(l.layerName) == name; });
}

// Whether the instance layer `layer` provides the instance extension `extension`.
bool layerHasExtension(const char* layer, const char* extension) {
    return listsExtension([&](std::uint32_t* count, VkExtensionProperties* properties) {
        return vkEnumerateInstanceExtensionProperties(layer, count, properties);
    }, "vkEnumerateInstanceExtensionProperties", extension);
}

}  // namespace

std::string DeviceInfo::typeName() const {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
        default: return "other";
    }
}

std::string DeviceInfo::uuidString() const {
    std::string out;
    char buffer[3];
    for (std::size_t i = 0; i < uuid.size(); ++i) {
        if (i == 4 || i == 6 || i == 8 || i == 10) out += '-';
        std::snprintf(buffer, sizeof buffer, "%02x", uuid[i]);
        out += buffer;
    }
    return out;
}

std::string DeviceInfo::apiVersionString() const {
    return std::to_string(VK_API_VERSION_MAJOR(apiVersion)) + "." +
           std::to_string(VK_API_VERSION_MINOR(apiVersion)) + "." +
           std::to_string(VK_API_VERSION_PATCH(apiVersion));
}

std::size_t chooseDevice(const std::vector<DeviceInfo>& devices, const std::string& request) {
    if (devices.empty()) throw UnsupportedError("no Vulkan device found (is a Vulkan driver installed?)");
    if (request.empty() || request == "auto") {
        std::optional<std::size_t> best;
        for (std::size_t i = 0; i < devices.size(); ++i) {
            if (!devices[i].compute) continue;
            if (!best || typeRank(devices[i].type) < typeRank(devices[*best].type)) best = i;
        }
        if (!best) throw UnsupportedError("no Vulkan device has a compute queue:" + deviceList(devices));
        return *best;
    }
    if (std::all_of(request.begin(), request.end(), [](unsigned char c) { return std::isdigit(c); })) {
        std::size_t index = request.size() > 6 ? devices.size() : std::stoul(request);
        if (index >= devices.size()) {
            throw UnsupportedError("device index " + request + " is out of range; devices:" +
                                   deviceList(devices));
        }
        if (!devices[index].compute) {
            throw UnsupportedError("device " + request + " (" + devices[index].name +
                                   ") has no compute queue");
        }
        return index;
    }
    for (std::size_t i = 0; i < devices.size(); ++i) {
        if (lower(devices[i].name).find(lower(request)) != std::string::npos) {
            if (!devices[i].compute) {
                throw UnsupportedError("device \"" + devices[i].name + "\" has no compute queue");
            }
            return i;
        }
    }
    throw UnsupportedError("no Vulkan device matches \"" + request + "\"; devices:" +
                           deviceList(devices));
}

std::vector<DeviceInfo> VulkanContext::listDevices() {
    VkInstance instance = createInstance({}, {}, nullptr);
    std::vector<DeviceInfo> out;
    try {
        auto devices = physicalDevices(instance);
        for (std::uint32_t i = 0; i < devices.size(); ++i) out.push_back(describe(devices[i], i));
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return out;
}

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanContext::onValidationMessage(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<VulkanContext*>(user);
    std::string level = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
    std::lock_guard lock(self->messagesMutex_);
    self->messages_.push_back("validation " + level + ": " + (data->pMessage ? data->pMessage : ""));
    return VK_FALSE;
}

VulkanContext::VulkanContext(const ContextOptions& options) {
    std::vector<const char*> layers, extensions;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = &VulkanContext::onValidationMessage,
        .pUserData = this,
    };
    if (options.validation) {
        if (!hasLayer(kValidationLayer)) {
            throw UnsupportedError(std::string("validation requested but ") + kValidationLayer +
                                   " is not installed (Debian: vulkan-validationlayers)");
        }
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    // With validation, synchronization validation too (missing barriers between dispatches are
    // what lavapipe, which runs them one after another, never shows), where the layer offers it.
    const VkValidationFeatureEnableEXT synchronization = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
                                     .pNext = &messengerInfo,
                                     .enabledValidationFeatureCount = 1,
                                     .pEnabledValidationFeatures = &synchronization};
    const bool checkSynchronization = options.validation && layerHasExtension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    if (checkSynchronization) extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    synchronizationValidation_ = checkSynchronization;
    const void* next = checkSynchronization ? static_cast<const void*>(&features)
                       : options.validation ? static_cast<const void*>(&messengerInfo)
                                            : nullptr;
    instance_ = createInstance(layers, extensions, next);
    try {
        if (options.validation) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (!create) throw UnsupportedError("vkCreateDebugUtilsMessengerEXT is not available");
            VK_CHECK(create(instance_, &messengerInfo, nullptr, &messenger_));
        }

        auto devices = physicalDevices(instance_);
        std::vector<DeviceInfo> infos;
        for (std::uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
        std::size_t chosen = chooseDevice(infos, options.device);
        physical_ = devices[chosen];
        info_ = infos[chosen];
        queueFamily_ = *computeFamily(physical_);
        vkGetPhysicalDeviceProperties(physical_, &properties_);
        vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

        float priority = 1.0f;
        VkDeviceQueueCreateInfo queueInfo{
            .sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
            .queueFamilyIndex = queueFamily_,
            .queueCount = 1,
            .pQueuePriorities = &priority,
        };
        // Device addresses, where the device has them, let scenes exceed maxStorageBufferRange.
        VkPhysicalDeviceBufferDeviceAddressFeatures addresses{
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_BUFFER_DEVICE_ADDRESS_FEATURES,
            .bufferDeviceAddress = VK_TRUE};
        std::vector<const char*> deviceExtensions;
        if (info_.memoryBudget) deviceExtensions.push_back(VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);
        VkDeviceCreateInfo deviceInfo{
            .sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
            .pNext = info_.deviceAddresses ? &addresses : nullptr,
            .queueCreateInfoCount = 1,
            .pQueueCreateInfos = &queueInfo,
            .enabledExtensionCount = static_cast<std::uint32_t>(deviceExtensions.size()),
            .ppEnabledExtensionNames = deviceExtensions.data(),
        };
        VK_CHECK(vkCreateDevice(physical_, &deviceInfo, nullptr, &device_));
        vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    } catch (...) {
        release();
        throw;
    }
}

VulkanContext::~VulkanContext() { release(); }

void VulkanContext::release() noexcept {
    if (device_) vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
}

std::vector<VkDeviceSize> VulkanContext::heapsAvailable() const {
    std::vector<VkDeviceSize> available(memory_.memoryHeapCount);
    for (std::uint32_t i = 0; i < memory_.memoryHeapCount; ++i) available[i] = memory_.memoryHeaps[i].size;
    if (!info_.memoryBudget) return available;
    VkPhysicalDeviceMemoryBudgetPropertiesEXT budget{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_BUDGET_PROPERTIES_EXT};
    VkPhysicalDeviceMemoryProperties2 properties{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PROPERTIES_2,
                                                 .pNext = &budget};
    vkGetPhysicalDeviceMemoryProperties2(physical_, &properties);
    for (std::uint32_t i = 0; i < memory_.memoryHeapCount; ++i) {
        available[i] = budget.heapBudget[i] > budget.heapUsage[i] ? budget.heapBudget[i] - budget.heapUsage[i] : 0;
    }
    return available;
}

std::vector<std::string> VulkanContext::takeValidationMessages() {
    std::lock_guard lock(messagesMutex_);
    return std::exchange(messages_, {});
}

}  // namespace eclair
