// render_parity_test.cpp — the Vulkan backend (float32) against the CPU reference (double) on one
// scene per lecture concept, compared as linear float images (scene/image_compare.h): no NaN/Inf,
// <= 0.1 % of pixels off by more than 1/255 and <= 0.02 % by more than 32/255 (silhouette and
// TIR-contour path flips).
#include <filesystem>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "scene/image_compare.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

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

TEST(RenderParity, SphereBvhMatchesBruteForceOnAFieldOfRandomSpheres) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    // The GPU walks the sphere BVH; the CPU reference tests every sphere.
    const unsigned seed = 4242;
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-8.0, 8.0), z(0.0, 24.0), r(0.1, 0.6), unit(0.0, 1.0);
    Scene scene = test::sceneFromJson(R"({
      "camera": {"from": [0, 4, -9], "at": [0, 0, 8], "fov": 50},
      "image": {"width": 160, "height": 120},
      "ambient": [0.2, 0.2, 0.2], "background": [0.1, 0.1, 0.2],
      "render": {"max_depth": 4},
      "materials": {"matte": {"diffuse": [0.8, 0.5, 0.3]}, "mirror": {"kr": 0.8, "ks": 0.5, "n": 80},
                    "glass": {"kt": 0.8, "kr": 0.1, "ior": 1.5, "kd": 0.1}, "floor": {"ks": 0}},
      "lights": [{"type": "point", "position": [-6, 10, -4], "intensity": [0.8, 0.8, 0.8]},
                 {"type": "point", "position": [6, 8, 4], "intensity": [0.4, 0.4, 0.4]}],
      "objects": [{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "floor"}]})");
    for (int i = 0; i < 400; ++i) {
        double radius = r(rng);
        double u = unit(rng);
        scene.spheres.push_back({{x(rng), radius - 1.0 + 2.0 * unit(rng), z(rng)}, radius,
                                 static_cast<std::uint32_t>(u < 0.6 ? 0 : u < 0.8 ? 1 : 2)});
    }
    RenderResult gpu = test::renderWith(Backend::Vulkan, scene);
    RenderResult cpu = test::renderWith(Backend::Cpu, scene);
    ImageComparison c = compareImages(gpu.image, cpu.image);
    std::cout << "[ parity   ] 400 random spheres: " << c.summary() << "\n";
    EXPECT_TRUE(c.passes({})) << c.summary();
    EXPECT_EQ(gpu.rays.camera, cpu.rays.camera);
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
