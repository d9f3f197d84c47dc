// cli_test.cpp — the eclair binary end to end: exit codes, messages, and no partial output.
#include <filesystem>
#include <fstream>
#include <limits>
#include <sys/stat.h>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "io/image_io.h"
#include "test_support.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

using test::run;
using test::runBinary;
using test::runLab;
using test::RunResult;
using Cli = test::ScratchFolderTest;

const char* kSmallScene = R"({"image": {"width": 16, "height": 12}, "materials": {"m": {}},
  "lights": [{"type": "point", "position": [0, 4, -4]}],
  "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}]})";

TEST_F(Cli, MalformedSceneExitsOneAndWritesNothing) {
    std::string scene = write("bad.json", "{\"image\": {\"width\": 16,,}}");
    RunResult r = run("render " + scene + " -o " + path("out.png") + " --backend cpu");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(scene + ":1:"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
    EXPECT_TRUE(folderHoldsOnly(1));
}

TEST_F(Cli, InvalidValueNamesTheKey) {
    std::string scene = write("neg.json", R"({"materials": {"m": {}},
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": -2, "material": "m"}]})");
    RunResult r = run("render " + scene + " -o " + path("out.png") + " --backend cpu");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("objects[0].radius: must be > 0 (got -2)"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(Cli, MissingSceneFileExitsOne) {
    RunResult r = run("render " + path("absent.json") + " -o " + path("out.png"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("absent.json: cannot open scene file: No such file or directory"), std::string::npos) << r.output;
}

TEST_F(Cli, UnsupportedOutputFormatIsRefusedBeforeRendering) {
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " -o " + path("out.jpg") + " --backend cpu");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("unsupported output format \".jpg\""), std::string::npos) << r.output;
}

TEST_F(Cli, MalformedPipelineCacheLimitExitsOneAndWritesNothing) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " -o " + path("out.png"), "ECLAIR_PIPELINE_CACHE_MAX_SIZE=12MB");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("ECLAIR_PIPELINE_CACHE_MAX_SIZE=12MB: not a size"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(Cli, BadFlagsAreUsageErrorsExitingOne) {
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " --backend metal");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("eclair: error: --backend: 'metal' is not one of vulkan, cpu"), std::string::npos) << r.output;
    EXPECT_EQ(run("render " + scene + " --width 0").exitCode, 1);
    r = run("render " + scene + " --width wide");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("eclair: error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--width"), std::string::npos) << r.output;
    r = run("paint " + scene);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("eclair: error: unknown command 'paint'"), std::string::npos) << r.output;
    r = run("render");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("eclair: error: SCENE is required"), std::string::npos) << r.output;
    r = run("");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("eclair: error: no command given; expected one of render, compare, merge, explain, devices"), std::string::npos)
        << r.output;
    r = run("render " + scene + " " + scene);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("unexpected argument"), std::string::npos) << r.output;
    r = runLab("bench " + scene + " --repeat 0");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("eclair-lab: error: --repeat"), std::string::npos) << r.output;
}

TEST_F(Cli, BadOverridesExitOneNamingTheKeyAndWriteNothing) {
    std::string scene = write("ok.json", kSmallScene);
    const struct {
        const char* flags;
        const char* expected;
    } cases[] = {
        // Out of a flag's own range: refused at the command line (tests/numeric_flag_test.cpp has
        // every flag); in range but wrong with the scene's other settings: by the scene's checks.
        {"--width 0", "eclair: error: --width: expected an integer in [1, 16384], got '0'"},
        {"--height 16385", "eclair: error: --height: expected an integer in [1, 16384], got '16385'"},
        {"--max-depth 65", "eclair: error: --max-depth: expected an integer in [0, 64], got '65'"},
        {"--aa uniform --spp 0", "eclair: error: --spp: expected an integer in [1, 4096], got '0'"},
        {"--aa adaptive --base-spp 4 --max-spp 4", "ok.json with the overrides: render.aa.max_spp: must be above base_spp"},
    };
    for (const auto& c : cases) {
        RunResult r = run("render " + scene + " -o " + path("out.png") + " --backend cpu " + c.flags);
        EXPECT_EQ(r.exitCode, 1) << c.flags << ": " << r.output;
        EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.flags << ": " << r.output;
    }
    EXPECT_TRUE(folderHoldsOnly(1)) << "no image written";
}

