// compare_test.cpp — `eclair compare A B` on hand-made images with known differences: RMSE,
// PSNR, largest difference and pixels off by more than 1/255 computed here exactly, PNG against
// PNG in 8-bit steps, PNG against PFM, the heat map, --max-rmse as the exit status, bad input.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "io/image_io.h"
#include "io/image_reader.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

using test::run;
using test::RunResult;
using Compare = test::ScratchFolderTest;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The number after `label` in compare's output ("  rmse        0.0123").
double reported(const std::string& output, const std::string& label) {
    std::smatch m;
    if (!std::regex_search(output, m, std::regex("  " + label + " +([-+0-9.eEinfa]+)"))) {
        ADD_FAILURE() << "no " << label << " in:\n" << output;
        return NAN;
    }
    return std::stod(m[1]);
}

struct Expected {
    double rmse = 0.0, maxError = 0.0;
    long over1 = 0;
};

// The metrics from first principles, channel by channel in double.
Expected expectedFor(const Image& a, const Image& b, double over1Level) {
    Expected e;
    double squares = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        double worst = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double d = std::abs(double(a.pixels[i][c]) - double(b.pixels[i][c]));
            squares += d * d;
            worst = std::max(worst, d);
        }
        e.maxError = std::max(e.maxError, worst);
        e.over1 += worst > over1Level;
    }
    e.rmse = std::sqrt(squares / (3.0 * double(a.pixels.size())));
    return e;
}

void expectReported(const std::string& output, const Expected& e, long pixels) {
    EXPECT_NEAR(reported(output, "rmse"), e.rmse, 1e-5 * e.rmse) << output;
    EXPECT_NEAR(reported(output, "psnr"), 20.0 * std::log10(1.0 / e.rmse), 1e-4) << output;
    EXPECT_NEAR(reported(output, "max error"), e.maxError, 1e-5 * e.maxError) << output;
    char counted[64];
    std::snprintf(counted, sizeof counted, "(%ld of %ld)", e.over1, pixels);
    EXPECT_TRUE(contains(output, counted)) << output;
}

Image flat(int width, int height, glm::vec3 value) {
    Image image(width, height);
    for (glm::vec3& p : image.pixels) p = value;
    return image;
}

TEST_F(Compare, PfmMetricsMatchTheirDefinitions) {
    Image a = flat(4, 2, glm::vec3(0.5f));
    Image b = a;
    b.at(1, 0).r = 0.75f;            // 0.25 off: counts as > 1/255
    b.at(3, 1).b = 0.503f;           // 0.003 off: under 1/255
    b.at(0, 1) = glm::vec3(1.5f);    // linear floats compare unclamped: 1.0 off in each channel
    writeImage(path("a.pfm"), a);
    writeImage(path("b.pfm"), b);
    RunResult r = run("compare " + path("a.pfm") + " " + path("b.pfm"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Expected e = expectedFor(a, b, 1.0 / 255.0);
    ASSERT_EQ(e.over1, 2);
    EXPECT_DOUBLE_EQ(e.maxError, 1.0);
    // sqrt((0.25^2 + 0.003^2 + 3 * 1^2) / 24), with 0.503 as the float it is stored as.
    EXPECT_NEAR(e.rmse, std::sqrt((0.0625 + 0.003 * 0.003 + 3.0) / 24.0), 1e-7);
    expectReported(r.output, e, 8);
    EXPECT_TRUE(contains(r.output, "PFM 32-bit linear float vs PFM 32-bit linear float")) << r.output;
}

TEST_F(Compare, PngDifferencesCountInSteps) {
    // Codes as the PNG writer makes them from linear values; one pixel one step off, one four.
    auto linearFor = [](int code) {
        for (float v = 0.0f; v <= 1.0f; v += 1e-5f) {
            if (encodeSrgb8(v) == code) return v;
        }
        return -1.0f;
    };
    const int base = 120;
    Image a = flat(5, 3, glm::vec3(linearFor(base)));
    Image b = a;
    b.at(2, 1).g = linearFor(base + 1);                    // 1/255: not more than 1/255
    b.at(4, 2) = glm::vec3(linearFor(base - 4));            // 4/255 in each channel
    writeImage(path("a.png"), a);
    writeImage(path("b.png"), b);
    RunResult r = run("compare " + path("a.png") + " " + path("b.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Expected from the codes: squares 1 + 3 * 16 steps of 1/255 over 3 * 15 channels.
    Expected e{.rmse = std::sqrt((1.0 + 48.0) / 45.0) / 255.0, .maxError = 4.0 / 255.0, .over1 = 1};
    expectReported(r.output, e, 15);
    EXPECT_TRUE(contains(r.output, "PNG 8-bit sRGB vs PNG 8-bit sRGB")) << r.output;
    // Every one-step difference between neighbouring codes stays uncounted.
    Image ramp(256, 1), stepped(256, 1);
    for (int c = 0; c < 256; ++c) {
        ramp.at(c, 0) = glm::vec3(linearFor(c));
        stepped.at(c, 0) = glm::vec3(linearFor(c == 255 ? 254 : c + 1));
    }
    writeImage(path("ramp.png"), ramp);
    writeImage(path("stepped.png"), stepped);
    r = run("compare " + path("ramp.png") + " " + path("stepped.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "> 1/255     0.0000 % of pixels (0 of 256)")) << r.output;
}

TEST_F(Compare, PngAgainstPfmComparesInTheDisplayEncoding) {
    Image linear(8, 8);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) linear.at(x, y) = glm::vec3(float(x) / 7.0f, float(y) / 7.0f, 0.3f);
    }
    writeImage(path("image.png"), linear);
    writeImage(path("image.pfm"), linear);
    RunResult r = run("compare " + path("image.png") + " " + path("image.pfm"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Only the 8-bit quantisation differs: at most half a step.
    EXPECT_LE(reported(r.output, "max error"), 0.5 / 255.0 + 1e-6) << r.output;
    EXPECT_GT(reported(r.output, "max error"), 0.0) << r.output;
    EXPECT_TRUE(contains(r.output, "(0 of 64)")) << r.output;
    EXPECT_TRUE(contains(r.output, "compared sRGB-encoded")) << r.output;
}

TEST_F(Compare, MaxRmseDecidesTheExitStatus) {
    Image a = flat(2, 2, glm::vec3(0.25f));
    Image b = a;
    b.at(0, 0).r = 0.5f;  // RMSE sqrt(0.0625 / 12) = 0.0722
    writeImage(path("a.pfm"), a);
    writeImage(path("b.pfm"), b);
    RunResult r = run("compare " + path("a.pfm") + " " + path("b.pfm") + " --max-rmse 0.08");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "verdict     RMSE 0.0721688 <= --max-rmse 0.08")) << r.output;
    r = run("compare " + path("a.pfm") + " " + path("b.pfm") + " --max-rmse 0.07");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "is above --max-rmse 0.07")) << r.output;
    r = run("compare " + path("a.pfm") + " " + path("a.pfm") + " --max-rmse 0");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "psnr        inf dB")) << r.output;
    Image nan = a;
    nan.at(1, 1).g = NAN;
    writeImage(path("nan.pfm"), nan);
    r = run("compare " + path("nan.pfm") + " " + path("a.pfm"));
    EXPECT_TRUE(contains(r.output, "non-finite  1 pixels")) << r.output;
}

