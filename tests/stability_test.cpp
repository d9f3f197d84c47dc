// stability_test.cpp — the gated metrics of `eclair stability` (docs/stability.md) on both
// backends: far spheres, acne far from the origin, watertight meshes at far centres, no NaN/Inf.
#include <iostream>

#include <gtest/gtest.h>

#include "stability_suite.h"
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
    ASSERT_EQ(results.size(), 6u);
    for (const StabilityResult& r : results) {
        EXPECT_LT(r.vulkan, 0.0);
        EXPECT_TRUE(r.pass()) << r.id << ": CPU " << r.cpu;
    }
}

}  // namespace
}  // namespace eclair
