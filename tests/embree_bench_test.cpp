// eclair-lab bench-embree on a tiny image: both renderers' rows, and Embree's hits and shadow
// outcomes agree with the CPU reference on every pixel. Skipped where Embree 3 was not found.
#include <string>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "test_support.h"

namespace eclair {
namespace {

TEST(EmbreeBench, TinyRunPrintsEveryRowAndEmbreeAgreesWithTheCpuReference) {
#ifndef ECLAIR_HAVE_EMBREE
    GTEST_SKIP() << "built without Embree 3 (libembree-dev not found by CMake): bench-embree only says so";
#else
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const test::RunResult r = test::runBinary(
        ECLAIR_LAB_BINARY, "bench-embree " + test::sourcePath("scenes/meshes/icosphere.obj") +
                               " --width 24 --height 16 --repeat 1 --sample-stride 1 --coherence 0 3 --bvh 4:1:2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // A row's last column: its images' error against the CPU reference.
    const auto errorOf = [&](const std::string& name) {
        const std::size_t at = r.output.find("| whitted.comp, " + name + " | ");
        if (at == std::string::npos) return std::string("no row ") + name;
        const std::string row = r.output.substr(at, r.output.find('\n', at) - at - 2);
        return row.substr(row.rfind(" | ") + 3);
    };
    EXPECT_EQ(errorOf("coherence 3"), errorOf("coherence 0")) << r.output;
    EXPECT_EQ(errorOf("BVH 4:1:2"), errorOf("coherence 0")) << "another tree, the same hits\n" << r.output;
    for (const std::string mode : {"| rtcIntersect1, rtcOccluded1 | ", "| rtcIntersect8 (4x2 pixels), rtcOccluded8 | "}) {
        const std::size_t at = r.output.find(mode);
        ASSERT_NE(at, std::string::npos) << r.output;
        const std::string row = r.output.substr(at, r.output.find('\n', at) - at);
        EXPECT_NE(row.find("384 pixels (1 in 1): 0 hit/miss and 0 triangles differ"), std::string::npos) << row;
        EXPECT_NE(row.find(" shadow rays: 0 differ"), std::string::npos) << row;
        EXPECT_EQ(row.find("; 0 shadow rays"), std::string::npos) << row;  // some were traced
    }
#endif
}

}  // namespace
}  // namespace eclair
