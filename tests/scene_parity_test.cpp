// scene_parity_test.cpp — real scenes on both backends: the shipped NFF, OBJ and mesh scenes in
// scenes/ (required), and every SPD scene and mesh of ../shared/scenes (skipped with a message
// when ../shared is absent; $ECLAIR_SHARED_DIR points elsewhere).
//
// Gates. The strict gate (<= 0.1 % of pixels off by > 1/255, <= 0.02 % by > 32/255) holds for
// every scene at ray-tree depth 1. At the scenes' full depth the sphereflake (balls) and rings
// chain several reflections between small convex mirrors, which amplify the float32 error in
// each normal; there the gate is 1 % / 0.05 %, justified by measurement: moving the camera of
// the double-precision reference by one float ulp already changes 0.28 % of balls-sf4's pixels
// by > 1/255 (docs/scene-format.md, "GPU/CPU agreement on real scenes").
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "scene/image_compare.h"
#include "test_support.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

fs::path sharedScenes() {
    if (const char* dir = std::getenv("ECLAIR_SHARED_DIR")) return fs::path(dir);
    return fs::path(test::sourcePath("")) / ".." / "shared" / "scenes";
}

std::vector<std::string> filesIn(const fs::path& dir, const std::string& ext) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.path().extension() == ext) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string testName(const std::string& path) {
    std::string name = fs::path(path).stem().string();
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

struct Gate {
    double over1, over32;
};
constexpr Gate kStrict{0.001, 0.0002};
constexpr Gate kDeepReflections{0.01, 0.0005};

ImageComparison compareBackends(Scene scene, int width, int height) {
    scene.width = width;
    scene.height = height;
    RenderResult gpu = test::renderWith(Backend::Vulkan, scene);
    RenderResult cpu = test::renderWith(Backend::Cpu, scene);
    EXPECT_EQ(gpu.rays.camera, cpu.rays.camera);
    return compareImages(gpu.image, cpu.image);
}

void expectParity(const std::string& path, const Scene& scene, int width, int height, const Gate& gate,
                  const char* label) {
    ImageComparison c = compareBackends(scene, width, height);
    std::cout << "[ parity   ] " << fs::path(path).filename().string() << " " << label << " " << width << "x"
              << height << ": " << c.summary() << "\n";
    EXPECT_EQ(c.nonFinite, 0);
    EXPECT_LE(c.fractionOver1(), gate.over1) << c.summary();
    EXPECT_LE(c.fractionOver32(), gate.over32) << c.summary();
}

// ---- Shipped scenes (required) -----------------------------------------------------------------

std::vector<std::string> shippedScenes() {
    std::vector<std::string> files = filesIn(test::sourcePath("scenes/spd"), ".nff");
    for (const std::string& f : filesIn(test::sourcePath("scenes/meshes"), ".obj")) files.push_back(f);
    files.push_back(test::sourcePath("scenes/meshes.json"));
    return files;
}

class ShippedSceneParity : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedSceneParity, VulkanMatchesTheCpuReference) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = loadScene(GetParam());
    expectParity(GetParam(), scene, 128, 96, kStrict, "full depth");
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedSceneParity, ::testing::ValuesIn(shippedScenes()),
                         [](const auto& p) { return testName(p.param); });

// ---- ../shared scenes (skipped when absent) ----------------------------------------------------

std::vector<std::string> sharedSceneFiles() {
    std::vector<std::string> files = filesIn(sharedScenes() / "spd", ".nff");
    for (const std::string& f : filesIn(sharedScenes() / "meshes", ".obj")) files.push_back(f);
    if (files.empty()) files.push_back("absent");  // one test that reports the skip
    return files;
}

class SharedSceneParity : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedSceneParity, VulkanMatchesTheCpuReference) {
    if (GetParam() == "absent") GTEST_SKIP() << "no shared scenes at " << sharedScenes() << " (set ECLAIR_SHARED_DIR)";
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = loadScene(GetParam());
    const bool mesh = fs::path(GetParam()).extension() == ".obj";
    const int width = mesh ? 160 : 128, height = mesh ? 120 : 128;
    Scene shallow = scene;
    shallow.render.maxDepth = std::min(scene.render.maxDepth, 1);
    expectParity(GetParam(), shallow, width, height, kStrict, "depth 1");
    expectParity(GetParam(), scene, width, height, kDeepReflections, "full depth");
}

INSTANTIATE_TEST_SUITE_P(Scenes, SharedSceneParity, ::testing::ValuesIn(sharedSceneFiles()),
                         [](const auto& p) { return testName(p.param); });

}  // namespace
}  // namespace eclair
