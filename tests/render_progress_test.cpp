// render_progress_test.cpp — progress reports: both backends report from the rendering thread,
// monotonically, ending at the whole render with the result's ray counts, per adaptive level;
// reporting does not change the image; the progress bar's lines on a terminal and elsewhere.
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "app/progress_bar.h"
#include "binary_runner.h"
#include "cpu/cpu_renderer.h"
#include "scene/antialiasing.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

const char* kScene = R"({"image": {"width": 40, "height": 30}, "materials": {"m": {"kr": 0.4}},
  "lights": [{"type": "point", "position": [0, 4, -4]}],
  "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"},
              {"type": "plane", "point": [0,-1,0], "normal": [0,1,0], "material": "m"}]})";

Scene sceneWith(AaMode mode) {
    Scene s = test::sceneFromJson(kScene);
    s.render.aa.mode = mode;
    s.render.aa.spp = 4;
    s.render.aa.maxSpp = 8;
    return s;
}

RenderResult renderReporting(Backend backend, const Scene& scene, std::vector<RenderProgress>& reports) {
    RenderProgressCallback record = [&](const RenderProgress& p) { reports.push_back(p); };
    if (backend == Backend::Cpu) return CpuRenderer(scene, 2).render(record);
    RenderResult r = GpuRenderer(*test::vulkanContext()).render(scene, {.tileSize = 16, .progress = record});
    for (const std::string& m : test::vulkanContext()->takeValidationMessages()) ADD_FAILURE() << m;
    return r;
}

class RenderProgressTest : public ::testing::TestWithParam<Backend> {};

TEST_P(RenderProgressTest, ReportsRiseToTheWholeRenderWithItsRayCounts) {
    if (GetParam() == Backend::Vulkan) ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    for (AaMode mode : {AaMode::None, AaMode::Uniform, AaMode::Adaptive}) {
        const Scene scene = sceneWith(mode);
        std::vector<RenderProgress> reports;
        const RenderResult result = renderReporting(GetParam(), scene, reports);
        ASSERT_FALSE(reports.empty()) << aaModeName(mode);
        const int passes = mode == AaMode::Adaptive ? adaptiveLevels(scene.render.aa) + 1 : 1;
        for (std::size_t i = 0; i < reports.size(); ++i) {
            EXPECT_EQ(reports[i].passes, passes) << aaModeName(mode);
            EXPECT_GE(reports[i].passFraction, 0.0);
            EXPECT_LE(reports[i].passFraction, 1.0);
            if (i == 0) continue;
            EXPECT_GE(reports[i].fraction(), reports[i - 1].fraction()) << aaModeName(mode) << " report " << i;
            EXPECT_GE(reports[i].samples, reports[i - 1].samples) << aaModeName(mode) << " report " << i;
            EXPECT_GE(reports[i].rays, reports[i - 1].rays) << aaModeName(mode) << " report " << i;
        }
        const RenderProgress& last = reports.back();
        EXPECT_DOUBLE_EQ(last.fraction(), 1.0) << aaModeName(mode);
        EXPECT_EQ(last.samples, result.rays.camera) << aaModeName(mode);
        EXPECT_EQ(last.rays, result.rays.total()) << aaModeName(mode);
        if (mode == AaMode::Adaptive) {
            // One report at least at the end of every level.
            for (int pass = 0; pass < passes; ++pass) {
                bool ended = false;
                for (const RenderProgress& p : reports) ended = ended || (p.pass == pass && p.passFraction == 1.0);
                EXPECT_TRUE(ended) << "pass " << pass;
            }
        } else if (GetParam() == Backend::Vulkan) {
            EXPECT_EQ(reports.size(), 6u) << "one report per 16x16 tile of 40x30: 3 x 2";
        }
    }
}

TEST_P(RenderProgressTest, ReportingLeavesTheImageAsItIs) {
    if (GetParam() == Backend::Vulkan) ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const Scene scene = sceneWith(AaMode::Adaptive);
    std::vector<RenderProgress> reports;
    const RenderResult reported = renderReporting(GetParam(), scene, reports);
    const RenderResult quiet = GetParam() == Backend::Cpu ? CpuRenderer(scene, 2).render()
                                                          : GpuRenderer(*test::vulkanContext()).render(scene, {.tileSize = 16});
    EXPECT_EQ(reported.image.pixels, quiet.image.pixels);
    EXPECT_EQ(reported.adaptiveLevelPixels, quiet.adaptiveLevelPixels);
    EXPECT_EQ(reported.rays.total(), quiet.rays.total());
}

INSTANTIATE_TEST_SUITE_P(Backends, RenderProgressTest, ::testing::Values(Backend::Cpu, Backend::Vulkan),
                         [](const auto& parameter) { return std::string(test::backendName(parameter.param)); });

