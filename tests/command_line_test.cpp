// command_line_test.cpp — eclair's and eclair-lab's command lines end to end: did-you-mean,
// --version with and without a device, --help without CLI11 internals, sampling flags implying
// their mode or refused, device flags refused with the other backend, --seed, --scale, --quiet.
#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "io/image_io.h"
#include "test_support.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

using test::run;
using test::runLab;
using test::RunResult;
using CommandLine = test::ScratchFolderTest;

const char* kSmallScene = R"({"image": {"width": 16, "height": 12}, "materials": {"m": {}},
  "lights": [{"type": "point", "position": [0, 4, -4]}],
  "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}]})";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST_F(CommandLine, MisspeltCommandsOptionsAndChoicesGetASuggestion) {
    const std::string scene = write("ok.json", kSmallScene);
    const struct {
        bool lab;
        std::string arguments;
        std::string expected;
    } cases[] = {
        {false, "rendr x.json", "eclair: error: unknown command 'rendr'; did you mean 'render'?"},
        {false, "devcies", "eclair: error: unknown command 'devcies'; did you mean 'devices'?"},
        {false, "render " + scene + " --sppp 4", "eclair: error: unknown option '--sppp' for 'eclair render'; did you mean '--spp'?"},
        {false, "render " + scene + " --thresh 0.1", "unknown option '--thresh' for 'eclair render'; did you mean '--threshold'?"},
        {false, "render " + scene + " --aa unifrom", "eclair: error: --aa: 'unifrom' is not one of none, uniform, adaptive; did you mean 'uniform'?"},
        {false, "render " + scene + " --backend vulkn", "did you mean 'vulkan'?"},
        {false, "compare a.png b.png --max-rsme 1", "unknown option '--max-rsme' for 'eclair compare'; did you mean '--max-rmse'?"},
        {false, "--verison", "eclair: error: unknown option '--verison' for 'eclair'; did you mean '--version'?"},
        {false, "--quiet render " + scene, "eclair: error: unknown option '--quiet' for 'eclair'"},
        {true, "stabilty", "eclair-lab: error: unknown command 'stabilty'; did you mean 'stability'?"},
        {true, "stability --cpu-onyl", "eclair-lab: error: unknown option '--cpu-onyl' for 'eclair-lab stability'; did you mean '--cpu-only'?"},
    };
    for (const auto& c : cases) {
        RunResult r = c.lab ? runLab(c.arguments) : run(c.arguments);
        EXPECT_EQ(r.exitCode, 1) << c.arguments << ": " << r.output;
        EXPECT_TRUE(contains(r.output, c.expected)) << c.arguments << ": " << r.output;
    }
    // Nothing close: no suggestion.
    RunResult r = run("xyzzy");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_FALSE(contains(r.output, "did you mean")) << r.output;
}

TEST_F(CommandLine, VersionNamesTheBuildAndWorksWithoutADevice) {
    const std::regex versionLine("^eclair " ECLAIR_VERSION R"( \(git ([0-9a-f]{12}(-dirty)?|unknown)\)\n)");
    for (const char* binary : {ECLAIR_BINARY, ECLAIR_LAB_BINARY}) {
        RunResult r = test::runBinary(binary, "--version", "VK_DRIVER_FILES=/nonexistent.json");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        EXPECT_TRUE(contains(r.output, "Vulkan device: none (")) << r.output;
        EXPECT_TRUE(contains(r.output, " " ECLAIR_VERSION " (git ")) << r.output;
    }
    RunResult r = run("--version", "VK_DRIVER_FILES=/nonexistent.json");
    EXPECT_TRUE(std::regex_search(r.output, versionLine)) << r.output;
}

TEST_F(CommandLine, VersionNamesTheVulkanDeviceWhenThereIsOne) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    RunResult r = run("--version");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "Vulkan device: ")) << r.output;
    EXPECT_TRUE(contains(r.output, ", Vulkan 1.")) << r.output;
    EXPECT_TRUE(contains(r.output, ", driver ")) << r.output;
}

