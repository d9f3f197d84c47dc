// stability_test.cpp — the gated metrics of `eclair stability` (docs/stability.md) on both
// backends (far spheres, hit distances, acne far from the origin, watertight meshes, node tests,
// ray-tree paths, spawn offsets, translation invariance, no NaN/Inf), and that each naive
// alternative fails the gate it should.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "gpu_types.h"
#include "io/scene_loader.h"
#include "lab/stability_spawning.h"
#include "lab/stability_suite.h"
#include "vulkan/gpu_renderer.h"
#include "test_support.h"

namespace eclair {
namespace {

TEST(StabilitySuite, EveryGatePassesOnBothBackends) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    for (const StabilityResult& r : runStabilitySuite(test::vulkanContext())) {
        std::cout << "[ " << r.id << " ] " << r.metric << ": Vulkan " << r.vulkan << ", CPU " << r.cpu << " (gate "
                  << r.gate << ")\n";
        EXPECT_GE(r.vulkan, 0.0) << r.id << " did not run on Vulkan";
        EXPECT_TRUE(r.pass()) << r.id << ": " << r.metric << ": Vulkan " << r.vulkan << ", CPU " << r.cpu;
    }
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

TEST(StabilitySuite, CpuReferenceAloneRunsEveryCase) {
    auto results = runStabilitySuite(nullptr);
    // S1, S2 (8 cases), S3 (4 radii), S17, S9, S4, S7, S13, S6 (occluder, contact shadow), S18
    // (2 offsets), S19 (4 translations), S11, S16 (4 exponents), S12.
    ASSERT_EQ(results.size(), 32u);
    for (const StabilityResult& r : results) {
        EXPECT_LT(r.vulkan, 0.0);
        EXPECT_TRUE(r.pass()) << r.id << ": CPU " << r.cpu;
    }
}

}  // namespace
}  // namespace eclair

namespace eclair {
namespace {

// The gates can fail: each naive alternative trips the metric its robust technique protects.
TEST(StabilitySuite, NaiveAlternativesFailTheGatesTheirTechniquesPass) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::vector<RobustnessRow> rows = measureRobustness(*test::vulkanContext(), {.repeat = 0, .quick = true});
    ASSERT_EQ(rows.size(), 10u);
    auto row = [&](std::uint32_t bits) {
        for (const RobustnessRow& r : rows) {
            if (r.naive == bits) return r;
        }
        return RobustnessRow{};
    };
    for (const RobustnessRow& r : rows) {
        std::cout << "[ naive    ] " << r.variant << ": S1 " << r.farSphere << " %, S2 " << r.sphereDistance << ", S3 "
                  << r.groundHeight << " ulp, S9 " << r.nodeMisses << " %, S8 " << r.bruteForceMismatch << " %, S4 " << r.acne << " %, S6 " << r.leak
                  << " %, S7 " << r.watertight << " %, S14 " << r.agreement << " / " << r.agreementFar << " %, S17 " << r.thinCone
                  << " %, S6 contact " << r.contact << " %, S18 " << r.slab << " %, S19 " << r.translated << " %, S5 " << r.spawnWithin8 << " %, "
                  << r.mraysPerSecond << " Mrays/s\n";
    }
    const RobustnessRow robust = row(0);
    EXPECT_EQ(robust.farSphere + robust.acne + robust.leak + robust.watertight, 0.0);
    EXPECT_GT(row(gpu::kNaiveSphere).farSphere, 1.0) << "the textbook quadratic loses far spheres";
    EXPECT_GT(row(gpu::kNaiveOffset | gpu::kNaiveWorldCoordinates).acne, 1.0) << "a fixed offset gives acne far from the origin";
    EXPECT_EQ(robust.contact + robust.slab, 0.0);
    EXPECT_LE(robust.translated, 0.1);
    EXPECT_GE(robust.spawnWithin8, 50.0);
    EXPECT_GT(row(gpu::kNaiveScaledOffset).leak, 1.0) << "the former scaled offset skips an occluder 64 ulps above";
    EXPECT_GT(row(gpu::kNaiveScaledOffset).slab, 1.0) << "and starts refracted rays beyond a slab 1e-4 thick";
    EXPECT_LT(row(gpu::kNaiveScaledOffset).spawnWithin8, 50.0) << "its offsets are hundreds of ulps";
    EXPECT_GT(row(gpu::kNaiveWorldCoordinates).translated, 0.1) << "float records far from the origin lose the scene";
    EXPECT_GT(row(gpu::kNaiveWorldCoordinates).slab, 1.0) << "a slab 1e-4 thick at 1e4 rounds to nothing in float";
    EXPECT_GT(row(gpu::kNaiveTriangle).watertight, 1.0) << "Moller-Trumbore leaks at shared edges";
    EXPECT_EQ(robust.nodeMisses, 0.0);
    EXPECT_LE(robust.sphereDistance, 1e-6);
    EXPECT_LE(robust.groundHeight, 0.5);
    EXPECT_GT(row(gpu::kNaiveSlab).nodeMisses, 0.5) << "the plain slab test misses flat boxes at their edges";
    EXPECT_EQ(robust.bruteForceMismatch, 0.0);
    EXPECT_GT(row(gpu::kNaiveInverse).bruteForceMismatch, 0.1) << "0 * inf in the slab test loses boxes";
    EXPECT_EQ(robust.thinCone, 0.0);
    EXPECT_GT(row(gpu::kNaiveCone).thinCone, 1.0) << "the cone quadratic about the ray origin loses thin cones";
    EXPECT_GT(row(gpu::kNaiveSphere).sphereDistance, 1e-5) << "the textbook quadratic loses far spheres' distance";
    EXPECT_GT(row(gpu::kNaiveSphere).groundHeight, 0.5) << "and places a ground sphere's points worse";
    test::vulkanContext()->takeValidationMessages();
}

}  // namespace
}  // namespace eclair

