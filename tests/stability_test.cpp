// stability_test.cpp — the gated metrics of `eclair stability` (docs/stability.md) on both
// backends (far spheres, hit distances, acne far from the origin, watertight meshes, node tests,
// ray-tree paths, no NaN/Inf), and that each naive alternative fails the gate it should.
#include <iostream>

#include <gtest/gtest.h>

#include "gpu_types.h"
#include "lab/stability_suite.h"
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
    // S1, S2 (8 cases), S3 (4 radii), S17, S9, S4, S7, S13, S6, S11, S16 (4 exponents), S12.
    ASSERT_EQ(results.size(), 25u);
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
    ASSERT_EQ(rows.size(), 8u);
    auto row = [&](std::uint32_t bits) {
        for (const RobustnessRow& r : rows) {
            if (r.naive == bits) return r;
        }
        return RobustnessRow{};
    };
    for (const RobustnessRow& r : rows) {
        std::cout << "[ naive    ] " << r.variant << ": S1 " << r.farSphere << " %, S2 " << r.sphereDistance << ", S3 "
                  << r.groundHeight << " ulp, S9 " << r.nodeMisses << " %, S8 " << r.bruteForceMismatch << " %, S4 " << r.acne << " %, S6 " << r.leak
                  << " %, S7 " << r.watertight << " %, S14 " << r.agreement << " / " << r.agreementFar << " %, S17 " << r.thinCone << " %, "
                  << r.mraysPerSecond << " Mrays/s\n";
    }
    const RobustnessRow robust = row(0);
    EXPECT_EQ(robust.farSphere + robust.acne + robust.leak + robust.watertight, 0.0);
    EXPECT_GT(row(gpu::kNaiveSphere).farSphere, 1.0) << "the textbook quadratic loses far spheres";
    EXPECT_GT(row(gpu::kNaiveOffset).acne, 1.0) << "a fixed offset gives acne far from the origin";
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
