// lavapipe's loop limit with one lane alone: its subgroup's other lanes are past the image, so
// the lanes' own counts are one lane's, and that lane's shadow walks reach loops in branches it
// does not take, which lavapipe runs once fully masked and no lane counts. Before the canary loop
// (instruments.glsl, loopLimiterSpent) such a pixel was cut short below the counted margin and
// written without a word (exit status 0): 12,276 shadow rays and 18 mirror rays of the
// reference's 14,196 and 20, the pixel 4 % too dark (at 30 x 30 samples: 13 mirror rays, 15 %).
#include <string>

#include <gtest/gtest.h>

#include "scene/errors.h"
#include "scene/image_compare.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

// One pixel looking along z at the first of two facing mirror spheres: a chain of 20 mirror
// rays, each hit lit by an n x n area light whose shadow rays pass two small spheres.
Scene mirrorChainUnderAreaLight(int n) {
    const std::string samples = std::to_string(n);
    return test::sceneFromJson(R"({
      "camera": {"from": [0, 0, 0], "at": [0, 0, 1], "fov": 10}, "image": {"width": 1, "height": 1},
      "background": [0.1, 0.1, 0.1], "ambient": [0.1, 0.1, 0.1], "render": {"max_depth": 20},
      "materials": {"mirror": {"ka": 0.1, "kd": 0.3, "kr": 0.9, "diffuse": [0.9, 0.9, 0.9]},
                    "red": {"kd": 0.5, "diffuse": [1, 0.2, 0.2]}},
      "lights": [{"type": "area", "corner": [-1, 3, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2],
                  "samples": [)" + samples + ", " + samples + R"(]}],
      "objects": [{"type": "sphere", "center": [0, 0, 3], "radius": 1, "material": "mirror"},
                  {"type": "sphere", "center": [0, 0, -3], "radius": 1, "material": "mirror"},
                  {"type": "sphere", "center": [1.5, 1.5, 0], "radius": 0.3, "material": "red"},
                  {"type": "sphere", "center": [-1.5, 1.5, 0], "radius": 0.3, "material": "red"}]})");
}

// The same chain between two facing mirror planes, every pixel's tree alike, side x side pixels.
Scene mirrorPlanesUnderAreaLight(int n, int side) {
    const std::string samples = std::to_string(n), pixels = std::to_string(side);
    return test::sceneFromJson(R"({
      "camera": {"from": [0, 0, 0], "at": [0, 0, 1], "fov": 10}, "image": {"width": )" + pixels +
                               R"(, "height": )" + pixels + R"(},
      "background": [0.1, 0.1, 0.1], "ambient": [0.1, 0.1, 0.1], "render": {"max_depth": 20},
      "materials": {"mirror": {"ka": 0.1, "kd": 0.3, "kr": 0.9, "diffuse": [0.9, 0.9, 0.9]},
                    "red": {"kd": 0.5, "diffuse": [1, 0.2, 0.2]}},
      "lights": [{"type": "area", "corner": [-1, 3, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2],
                  "samples": [)" + samples + ", " + samples + R"(]}],
      "objects": [{"type": "plane", "point": [0, 0, 3], "normal": [0, 0, -1], "material": "mirror"},
                  {"type": "plane", "point": [0, 0, -3], "normal": [0, 0, 1], "material": "mirror"},
                  {"type": "sphere", "center": [1.5, 1.5, 0], "radius": 0.3, "material": "red"},
                  {"type": "sphere", "center": [-1.5, 1.5, 0], "radius": 0.3, "material": "red"}]})");
}

bool onCpuDevice() { return test::vulkanContext()->info().type == VK_PHYSICAL_DEVICE_TYPE_CPU; }

TEST(LoopLimit, ALoneLaneCutShortIsRefusedThoughItsOwnCountIsBelowTheMargin) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    if (!onCpuDevice()) GTEST_SKIP() << "not a CPU device";
    try {
        const RenderResult r = GpuRenderer(*test::vulkanContext()).render(mirrorChainUnderAreaLight(26));
        FAIL() << "rendered past the loop limit: " << r.rays.shadow << " shadow and " << r.rays.reflected
               << " mirror rays (the reference traces 14,196 and 20)";
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find("65,535 loop iterations"), std::string::npos) << e.what();
    }
    test::vulkanContext()->takeValidationMessages();
}

TEST(LoopLimit, ALoneLaneJustBelowTheLimitTracesTheReferencesRays) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    if (!onCpuDevice()) GTEST_SKIP() << "not a CPU device";
    // 24 x 24 samples: every ray of the tree traced, as the reference traces them (the canary
    // refuses only what was cut).
    const Scene s = mirrorChainUnderAreaLight(24);
    const RenderResult gpu = test::renderWith(Backend::Vulkan, s), cpu = test::renderWith(Backend::Cpu, s);
    EXPECT_EQ(gpu.rays.shadow, cpu.rays.shadow);
    EXPECT_EQ(gpu.rays.reflected, cpu.rays.reflected);
    EXPECT_EQ(cpu.rays.reflected, 20u);
    const ImageComparison c = compareImages(gpu.image, cpu.image);
    EXPECT_TRUE(c.passes({})) << c.summary();
    for (const std::string& m : test::vulkanContext()->takeValidationMessages()) ADD_FAILURE() << m;
}

TEST(LoopLimit, EachSubgroupHasALimitOfItsOwnNotTheWholeWorkgroup) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    if (!onCpuDevice()) GTEST_SKIP() << "not a CPU device";
    // One pixel alone at 24 x 24 light samples is refused (12,096 shadow rays); this 8 x 8 image,
    // one workgroup, traces 79,762 at 8 x 8, eight subgroups of lanes in lock step: were the
    // limit the workgroup's, the canary would refuse it.
    const RenderResult alone = test::renderWith(Backend::Cpu, mirrorPlanesUnderAreaLight(24, 1));
    EXPECT_THROW(GpuRenderer(*test::vulkanContext()).render(mirrorPlanesUnderAreaLight(24, 1)), UnsupportedError);
    const Scene s = mirrorPlanesUnderAreaLight(8, 8);
    const RenderResult gpu = test::renderWith(Backend::Vulkan, s), cpu = test::renderWith(Backend::Cpu, s);
    EXPECT_GT(cpu.rays.shadow, 6 * alone.rays.shadow);
    EXPECT_EQ(gpu.rays.shadow, cpu.rays.shadow);
    EXPECT_EQ(gpu.rays.reflected, cpu.rays.reflected);
    for (const std::string& m : test::vulkanContext()->takeValidationMessages()) ADD_FAILURE() << m;
}

}  // namespace
}  // namespace eclair
