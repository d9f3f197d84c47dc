// render_parity_test.cpp — the Vulkan backend (float32) against the CPU reference (double) on one
// scene per lecture concept, compared as linear float images (scene/image_compare.h): no NaN/Inf,
// <= 0.1 % of pixels off by more than 1/255 and <= 0.02 % by more than 32/255 (silhouette and
// TIR-contour path flips).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

#include <glm/geometric.hpp>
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

// A procedural tree after SPD's tree-sf11: a trunk that forks three ways at every level, each twig
// 0.7 as long and 0.6 as thick as its parent, joints as spheres, twigs down to 1e-5 of the
// camera distance in radius (a telephoto camera 60 away), lit by one point light, depth 0.
void growTwigs(Scene& scene, const Vec3& base, const Vec3& direction, double length, double radius, int levels,
               std::mt19937& rng) {
    const Vec3 tip = base + length * direction;
    scene.cones.push_back({base, radius, tip, 0.6 * radius, 0});
    scene.spheres.push_back({tip, 0.6 * radius, 0});
    if (levels == 0) return;
    std::uniform_real_distribution<double> jitter(-0.25, 0.25);
    const Vec3 side = glm::normalize(glm::cross(direction, std::abs(direction.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 other = glm::cross(direction, side);
    for (int k = 0; k < 3; ++k) {
        const double turn = 2.0943951 * k + jitter(rng);
        const Vec3 out = std::cos(turn) * side + std::sin(turn) * other;
        const Vec3 child = glm::normalize(direction + (0.9 + jitter(rng)) * out);
        growTwigs(scene, tip, child, 0.7 * length, 0.6 * radius, levels - 1, rng);
    }
}

TEST(RenderParity, ThinTwigsOfAProceduralTreeMatchTheCpuReference) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = test::sceneFromJson(R"({
      "camera": {"from": [40, 45, 2], "at": [0, 0, 1.6], "up": [0, 0, 1], "fov": 3.0},
      "image": {"width": 192, "height": 192},
      "ambient": [0.2, 0.2, 0.2], "background": [0.1, 0.2, 0.4],
      "render": {"max_depth": 0},
      "materials": {"bark": {"diffuse": [0.55, 0.4, 0.25], "ks": 0.2, "n": 20}},
      "lights": [{"type": "point", "position": [30, 20, 40], "intensity": [0.9, 0.9, 0.9]}],
      "objects": []})");
    std::mt19937 rng(1111);
    growTwigs(scene, Vec3(0, 0, 0), Vec3(0, 0, 1), 1.0, 0.08, 7, rng);
    RenderResult gpu = test::renderWith(Backend::Vulkan, scene);
    RenderResult cpu = test::renderWith(Backend::Cpu, scene);
    ImageComparison c = compareImages(gpu.image, cpu.image);
    long gpuHits = 0, cpuHits = 0;
    for (std::size_t i = 0; i < gpu.image.pixels.size(); ++i) {
        gpuHits += gpu.image.pixels[i] != glm::vec3(scene.background);
        cpuHits += cpu.image.pixels[i] != glm::vec3(scene.background);
    }
    std::cout << "[ parity   ] tree of " << scene.cones.size() << " twigs: " << c.summary() << "; tree pixels GPU "
              << gpuHits << ", CPU " << cpuHits << "\n";
    EXPECT_EQ(c.nonFinite, 0);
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