TEST_F(CommandLine, HelpShowsDefaultsAndNoParserInternals) {
    const struct {
        bool lab;
        const char* command;
    } pages[] = {{false, ""}, {false, "render"}, {false, "compare"}, {false, "explain"}, {false, "devices"}, {true, ""},
                 {true, "bench"}, {true, "bench-scenes"}, {true, "bench-aa"}, {true, "stability"}};
    for (const auto& page : pages) {
        const std::string arguments = std::string(page.command) + " --help";
        RunResult r = page.lab ? runLab(arguments) : run(arguments);
        EXPECT_EQ(r.exitCode, 0) << arguments << ": " << r.output;
        for (const char* internal : {"ENUM", "value in {", "TEXT", "INT", "UINT", "FLOAT", "REQUIRED", "->"}) {
            EXPECT_FALSE(contains(r.output, internal)) << arguments << " shows " << internal << ":\n" << r.output;
        }
        std::smatch trailing;
        EXPECT_FALSE(std::regex_search(r.output, trailing, std::regex(" \n"))) << arguments << ": trailing space\n" << r.output;
    }
    RunResult r = run("render --help");
    const std::string unwrapped = std::regex_replace(r.output, std::regex("\\s+"), " ");
    for (const char* shown : {"--backend vulkan|cpu", "--aa none|uniform|adaptive", "--spp N", "-o,--output PATH",
                              "one submit per tile (default: 512)", "(default: the scene's render.aa.spp, else 16)",
                              "--stats-json PATH", "--scale F", "--seed N"}) {
        EXPECT_TRUE(contains(unwrapped, shown)) << shown << ":\n" << r.output;
    }
    r = runLab("stability --help");
    EXPECT_TRUE(contains(r.output, "--cpu-only")) << r.output;
    r = runLab("bench --help");
    EXPECT_TRUE(contains(r.output, "(default 3)")) << r.output;
}

TEST_F(CommandLine, SamplingFlagsWithoutAModeImplyIt) {
    const std::string scene = write("ok.json", kSmallScene);  // render.aa.mode none
    RunResult r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu --spp 4");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "antialias   uniform, 4 samples per pixel")) << r.output;
    EXPECT_TRUE(contains(r.output, "rays        camera 768,")) << r.output;  // 16 x 12 x 4
    for (const char* flags : {"--threshold 0.1", "--base-spp 1", "--max-spp 8", "--sweep-ups 0"}) {
        r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu " + flags);
        ASSERT_EQ(r.exitCode, 0) << flags << ": " << r.output;
        EXPECT_TRUE(contains(r.output, "antialias   adaptive, base ")) << flags << ": " << r.output;
    }
    // A scene in adaptive mode: --spp switches it to uniform.
    const std::string adaptive = write("adaptive.json", R"({"image": {"width": 16, "height": 12}, "materials": {"m": {}},
      "render": {"aa": {"mode": "adaptive"}},
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}]})");
    r = run("render " + adaptive + " -o " + path("out.pfm") + " --backend cpu --spp 2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "antialias   uniform, 2 samples per pixel")) << r.output;
}

TEST_F(CommandLine, ContradictorySamplingFlagsAreRefused) {
    const std::string scene = write("ok.json", kSmallScene);
    const struct {
        const char* flags;
        const char* expected;
    } cases[] = {
        {"--aa none --spp 4", "--aa none traces one ray through each pixel centre: --spp would be ignored"},
        {"--aa none --max-spp 8", "--aa none traces one ray through each pixel centre: --max-spp would be ignored"},
        {"--aa none --seed 3", "--aa none traces one ray through each pixel centre: --seed would be ignored"},
        {"--spp 4 --threshold 0.1", "--spp (uniform antialiasing) and --threshold (adaptive) contradict each other"},
        {"--aa uniform --base-spp 2", "--aa uniform does not use --base-spp"},
        {"--aa adaptive --spp 4", "--aa adaptive does not use --spp"},
        {"--seed 3", "--seed: " /* the scene renders pixel centres */},
    };
    for (const auto& c : cases) {
        RunResult r = run("render " + scene + " -o " + path("out.png") + " --backend cpu " + c.flags);
        EXPECT_EQ(r.exitCode, 1) << c.flags << ": " << r.output;
        EXPECT_TRUE(contains(r.output, std::string("eclair: error: ") + c.expected)) << c.flags << ": " << r.output;
    }
    EXPECT_TRUE(folderHoldsOnly(1)) << "no image written";
}

