// render_parity_test.cpp — the Vulkan backend (float32) against the CPU reference (double) on one
// scene per lecture concept, compared as linear float images with the tolerance of
// robustness-catalogue §P2: no NaN/Inf, <= 0.1 % of pixels off by more than 1/255 and <= 0.02 %
// by more than 32/255 (silhouette and TIR-contour path flips).
#include <filesystem>

#include <gtest/gtest.h>

#include "gpu_renderer.h"
#include "image_compare.h"
#include "scene_loader.h"
#include "test_support.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> featureScenes() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(test::sourcePath("scenes/features"))) {
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

class RenderParity : public ::testing::TestWithParam<std::string> {};

TEST_P(RenderParity, VulkanMatchesTheCpuReference) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = loadScene(test::sourcePath("scenes/features/" + GetParam() + ".json"));
    RenderResult gpu = test::renderWith(Backend::Vulkan, scene);
    RenderResult cpu = test::renderWith(Backend::Cpu, scene);
    ImageComparison c = compareImages(gpu.image, cpu.image);
    std::cout << "[ parity   ] " << GetParam() << ": " << c.summary() << "\n";
    EXPECT_EQ(c.nonFinite, 0);
    EXPECT_LE(c.fractionOver1(), ImageTolerance{}.maxFractionOver1) << c.summary();
    EXPECT_LE(c.fractionOver32(), ImageTolerance{}.maxFractionOver32) << c.summary();
    // The ray trees agree too: the same rays by kind, up to the few paths that flip.
    EXPECT_EQ(gpu.rays.camera, cpu.rays.camera);
    auto near = [](std::uint64_t a, std::uint64_t b) {
        return double(a > b ? a - b : b - a) <= 0.002 * double(std::max(a, b)) + 2.0;
    };
    EXPECT_TRUE(near(gpu.rays.shadow, cpu.rays.shadow)) << gpu.rays.shadow << " vs " << cpu.rays.shadow;
    EXPECT_TRUE(near(gpu.rays.reflected, cpu.rays.reflected)) << gpu.rays.reflected << " vs " << cpu.rays.reflected;
    EXPECT_TRUE(near(gpu.rays.refracted, cpu.rays.refracted)) << gpu.rays.refracted << " vs " << cpu.rays.refracted;
}

INSTANTIATE_TEST_SUITE_P(FeatureScenes, RenderParity, ::testing::ValuesIn(featureScenes()),
                         [](const auto& p) { return p.param; });

TEST(RenderParity, ShowcaseMatchesTheCpuReference) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = loadScene(test::sourcePath("scenes/showcase.json"));
    scene.width = 160;
    scene.height = 120;
    ImageComparison c = compareImages(test::renderWith(Backend::Vulkan, scene).image,
                                      test::renderWith(Backend::Cpu, scene).image);
    std::cout << "[ parity   ] showcase: " << c.summary() << "\n";
    EXPECT_TRUE(c.passes({})) << c.summary();
}

TEST(RenderParity, TilingDoesNotChangeTheImage) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = loadScene(test::sourcePath("scenes/showcase.json"));
    scene.width = 70;
    scene.height = 45;
    GpuRenderer renderer(*test::vulkanContext());
    Image whole = renderer.render(scene, {.tileSize = 256}).image;
    Image tiled = renderer.render(scene, {.tileSize = 16}).image;
    EXPECT_EQ(whole.pixels, tiled.pixels);
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

}  // namespace
}  // namespace eclair
