// scripts/gpu-bench.sh in its --smoke mode (the bundle path, on lavapipe at 32x24) and the
// generated scene it measures; scripts/kernel-instructions.sh's usage and its refusals (a
// counted render runs under valgrind for a minute or more: measured by hand, not here).
#include <string>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "lab/bench_gpu.h"
#include "scene/scene_validation.h"
#include "test_support.h"

namespace eclair {
namespace {

TEST(GeneratedTerrain, HasTheTrianglesAskedForRoundedUpToWholeCellsAndIsValid) {
    // ceil(sqrt(1e6 / 2)) = 708 cells a side, two triangles each.
    EXPECT_EQ(generatedTerrain(1000000).triangles.size(), 2u * 708u * 708u);
    const Scene small = generatedTerrain(2000);
    EXPECT_EQ(small.triangles.size(), 2u * 32u * 32u);
    EXPECT_FALSE(sceneProblem(small)) << sceneProblem(small).message();
    EXPECT_EQ(small.spheres.size(), 3u);  // two mirrors and a glass sphere: every ray kind
}

TEST(GpuBenchScript, SmokeRunPrintsEveryRowAndTheCropAgreesWithTheCpuReference) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const test::RunResult r =
        test::runBinary(std::string(ECLAIR_SOURCE_DIR) + "/scripts/gpu-bench.sh", "--smoke " ECLAIR_BUILD_DIR);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Each tile with the former walk (0) and Morton pixels with leaves queued (97), as the script sweeps them.
    EXPECT_NE(r.output.find("| terrain-2048 (generated) | 2048 | 32x24 | 8 | 0 | "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| terrain-2048 (generated) | 2048 | 32x24 | 8 | 97 | "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| terrain-2048 (generated) | 2048 | 32x24 | 16 | 0 | "), std::string::npos) << r.output;
    // The crop is checked once per size, on the last row's image.
    const std::size_t last = r.output.find("| terrain-2048 (generated) | 2048 | 32x24 | 16 | 97 | ");
    ASSERT_NE(last, std::string::npos) << r.output;
    const std::string row = r.output.substr(last, r.output.find('\n', last) - last);
    EXPECT_NE(row.find("| 4x4: 0.000 % > 1/255"), std::string::npos) << row;
    // Adaptive antialiasing with one sample lane and with the device's default: the same image.
    EXPECT_NE(r.output.find("| terrain-2048 (generated) | 1 | "), std::string::npos) << r.output;
    const std::size_t lanes = r.output.find("| terrain-2048 (generated) | default | ");
    ASSERT_NE(lanes, std::string::npos) << r.output;
    const std::string lanesRow = r.output.substr(lanes, r.output.find('\n', lanes) - lanes);
    EXPECT_NE(lanesRow.find("| same as 1 lane |"), std::string::npos) << lanesRow;
}

TEST(KernelInstructionsScript, NamesWhatIsMissingAndExitsWithStatus2) {
    const std::string script = std::string(ECLAIR_SOURCE_DIR) + "/scripts/kernel-instructions.sh";
    const test::RunResult usage = test::runBinary(script, "");
    EXPECT_EQ(usage.exitCode, 2);
    EXPECT_NE(usage.output.find("usage: kernel-instructions.sh [--eclair PATH] SCENE"), std::string::npos)
        << usage.output;
    const test::RunResult missing = test::runBinary(script, "--eclair /nonexistent/eclair scene.json");
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.output.find("/nonexistent/eclair: not an executable"), std::string::npos) << missing.output;
}

TEST(WorkerTimelineScript, NamesWhatIsMissingAndExitsWithStatus2) {
    const std::string script = std::string(ECLAIR_SOURCE_DIR) + "/scripts/worker-timeline.sh";
    const test::RunResult usage = test::runBinary(script, "");
    EXPECT_EQ(usage.exitCode, 2);
    EXPECT_NE(usage.output.find("usage: worker-timeline.sh [--eclair PATH] SCENE"), std::string::npos) << usage.output;
    const test::RunResult missing = test::runBinary(script, "--eclair /nonexistent/eclair scene.json");
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.output.find("/nonexistent/eclair: not an executable"), std::string::npos) << missing.output;
}

// Where perf can record here, the script finds lavapipe's two workers (ctest's LP_NUM_THREADS)
// and a busy share within (0, 1] (to the rounding of the buckets).
TEST(WorkerTimelineScript, FindsLavapipesWorkersAndTheirBusyShare) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    if (!test::vulkanContext()->info().workerThreads) GTEST_SKIP() << "the Vulkan device is not lavapipe";
    if (test::runBinary("perf", "record -q -e task-clock -o /dev/null true").exitCode != 0) GTEST_SKIP() << "perf cannot record here";
    const std::string script = std::string(ECLAIR_SOURCE_DIR) + "/scripts/worker-timeline.sh";
    const std::string scene = std::string(ECLAIR_SOURCE_DIR) + "/scenes/showcase.json";
    const test::RunResult r = test::runBinary(script, "--eclair " + std::string(ECLAIR_BINARY) + " " + scene +
                                                          " --width 64 --height 48 --aa none", "LP_NUM_THREADS=2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(", 2 worker threads busy "), std::string::npos) << r.output;
    const std::size_t at = r.output.find("busy share ");
    ASSERT_NE(at, std::string::npos) << r.output;
    const double share = std::stod(r.output.substr(at + 11));
    EXPECT_GT(share, 0.0);
    EXPECT_LE(share, 1.05);  // (a sample at a millisecond's edge may fall in the next)
}

}  // namespace
}  // namespace eclair