TEST_F(CommandLine, DeviceFlagsAreRefusedWithTheOtherBackend) {
    const std::string scene = write("ok.json", kSmallScene);
    const struct {
        const char* flags;
        const char* expected;
    } cases[] = {
        {"--backend cpu --device llvmpipe", "--device applies to the Vulkan backend, not to --backend cpu"},
        {"--backend cpu --tile 64", "--tile applies to the Vulkan backend, not to --backend cpu"},
        {"--backend cpu --validation", "--validation applies to the Vulkan backend, not to --backend cpu"},
        {"--threads 2", "--threads applies to --backend cpu"},
        {"--backend vulkan --threads 2", "--threads applies to --backend cpu"},
    };
    for (const auto& c : cases) {
        RunResult r = run("render " + scene + " -o " + path("out.png") + " " + c.flags);
        EXPECT_EQ(r.exitCode, 1) << c.flags << ": " << r.output;
        EXPECT_TRUE(contains(r.output, std::string("eclair: error: ") + c.expected)) << c.flags << ": " << r.output;
    }
    EXPECT_TRUE(folderHoldsOnly(1)) << "no image written";
}

TEST_F(CommandLine, SeedChangesTheSamplePatternAndNothingElse) {
    const std::string scene = write("ok.json", kSmallScene);
    auto render = [&](const std::string& name, const std::string& flags) {
        RunResult r = run("render " + scene + " -o " + path(name) + " --backend cpu --spp 4 " + flags);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return readPfm(path(name)).pixels;
    };
    const auto unseeded = render("a.pfm", "");
    EXPECT_EQ(render("b.pfm", "--seed 0"), unseeded) << "seed 0 is the default";
    EXPECT_NE(render("c.pfm", "--seed 7"), unseeded);
    EXPECT_EQ(render("d.pfm", "--seed 7"), render("e.pfm", "--seed 7"));
}

TEST_F(CommandLine, ScaleMultipliesTheSizeRoundingHalvesAway) {
    const std::string scene = write("ok.json", kSmallScene);  // 16 x 12
    const struct {
        const char* flags;
        int width, height;
    } cases[] = {
        {"--scale 0.5", 8, 6},
        {"--scale 0.3", 5, 4},               // 4.8, 3.6
        {"--scale 0.25 --width 10", 3, 3},   // 2.5 rounds away from zero, 3
        {"--scale 0.01", 1, 1},              // 0.16, 0.12: at least 1
        {"--scale 2", 32, 24},
    };
    for (const auto& c : cases) {
        RunResult r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu " + c.flags);
        ASSERT_EQ(r.exitCode, 0) << c.flags << ": " << r.output;
        const Image image = readPfm(path("out.pfm"));
        EXPECT_EQ(image.width, c.width) << c.flags;
        EXPECT_EQ(image.height, c.height) << c.flags;
    }
    RunResult r = run("render " + scene + " -o " + path("out.pfm") + " --backend cpu --scale 0");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "eclair: error: --scale")) << r.output;
}

TEST_F(CommandLine, QuietSilencesProgressAndSummaryButNotWhatWasAskedFor) {
    const std::string scene = write("ok.json", kSmallScene);
    RunResult r = test::runBinarySplit(ECLAIR_BINARY, "render " + scene + " -o " + path("out.png") + " --backend cpu --quiet",
                                       "ECLAIR_PROGRESS_INTERVAL=0");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output, "");
    r = test::runBinarySplit(ECLAIR_BINARY,
                             "render " + scene + " -o " + path("out.png") + " --backend cpu --quiet --stats --stats-json " +
                                 path("stats.json"),
                             "ECLAIR_PROGRESS_INTERVAL=0");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.out, "  bvh         built in")) << r.output;
    EXPECT_TRUE(contains(r.out, "  Mrays/s     camera ")) << r.output;
    EXPECT_FALSE(contains(r.output, "eclair: ")) << "no header, no progress: " << r.output;
    EXPECT_FALSE(contains(r.output, "resolution")) << "no summary: " << r.output;
    EXPECT_TRUE(fs::exists(path("stats.json")));
    // Errors still print.
    r = run("render " + path("absent.json") + " --quiet");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.output, "absent.json: cannot open scene file")) << r.output;
}

}  // namespace
}  // namespace eclair
