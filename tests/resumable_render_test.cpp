// resumable_render_test.cpp — `render --resume DIR`: a render stopped after some bands (SIGINT
// raised by the test hook ECLAIR_TEST_RESUME_STOP_AFTER, as Ctrl-C would) keeps them in DIR,
// continues from them, and ends with the bytes of an uninterrupted render; a folder of another
// render is refused.
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "io/image_io.h"
#include "test_support.h"

namespace eclair {
namespace {

class Resume : public test::ScratchFolderTest {};

TEST_F(Resume, InterruptedRenderContinuesToTheUninterruptedImage) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    // 136 rows: three bands of kResumeBandRows = 64 or fewer; adaptive, so each band needs its halo.
    const std::string render = "render " + test::sourcePath("scenes/showcase.json") +
                               " --width 96 --height 136 --aa adaptive -q --device llvmpipe";
    ASSERT_EQ(test::run(render + " -o " + path("whole.pfm")).exitCode, 0);
    const std::string resumed = render + " --resume " + path("dir") + " -o " + path("resumed.pfm");
    const test::RunResult first = test::run(resumed, "ECLAIR_TEST_RESUME_STOP_AFTER=1");
    EXPECT_NE(first.exitCode, 0) << "stopped by SIGINT: " << first.output;
    EXPECT_TRUE(std::filesystem::exists(path("dir/manifest.json")));
    EXPECT_TRUE(std::filesystem::exists(path("dir/band-1-of-3.exr")));
    EXPECT_FALSE(std::filesystem::exists(path("dir/band-2-of-3.exr")));
    EXPECT_FALSE(std::filesystem::exists(path("resumed.pfm")));
    const test::RunResult second = test::run(resumed, "ECLAIR_TEST_RESUME_STOP_AFTER=1");
    EXPECT_NE(second.exitCode, 0) << second.output;
    EXPECT_TRUE(std::filesystem::exists(path("dir/band-2-of-3.exr")));
    const test::RunResult last = test::runBinary(ECLAIR_BINARY, resumed.substr(0, resumed.find(" -q")) +
                                                                    resumed.substr(resumed.find(" -q") + 3));
    ASSERT_EQ(last.exitCode, 0) << last.output;
    EXPECT_NE(last.output.find("2 band(s) loaded"), std::string::npos) << last.output;
    const Image a = readPfm(path("resumed.pfm")), b = readPfm(path("whole.pfm"));
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec3)), 0);

    const test::RunResult other = test::run(render + " --seed 3 --resume " + path("dir") + " -o " + path("other.pfm"));
    EXPECT_EQ(other.exitCode, 1);
    EXPECT_NE(other.output.find(path("dir") + "/manifest.json: eclair.settings '"), std::string::npos) << other.output;
    EXPECT_NE(other.output.find("use another --resume folder"), std::string::npos) << other.output;
    EXPECT_FALSE(std::filesystem::exists(path("other.pfm")));
}

TEST(ResumeCommandLine, ResumeRendersTheWholeImageOnly) {
    const test::RunResult r = test::run("render x.json --resume d --tile 1/2");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("--resume renders the whole image"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace eclair
