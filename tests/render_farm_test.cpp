// render_farm_test.cpp — the farm scripts end to end: the GNU parallel recipe, and the Slurm job
// array with its dependent merge on a real single-node cluster that scripts/farm/test-slurm.sh
// starts and stops (skipped, with the script's reason, where it cannot run: not root, no Slurm).
#include <cstring>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "io/image_io.h"
#include "test_support.h"

namespace eclair {
namespace {

class FarmScripts : public test::ScratchFolderTest {};

TEST_F(FarmScripts, ParallelRecipeMergesIntoTheSingleRender) {
    if (std::system("command -v parallel >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel is not installed";
    const std::string scene = test::sourcePath("scenes/showcase.json");
    const std::string options = " --backend cpu --threads 1 --scale 0.1 --aa adaptive";
    const test::RunResult farm = test::runBinary(test::sourcePath("scripts/farm/parallel-render.sh"),
                                                 "--pieces 3 --jobs 2 --eclair " ECLAIR_BINARY " " + scene + " " +
                                                     path("farm.pfm") + " --" + options);
    ASSERT_EQ(farm.exitCode, 0) << farm.output;
    EXPECT_NE(farm.output.find("3 pieces merged"), std::string::npos) << farm.output;
    ASSERT_EQ(test::run("render " + scene + options + " -q -o " + path("single.pfm")).exitCode, 0);
    const Image a = readPfm(path("farm.pfm")), b = readPfm(path("single.pfm"));
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec3)), 0);
    EXPECT_TRUE(std::filesystem::exists(path("farm-pieces/piece-3.exr")));
}

// scripts/farm/test-slurm.sh: munged, slurmctld and slurmd on localhost, a 4-piece job array and
// the afterok merge, compared byte for byte with one render; the daemons stopped afterwards.
TEST(SlurmFarm, FourPieceJobArrayMergesIntoTheSingleRender) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const test::RunResult r = test::runBinary(test::sourcePath("scripts/farm/test-slurm.sh"), ECLAIR_BINARY);
    std::cout << r.output;
    if (r.exitCode == 77) GTEST_SKIP() << r.output;
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("images identical"), std::string::npos);
}

}  // namespace
}  // namespace eclair
