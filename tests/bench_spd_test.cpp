// bench_spd_test.cpp — `eclair-lab bench-spd` end to end on a folder of one tiny NFF scene: both
// renderers timed and their ratio with a stand-in povray, the skip message without one, and the
// error for a folder without scenes.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "test_support.h"

namespace eclair {
namespace {

// A red sphere under one light, 4 units in front of the eye.
constexpr const char* kTinyNff =
    "v\nfrom 0 0 -4\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 8 8\n"
    "b 0.1 0.1 0.1\nl 2 2 -4\nf 1 0 0 0.8 0.2 10 0 0\ns 0 0 0 1\n";

class SpdBench : public test::ScratchFolderTest {};

TEST_F(SpdBench, TimesBothRenderersAndPrintsTheirRatioAndGeometricMean) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::filesystem::create_directories(dir_ / "spd" / "pov");
    std::filesystem::create_directories(dir_ / "bin");
    write("spd/tiny.nff", kTinyNff);
    write("spd/pov/tiny.pov", "// stands in for the POV-Ray scene\n");
    // A povray that writes nothing and succeeds: the bench only times the process.
    const std::string fake = write("bin/povray", "#!/bin/sh\nexit 0\n");
    std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
    test::RunResult r = test::runLab("bench-spd " + path("spd") + " --width 16 --height 16 --repeat 2",
                                     "PATH=" + path("bin") + ":/usr/bin:/bin");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("| tiny | "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("% > 1/255, max"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Geometric mean of Eclair / POV-Ray over 1 scenes: "), std::string::npos) << r.output;
}

TEST_F(SpdBench, SaysPovrayIsSkippedWhenItIsNotOnPath) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::filesystem::create_directories(dir_ / "spd");
    write("spd/tiny.nff", kTinyNff);
    test::RunResult r = test::runLab("bench-spd " + path("spd") + " --width 16 --height 16 --repeat 1",
                                     "PATH=" + path("nowhere"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("skipped: povray is not on PATH (Debian package povray)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| tiny | "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| skipped | - |"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Geometric mean: none"), std::string::npos) << r.output;
}

TEST_F(SpdBench, FolderWithoutScenesExitsOneNamingIt) {
    std::filesystem::create_directories(dir_ / "empty");
    test::RunResult r = test::runLab("bench-spd " + path("empty"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(path("empty") + ": holds no .nff scene"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace eclair