namespace eclair {
namespace {

// The scene files of a folder of the source tree with this extension, sorted.
std::vector<std::string> sceneFiles(const std::string& folder, const std::string& extension) {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath(folder))) {
        if (entry.path().extension() == extension) files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// S19 on every feature scene and the showcase, small: the reference's pixels off edges change by
// at most 1e-6 (relative) when the scene moves, the GPU's by more than 1/255 at <= 0.1 % of them.
TEST(TranslationInvariance, FeatureScenesAndTheShowcaseRenderTheSameWhereverTheyAre) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    std::vector<std::string> files = sceneFiles("scenes/features", ".json");
    files.push_back(test::sourcePath("scenes/showcase.json"));
    for (const std::string& file : files) {
        Scene s = loadScene(file);
        s.width = 40;
        s.height = 30;
        for (const Vec3& by : {Vec3(1e3), Vec3(1e4), Vec3(1e5), Vec3(1e5, -3e4, 7e3)}) {
            const BackendPair v = translationDrift(&gpu, s, by);
            std::cout << "[ S19 ] " << file << " by (" << by.x << ", " << by.y << ", " << by.z << "): CPU " << v.cpu
                      << ", Vulkan " << v.vulkan << " %\n";
            EXPECT_LE(v.cpu, 1e-6) << file << " translated by " << by.x;
            EXPECT_LE(v.vulkan, 0.1) << file << " translated by " << by.x;
        }
    }
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

// S5, measured: over every spawned ray of the showcase and the SPD scenes (128 x 128), the median
// offset is within 8 float ulps of max|P| and the 99th percentile within 64.
TEST(SpawnOffsets, MedianWithin8AndP99Within64UlpsOnTheShowcaseAndSpdScenes) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    std::vector<std::string> files = sceneFiles("scenes/spd", ".nff");
    files.push_back(test::sourcePath("scenes/showcase.json"));
    for (const std::string& file : files) {
        Scene s = loadScene(file);
        s.width = s.height = 128;
        const SpawnOffsetShares shares = spawnOffsetShares(gpu, s);
        std::cout << "[ S5 ] " << file << ": " << shares.spawned << " spawned rays, " << shares.within8 << " % within 8 ulps, "
                  << shares.within64 << " % within 64\n";
        EXPECT_GT(shares.spawned, 0u) << file;
        EXPECT_GE(shares.within8, 50.0) << file;
        EXPECT_GE(shares.within64, 99.0) << file;
    }
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

}  // namespace
}  // namespace eclair