TEST_F(Cli, LabBenchmarksRefuseBadOverridesNamingTheFlag) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::string scene = write("ok.json", kSmallScene);
    for (const char* command : {"bench", "bench-scenes"}) {
        RunResult r = runLab(std::string(command) + " " + scene + " --width 0 --repeat 1");
        EXPECT_EQ(r.exitCode, 1) << command << ": " << r.output;
        EXPECT_NE(r.output.find("eclair-lab: error: --width: expected an integer in [1, 16384], got '0'"), std::string::npos)
            << command << ": " << r.output;
    }
}

TEST_F(Cli, CpuRenderWritesPfmAndPrintsTheSummary) {
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu --width 8 --height 6");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Image image = readPfm(path("out.pfm"));
    EXPECT_EQ(image.width, 8);
    EXPECT_EQ(image.height, 6);
    EXPECT_NE(r.output.find("resolution  8x6"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("rays        camera 48"), std::string::npos) << r.output;
    EXPECT_TRUE(folderHoldsOnly(2));
}

TEST_F(Cli, NoVulkanDriverIsAClearErrorWithoutOutput) {
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " -o " + path("out.png"), "VK_DRIVER_FILES=/nonexistent.json");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("no Vulkan driver found"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
    // The CPU reference needs no driver.
    r = run("render " + scene + " -o " + path("out.png") + " --backend cpu", "VK_DRIVER_FILES=/nonexistent.json");
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST_F(Cli, VulkanRenderWithValidationWritesPng) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " -o " + path("out.png") + " --device llvmpipe --validation");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(path("out.png")));
    EXPECT_NE(r.output.find("[vulkan]"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownDeviceExitsThreeWithoutFallback) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " -o " + path("out.png") + " --device no-such-gpu");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("no Vulkan device matches \"no-such-gpu\""), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(Cli, TooDeepATreeForTheShaderStackIsRefused) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " -o " + path("out.png") + " --device llvmpipe --max-depth 40");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("max_depth 40 needs a ray stack of 41 entries"), std::string::npos) << r.output;
}

TEST_F(Cli, DevicesListsLavapipe) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    RunResult r = run("devices");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.output.find("llvmpipe"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Default device:"), std::string::npos) << r.output;
}

