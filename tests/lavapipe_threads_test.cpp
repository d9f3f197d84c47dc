// lavapipe_threads_test.cpp — the worker threads Eclair gives lavapipe where LP_NUM_THREADS is
// unset, a value the user set left alone, and the count reported as llvmpipe reads it.
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binary_runner.h"
#include "test_support.h"
#include "vulkan/lavapipe_threads.h"

namespace eclair {
namespace {

TEST(LavapipeThreads, AreTwoPerHardwareThreadWhereUnset) {
    EXPECT_EQ(lavapipeThreadsToSet(nullptr, 1), "2");
    EXPECT_EQ(lavapipeThreadsToSet(nullptr, 2), "4");
    EXPECT_EQ(lavapipeThreadsToSet(nullptr, 16), "32");
    EXPECT_EQ(lavapipeThreadsToSet(nullptr, 64), "32");  // llvmpipe would clamp it to LP_MAX_THREADS
}

TEST(LavapipeThreads, LeaveAValueTheUserSetAlone) {
    EXPECT_EQ(lavapipeThreadsToSet("2", 8), std::nullopt);
    EXPECT_EQ(lavapipeThreadsToSet("0", 8), std::nullopt);
    EXPECT_EQ(lavapipeThreadsToSet("", 8), std::nullopt);
    EXPECT_EQ(lavapipeThreadsToSet(nullptr, 0), std::nullopt);  // hardware threads unknown: llvmpipe decides
}

TEST(LavapipeThreads, AreReadAsLlvmpipeReadsThem) {
    EXPECT_EQ(lavapipeThreads(nullptr), std::nullopt);
    EXPECT_EQ(lavapipeThreads(""), std::nullopt);
    EXPECT_EQ(lavapipeThreads("many"), std::nullopt);
    EXPECT_EQ(lavapipeThreads("4"), 4u);
    EXPECT_EQ(lavapipeThreads("0"), 0u);
    EXPECT_EQ(lavapipeThreads("0x10"), 16u);
    EXPECT_EQ(lavapipeThreads("6 threads"), 6u);
    EXPECT_EQ(lavapipeThreads("100"), kLavapipeMaxThreads);
    EXPECT_EQ(lavapipeThreads("-1"), kLavapipeMaxThreads);
}

TEST(LavapipeThreads, UnsetAreOnePerHardwareThreadAsLlvmpipeTakesThem) {
    EXPECT_EQ(lavapipeDefaultThreads(0), 0u);
    EXPECT_EQ(lavapipeDefaultThreads(1), 0u);  // the dispatching thread alone
    EXPECT_EQ(lavapipeDefaultThreads(2), 2u);
    EXPECT_EQ(lavapipeDefaultThreads(64), kLavapipeMaxThreads);
}

using LavapipeThreadsCli = test::ScratchFolderTest;

// The render's statistics name the workers lavapipe ran on: two per hardware thread where the
// variable is unset, the user's where it is set. (A CPU device other than lavapipe reports none.)
TEST_F(LavapipeThreadsCli, RenderReportsTheWorkersItGaveLavapipe) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    if (!test::vulkanContext()->info().workerThreads) GTEST_SKIP() << "the Vulkan device is not lavapipe";
    const std::string scene = write("s.json", R"({"image": {"width": 8, "height": 8}, "materials": {"m": {}},
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}]})");
    const auto workers = [&](const std::string& environment) {
        const test::RunResult r = test::runBinarySplit(ECLAIR_BINARY, "render " + scene + " -o " + path("o.png") + " -q --stats-json -", environment);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return nlohmann::json::parse(r.out).at("devices").at(0).at("threads");
    };
    const unsigned hardware = std::thread::hardware_concurrency();
    if (hardware > 0) {
        EXPECT_EQ(workers("env -u LP_NUM_THREADS"), std::min(2 * hardware, kLavapipeMaxThreads));
    }
    EXPECT_EQ(workers("LP_NUM_THREADS=3"), 3);
    EXPECT_EQ(workers("LP_NUM_THREADS=0"), 0);
}

}  // namespace
}  // namespace eclair
