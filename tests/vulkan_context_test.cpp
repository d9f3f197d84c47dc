// vulkan_context_test.cpp — device choice rules (pure) and a real context on lavapipe.
#include <gtest/gtest.h>

#include "scene/errors.h"
#include "test_support.h"
#include "vulkan/vulkan_context.h"

namespace eclair {
namespace {

std::vector<DeviceInfo> fakeDevices() {
    auto device = [](std::uint32_t i, const char* name, VkPhysicalDeviceType type) {
        DeviceInfo d;
        d.index = i;
        d.name = name;
        d.type = type;
        d.compute = true;
        return d;
    };
    return {device(0, "llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU),
            device(1, "Intel(R) UHD Graphics 620", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
            device(2, "NVIDIA GeForce RTX 4070", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)};
}

TEST(DeviceChoice, AutomaticPrefersDiscreteThenIntegratedAndLavapipeLast) {
    auto devices = fakeDevices();
    EXPECT_EQ(chooseDevice(devices, ""), 2u);
    EXPECT_EQ(chooseDevice(devices, "auto"), 2u);
    devices.pop_back();
    EXPECT_EQ(chooseDevice(devices, ""), 1u);
    devices.pop_back();
    EXPECT_EQ(chooseDevice(devices, ""), 0u);
}

TEST(DeviceChoice, IndexAndCaseInsensitiveNameSelect) {
    auto devices = fakeDevices();
    EXPECT_EQ(chooseDevice(devices, "1"), 1u);
    EXPECT_EQ(chooseDevice(devices, "LLVMpipe"), 0u);
    EXPECT_EQ(chooseDevice(devices, "rtx"), 2u);
}

TEST(DeviceChoice, ImpossibleRequestsAreErrorsThatListTheDevices) {
    auto devices = fakeDevices();
    try {
        chooseDevice(devices, "radeon");
        FAIL() << "expected UnsupportedError";
    } catch (const UnsupportedError& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("no Vulkan device matches \"radeon\""), std::string::npos) << what;
        EXPECT_NE(what.find("2: NVIDIA GeForce RTX 4070 (discrete GPU)"), std::string::npos) << what;
    }
    EXPECT_THROW(chooseDevice(devices, "3"), UnsupportedError);
    EXPECT_THROW(chooseDevice({}, ""), UnsupportedError);
    devices[1].compute = false;
    EXPECT_THROW(chooseDevice(devices, "1"), UnsupportedError);
}

TEST(VulkanContext, OpensLavapipeWithValidationAndNoMessages) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    VulkanContext* context = test::vulkanContext();
    EXPECT_TRUE(context->validationEnabled());
    // Synchronization validation is what caught the adaptive refinement reading the pixels'
    // dense flags without a barrier after detection wrote them (SamplingParity's adaptive tests
    // fail with SYNC-HAZARD-READ-AFTER-WRITE on binding 10 when that barrier is taken out).
    EXPECT_TRUE(context->synchronizationValidationEnabled());
    EXPECT_FALSE(context->info().name.empty());
    EXPECT_TRUE(context->takeValidationMessages().empty());
}

TEST(VulkanContext, UnknownDeviceNameIsRefused) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    EXPECT_THROW(VulkanContext({.device = "no-such-gpu-anywhere"}), UnsupportedError);
}

}  // namespace
}  // namespace eclair