TEST_F(Cli, RendersNffAndObjFilesDirectlyWithStats) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    for (const char* file : {"scenes/spd/tetra-sf3.nff", "scenes/meshes/icosphere.obj"}) {
        RunResult r = run("render " + test::sourcePath(file) + " -o " + path("out.png") +
                          " --width 32 --height 24 --stats --validation");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_TRUE(fs::exists(path("out.png")));
        EXPECT_NE(r.output.find("triangles"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("  bvh         built in"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("SAH cost"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("  Mrays/s     camera "), std::string::npos) << r.output;
        fs::remove(path("out.png"));
    }
}

TEST_F(Cli, BadNffExitsOneWithFileAndLine) {
    std::string scene = write("bad.nff", "v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 8 8\n"
                                         "f 1 1 1 1 0 0 0 1\ns 0 0 0 -2\n");
    RunResult r = run("render " + scene + " -o " + path("out.png") + " --backend cpu");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("bad.nff:9: negative sphere radius"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

// The hostile-input report's reproduction: exit 139 (a read past the vertices) before.
TEST_F(Cli, ObjFaceHiddenBehindALoneCarriageReturnExitsOne) {
    std::string scene = write("cr.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n#\rf 1 2 900000\n");
    RunResult r = run("render " + scene + " -o " + path("out.png") + " --backend cpu");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("cr.obj:5: face refers to vertex 900000 but 3 are defined so far"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

// A directory as an include was "internal error: std::bad_alloc" (exit 4); a FIFO hung.
TEST_F(Cli, DirectoryOrFifoAsASceneOrIncludeExitsOne) {
    fs::create_directories(path("part.json"));
    ASSERT_EQ(::mkfifo(path("pipe.nff").c_str(), 0600), 0);
    std::string scene = write("with.json", R"({"objects": [{"type": "include", "file": "part.json"}]})");
    RunResult r = run("render " + scene + " -o " + path("out.png") + " --backend cpu");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("part.json: cannot read scene file: is a directory"), std::string::npos) << r.output;
    r = run("render " + path("pipe.nff") + " -o " + path("out.png") + " --backend cpu");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("pipe.nff: cannot read scene file: is not a regular file"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(Cli, NoShadowsFlagTracesNoShadowRays) {
    RunResult r = run("render " + test::sourcePath("scenes/spd/tetra-sf3.nff") + " -o " + path("out.pfm") +
                      " --backend cpu --width 16 --height 16 --no-shadows");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("rays        camera 256, shadow 0,"), std::string::npos) << r.output;
}

TEST_F(Cli, BenchScenesPrintsTheTableWithMachineAndDevice) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    RunResult r = runLab("bench-scenes " + test::sourcePath("scenes/spd/tetra-sf3.nff") +
                      " --width 16 --height 16 --repeat 1 --camera-only");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Machine: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Vulkan device: llvmpipe"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| tetra-sf3.nff (load "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| camera only | Vulkan | 16x16 | 64 |"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| Whitted, depth 4 | CPU | 16x16 |"), std::string::npos) << r.output;
}

TEST_F(Cli, BenchAaRefusesBadAdaptiveSettingsBeforeRendering) {
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = runLab("bench-aa " + scene + " --out " + path("report") + " --cache " + path("cache") + " --adaptive 2:x:32");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("--adaptive \"2:x:32\": expected BASE:INVERSE:MAX[:SWEEP[:DENSE[:LANES[:STEP[:THIN]]]]]"), std::string::npos) << r.output;
    r = runLab("bench-aa " + scene + " --out " + path("report") + " --cache " + path("cache") + " --adaptive 2:32:32:2:1:65");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("LANES 1 to 64"), std::string::npos) << r.output;
    r = runLab("bench-aa " + scene + " --out " + path("report") + " --cache " + path("cache") + " --adaptive 2:32:48");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("max_spp must be a power of 2"), std::string::npos) << r.output;
    r = runLab("bench-aa " + scene + " --out " + path("report") + " --cache " + path("cache") + " --adaptive 2:32:32:3");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("sweep_ups must be in [0, 2]"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(path("cache"))) << "nothing rendered";
}

TEST_F(Cli, TheProductBinaryCarriesNoLabCommands) {
    for (const char* command : {"bench", "bench-scenes", "bench-aa", "stability"}) {
        RunResult r = run(std::string(command) + " " + test::sourcePath("scenes/spd/tetra-sf3.nff"));
        EXPECT_NE(r.exitCode, 0) << command << ": " << r.output;
        EXPECT_EQ(r.output.find("Machine: "), std::string::npos) << command << ": " << r.output;
        r = runLab(std::string(command) + " --help");
        EXPECT_EQ(r.exitCode, 0) << command << ": " << r.output;
    }
    RunResult r = runLab("render x.json");
    EXPECT_NE(r.exitCode, 0) << r.output;
}

TEST_F(Cli, BenchAaKeepsItsCacheUnderTheOutputFolder) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::string scene = write("ok.json", kSmallScene);
    // Run from the test's own folder, so that a cache written to the current folder shows.
    RunResult r = runBinary(ECLAIR_LAB_BINARY, "bench-aa " + scene + " --out " + path("report") +
                                                   " --width 8 --height 8 --reference-spp 16 --repeat 1 --adaptive 1:4:4:0",
                            "cd " + dir_.string() + " &&");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(path("report") + "/aa-report.csv")) << r.output;
    EXPECT_FALSE(fs::is_empty(path("report") + "/cache")) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / ".eclair-cache"));
    std::size_t entries = 0;
    for (const auto& e : fs::directory_iterator(dir_)) entries += e.path().filename() != "ok.json";
    EXPECT_EQ(entries, 1u) << "only report/ was written beside the scene";
}