TEST_F(Compare, HeatMapRunsFromBlackThroughRedAndYellowToWhite) {
    Image a = flat(4, 1, glm::vec3(0.2f));
    Image b = a;
    b.at(1, 0).r = 0.2f + 0.3f / 3.0f;         // a third of the largest difference: red
    b.at(2, 0).g = 0.2f + 0.3f * 2.0f / 3.0f;  // two thirds: yellow
    b.at(3, 0) = glm::vec3(0.5f);              // the largest: white
    writeImage(path("a.pfm"), a);
    writeImage(path("b.pfm"), b);
    RunResult r = run("compare " + path("a.pfm") + " " + path("b.pfm") + " --diff " + path("diff.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "heat map    " + path("diff.png"))) << r.output;
    const StoredImage map = readStoredImage(path("diff.png"));
    const glm::vec3 expected[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
    for (int x = 0; x < 4; ++x) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(map.file.beauty.at(x, 0)[c], expected[x][c], 1.5f / 255.0f) << "pixel " << x << " channel " << c;
    }
}

TEST_F(Compare, RefusesMismatchedUnreadableAndUnknownImages) {
    writeImage(path("small.pfm"), flat(2, 2, glm::vec3(0.5f)));
    writeImage(path("large.png"), flat(3, 2, glm::vec3(0.5f)));
    write("garbage.png", "not a png");
    write("picture.jpg", "");
    const struct {
        std::string arguments, expected;
    } cases[] = {
        {path("small.pfm") + " " + path("large.png"), "small.pfm is 2x2 but " + path("large.png") + " is 3x2: images must have the same size"},
        {path("absent.png") + " " + path("small.pfm"), "absent.png: cannot open image: No such file or directory"},
        {path("garbage.png") + " " + path("small.pfm"), "garbage.png: not a readable PNG file"},
        {path("picture.jpg") + " " + path("small.pfm"), "picture.jpg: cannot read images of type \".jpg\" (expected .exr or .hdr or .pfm or .png)"},
        {path("small.pfm") + " " + path("small.pfm") + " --diff " + path("d.tiff"), "unsupported output format \".tiff\""},
        {path("small.pfm"), "B is required"},
    };
    for (const auto& c : cases) {
        RunResult r = run("compare " + c.arguments);
        EXPECT_EQ(r.exitCode, 1) << c.arguments << ": " << r.output;
        EXPECT_TRUE(contains(r.output, "eclair: error: ")) << c.arguments << ": " << r.output;
        EXPECT_TRUE(contains(r.output, c.expected)) << c.arguments << ": " << r.output;
    }
}

}  // namespace
}  // namespace eclair