// What a ProgressBar wrote into memory.
struct Captured {
    char* text = nullptr;
    std::size_t size = 0;
    std::FILE* file = open_memstream(&text, &size);
    std::string take() {
        std::fflush(file);
        return std::string(text, size);
    }
    ~Captured() {
        std::fclose(file);
        std::free(text);
    }
};

TEST(ProgressBar, DrawsOneLineInPlaceOnATerminalAndClearsIt) {
    Captured out;
    ProgressBar bar(out.file, true, 0.0);
    bar.update({.pass = 0, .passes = 1, .passFraction = 0.25, .samples = 10, .rays = 100});
    bar.update({.pass = 0, .passes = 1, .passFraction = 0.5, .samples = 20, .rays = 200});
    std::string text = out.take();
    EXPECT_EQ(text.find('\n'), std::string::npos) << "no new lines on a terminal: " << text;
    EXPECT_NE(text.find("\r[############............]  50.0%, "), std::string::npos) << text;
    EXPECT_NE(text.find("\x1b[K"), std::string::npos) << text;
    bar.finish();
    text = out.take();
    EXPECT_EQ(text.substr(text.size() - 4), "\r\x1b[K") << "the bar's line is cleared for the summary";
}

TEST(ProgressBar, PrintsPlainLinesElsewhereOncePerInterval) {
    Captured out;
    ProgressBar quiet(out.file, false, 1000.0);
    quiet.update({.passFraction = 0.5});
    quiet.finish();
    EXPECT_EQ(out.take(), "") << "nothing before the interval has passed";
    ProgressBar bar(out.file, false, 0.0);
    bar.update({.pass = 1, .passes = 4, .passFraction = 0.5, .rays = 1000});
    const std::string text = out.take();
    EXPECT_EQ(text.rfind("eclair: progress  37.5%, ", 0), 0u) << text;
    EXPECT_NE(text.find(" Mrays/s, "), std::string::npos) << text;
    EXPECT_NE(text.find(", adaptive pass 2 of 4\n"), std::string::npos) << text;
    EXPECT_EQ(text.find('\r'), std::string::npos) << text;
}

TEST(ProgressBar, DescribesRateTimeLeftAndPass) {
    EXPECT_EQ(ProgressBar::describe({.passFraction = 0.421}, 3.1e6, 6.2), " 42.1%, 3.10 Mrays/s, 6 s left");
    EXPECT_EQ(ProgressBar::describe({.passFraction = 0.0}, 0.0, std::nullopt), "  0.0%, 0.00 Mrays/s, time left unknown");
    EXPECT_EQ(ProgressBar::describe({.pass = 4, .passes = 5, .passFraction = 1.0}, 1e7, 0.0),
              "100.0%, 10.00 Mrays/s, 0 s left, adaptive pass 5 of 5");
    EXPECT_EQ(ProgressBar::describe({.passFraction = 0.5}, 1e6, 125.0), " 50.0%, 1.00 Mrays/s, 2:05 left");
}

using ProgressLines = test::ScratchFolderTest;

TEST_F(ProgressLines, ComeBetweenTheHeaderAndTheSummaryOnANonTerminal) {
    const std::string scene = write("scene.json", kScene);
    std::vector<std::string> backends = {"--backend cpu"};
    if (test::vulkanContext()) backends.push_back("--device llvmpipe");
    for (const std::string& backend : backends) {
        test::RunResult r = test::run("render " + scene + " -o " + path("out.png") + " --aa adaptive " + backend,
                                      "ECLAIR_PROGRESS_INTERVAL=0");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const std::size_t header = r.output.find("eclair: " + scene + " -> " + path("out.png") + "\n  device ");
        const std::size_t first = r.output.find("eclair: progress ");
        const std::size_t last = r.output.rfind("eclair: progress ");
        const std::size_t summary = r.output.find("  resolution  40x30");
        ASSERT_NE(header, std::string::npos) << r.output;
        ASSERT_NE(first, std::string::npos) << r.output;
        ASSERT_NE(summary, std::string::npos) << r.output;
        EXPECT_LT(header, first) << r.output;
        EXPECT_LT(last, summary) << r.output;
        EXPECT_NE(r.output.find("100.0%, "), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(", adaptive pass 1 of "), std::string::npos) << r.output;
        // The default interval off a terminal is 5 s: a render this small prints none.
        r = test::run("render " + scene + " -o " + path("out.png") + " " + backend);
        EXPECT_EQ(r.output.find("eclair: progress "), std::string::npos) << r.output;
    }
}

}  // namespace
}  // namespace eclair