// Every field of an --adaptive setting takes effect: DENSE was once read only from a setting of
// exactly five fields, so that 1:4:4:0:0:1 rendered with dense blocks.
TEST_F(Cli, BenchAaReadsEveryFieldOfAnAdaptiveSetting) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = runLab("bench-aa " + scene + " --out " + path("report") + " --cache " + path("cache") +
                         " --width 8 --height 8 --reference-spp 16 --repeat 1 --adaptive 1:4:4:0:0:1 --adaptive 1:4:4:0:1:2:0 --adaptive 1:4:4:0:1:2:1:0");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string csv = read("report/aa-report.csv");
    EXPECT_NE(csv.find("\"base 1, t=1/4, max 4, sweep 0, dense off, lanes 1\""), std::string::npos) << csv;
    EXPECT_NE(csv.find("\"base 1, t=1/4, max 4, sweep 0, steps off, lanes 2\""), std::string::npos) << csv;
    EXPECT_NE(csv.find("\"base 1, t=1/4, max 4, sweep 0, thin off, lanes 2\""), std::string::npos) << csv;
}

// A cached reference is a file anyone can replace: a valid PFM of the wrong size once made
// bench-aa read past the image (a heap overflow); it must be noticed and rendered again.
TEST_F(Cli, BenchAaRendersAgainACachedReferenceOfTheWrongSize) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    std::string scene = write("ok.json", kSmallScene);
    const std::string arguments = "bench-aa " + scene + " --out " + path("report") + " --cache " + path("cache") +
                                  " --width 8 --height 8 --reference-spp 16 --repeat 1 --adaptive 1:4:4:0";
    RunResult first = runLab(arguments);
    ASSERT_EQ(first.exitCode, 0) << first.output;
    std::vector<fs::path> cached;
    for (const auto& e : fs::directory_iterator(path("cache"))) cached.push_back(e.path());
    ASSERT_EQ(cached.size(), 2u);
    writeImage(cached[0].string(), Image(2, 2));  // valid PFM, wrong size
    Image poisoned(8, 8);
    poisoned.at(3, 3).y = std::numeric_limits<float>::infinity();
    writeImage(cached[1].string(), poisoned);
    RunResult second = runLab(arguments);
    ASSERT_EQ(second.exitCode, 0) << second.output;
    EXPECT_NE(second.output.find("ignoring the cached reference " + cached[0].string() + " (2x2 instead of 8x8)"),
              std::string::npos) << second.output;
    EXPECT_NE(second.output.find("ignoring the cached reference " + cached[1].string() + " (pixels that are not finite)"),
              std::string::npos) << second.output;
    EXPECT_EQ(readPfm(cached[0].string()).width, 8) << "rendered again and cached";
}

TEST_F(Cli, AntialiasingFlagsOverrideTheSceneAndAreChecked) {
    std::string scene = write("ok.json", kSmallScene);
    RunResult r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu --aa uniform --spp 4");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("antialias   uniform, 4 samples per pixel"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("rays        camera 768,"), std::string::npos) << r.output;  // 16 x 12 x 4
    r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu --aa adaptive --max-spp 48");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("eclair: error: --max-spp: expected a power of 2 in [2, 1024], got '48'"), std::string::npos) << r.output;
    r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu --aa adaptive --base-spp 4 --max-spp 16 --sweep-ups 0");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("antialias   adaptive, base 4 spp, up to 16"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("sweep-up"), std::string::npos) << r.output;
    r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu --aa adaptive --base-spp 3");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("eclair: error: --base-spp: expected 1, 2 or 4, got '3'"), std::string::npos) << r.output;
    r = run("render " + scene + " -o " + path("out.pfm") + " --aa blurry");
    EXPECT_NE(r.exitCode, 0) << r.output;
}

}  // namespace
}  // namespace eclair
