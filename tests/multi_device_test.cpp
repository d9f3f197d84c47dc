// multi_device_test.cpp — --devices: one VkDevice per listed device (lavapipe listed twice: two
// logical devices on it, a thread each) pulling row bands from a shared queue, the image
// identical to a single-device render; bad lists refused.
#include <cstring>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/multi_device_renderer.h"

namespace eclair {
namespace {

// 150 rows: three bands of kDeviceBandRows, shared between two devices; adaptive (halos). The
// showcase and the thin poles (thin features): the image bit for bit, and the camera rays, dense
// blocks and thin-feature pixels the sums of the three bands' (the dense blocks were once left
// out of the total).
TEST(MultiDevice, TwoLogicalDevicesOnLavapipeRenderTheSingleDeviceImage) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    VulkanContext second(ContextOptions{.device = "llvmpipe", .validation = true});
    for (const char* file : {"scenes/showcase.json", "scenes/aa/thin_poles.json"}) {
        SCOPED_TRACE(file);
        Scene s = loadScene(test::sourcePath(file));
        s.width = 40;
        s.height = 150;
        s.render.aa.mode = AaMode::Adaptive;
        const RenderResult both = renderOnDevices({test::vulkanContext(), &second}, s, {});
        const RenderResult one = GpuRenderer(*test::vulkanContext()).render(s);
        for (VulkanContext* c : {test::vulkanContext(), &second}) {
            for (const std::string& m : c->takeValidationMessages()) ADD_FAILURE() << m;
        }
        ASSERT_EQ(both.image.pixels.size(), one.image.pixels.size());
        EXPECT_EQ(std::memcmp(both.image.pixels.data(), one.image.pixels.data(), one.image.pixels.size() * sizeof(glm::vec3)), 0);
        std::uint64_t camera = 0, dense = 0, thin = 0;  // each band's passes include its halo rows
        for (int k = 1; k <= 3; ++k) {
            const RenderResult band = GpuRenderer(second).render(s, {.window = tilePieceWindow(k, 3, s.width, s.height)});
            camera += band.rays.camera;
            dense += band.adaptiveDenseBlocks;
            thin += band.adaptiveThinFeaturePixels;
        }
        EXPECT_EQ(both.rays.camera, camera);
        EXPECT_EQ(both.adaptiveDenseBlocks, dense);
        EXPECT_EQ(both.adaptiveThinFeaturePixels, thin);
        EXPECT_EQ(both.device, one.device + " + " + second.info().name);
    }
}

class Devices : public test::ScratchFolderTest {};

TEST_F(Devices, DevicesFlagRendersTheSingleDeviceImageAndRefusesBadLists) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const std::string render = "render " + test::sourcePath("scenes/showcase.json") + " --width 48 --height 140 -q";
    ASSERT_EQ(test::run(render + " --device llvmpipe -o " + path("one.pfm")).exitCode, 0);
    const test::RunResult two = test::run(render + " --devices llvmpipe,llvmpipe --validation -o " + path("two.pfm"));
    ASSERT_EQ(two.exitCode, 0) << two.output;
    const Image a = readPfm(path("one.pfm")), b = readPfm(path("two.pfm"));
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec3)), 0);

    const test::RunResult empty = test::run(render + " --devices 0,,1");
    EXPECT_EQ(empty.exitCode, 1);
    EXPECT_NE(empty.output.find("--devices 0,,1: an empty entry"), std::string::npos) << empty.output;
    const test::RunResult cpu = test::run(render + " --backend cpu --devices 0,0");
    EXPECT_EQ(cpu.exitCode, 1);
    EXPECT_NE(cpu.output.find("--devices applies to the Vulkan backend"), std::string::npos) << cpu.output;
    const test::RunResult both = test::run(render + " --device 0 --devices 0,0");
    EXPECT_EQ(both.exitCode, 1);
    EXPECT_NE(both.output.find("give one"), std::string::npos) << both.output;
    const test::RunResult unknown = test::run(render + " --devices llvmpipe,no-such-gpu -o " + path("x.png"));
    EXPECT_EQ(unknown.exitCode, 3);
    EXPECT_NE(unknown.output.find("no-such-gpu"), std::string::npos) << unknown.output;
    EXPECT_FALSE(std::filesystem::exists(path("x.png")));
}

}  // namespace
}  // namespace eclair
