// render_output_test.cpp — what `eclair render` writes: the format by extension, --bit-depth,
// --exposure, --transfer and image.transfer (NFF scenes linear), and the metadata, on scenes
// whose every pixel is the background, so that the expected codes are known exactly.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "io/image_reader.h"

namespace eclair {
namespace {

using test::run;
using test::RunResult;
using RenderOutput = test::ScratchFolderTest;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// 4x3, nothing in view: every pixel is the background, 0.5 grey (sRGB code 188 of 255, linear 128).
std::string greyScene(const std::string& transferKey = "") {
    return R"({"image": {"width": 4, "height": 3)" + transferKey + R"(}, "background": [0.5, 0.5, 0.5]})";
}

const char* kGreyNff = "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 4 3\nb 0.5 0.5 0.5\n";

// Renders `scene` on the CPU reference with `flags` to `out`; the run's result.
RunResult render(const std::string& scene, const std::string& out, const std::string& flags = "") {
    return run("render " + scene + " --backend cpu -q -o " + out + " " + flags);
}

// The first pixel's red channel as a code of `bits` bits.
long firstCode(const StoredImage& s) {
    return std::lround(double(s.file.beauty.pixels.at(0).r) * (std::ldexp(1.0, s.bitsPerChannel) - 1.0));
}

TEST_F(RenderOutput, JsonScenesAreSrgbAndNffScenesLinearByDefault) {
    const std::string json = write("grey.json", greyScene());
    const std::string nff = write("grey.nff", kGreyNff);
    ASSERT_EQ(render(json, path("json.png")).exitCode, 0);
    ASSERT_EQ(render(nff, path("nff.png")).exitCode, 0);
    const StoredImage fromJson = readStoredImage(path("json.png"));
    const StoredImage fromNff = readStoredImage(path("nff.png"));
    EXPECT_EQ(fromJson.encoding, PixelEncoding::Display);
    EXPECT_EQ(firstCode(fromJson), 188);  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
    EXPECT_EQ(fromNff.encoding, PixelEncoding::Linear);
    EXPECT_EQ(firstCode(fromNff), 128);   // 127.5 rounds up
    EXPECT_EQ(fromNff.file.metadata.get("eclair.transfer"), "linear");
}

TEST_F(RenderOutput, TransferFlagOverridesTheSceneAndImageTransferIsRead) {
    const std::string linear = write("linear.json", greyScene(R"(, "transfer": "linear")"));
    const std::string nff = write("grey.nff", kGreyNff);
    ASSERT_EQ(render(linear, path("a.png")).exitCode, 0);
    ASSERT_EQ(render(nff, path("b.png"), "--transfer srgb").exitCode, 0);
    EXPECT_EQ(firstCode(readStoredImage(path("a.png"))), 128);
    EXPECT_EQ(firstCode(readStoredImage(path("b.png"))), 188);
    const std::string bad = write("bad.json", greyScene(R"(, "transfer": "gamma22")"));
    RunResult r = render(bad, path("c.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "image.transfer: unknown transfer \"gamma22\" (expected srgb or linear)")) << r.output;
    EXPECT_FALSE(std::filesystem::exists(path("c.png")));
}

TEST_F(RenderOutput, BitDepthFollowsTheFormatAndIsRefusedWhereItDoesNotExist) {
    const std::string scene = write("grey.json", greyScene());
    ASSERT_EQ(render(scene, path("a.png"), "--bit-depth 16").exitCode, 0);
    const StoredImage png = readStoredImage(path("a.png"));
    EXPECT_EQ(png.bitsPerChannel, 16);
    EXPECT_EQ(firstCode(png), 48192);  // 0.735357 * 65535
    ASSERT_EQ(render(scene, path("half.exr")).exitCode, 0);
    ASSERT_EQ(render(scene, path("float.exr"), "--bit-depth 32").exitCode, 0);
    EXPECT_EQ(readStoredImage(path("half.exr")).bitsPerChannel, 16);
    EXPECT_EQ(readStoredImage(path("float.exr")).bitsPerChannel, 32);
    const struct {
        std::string out, flags, message;
    } refused[] = {
        {"b.png", "--bit-depth 32", "--bit-depth 32: " + path("b.png") + ": PNG files hold 8 or 16 bits per channel"},
        {"b.exr", "--bit-depth 8", "EXR files hold 16-bit half or 32-bit float channels"},
        {"b.pfm", "--bit-depth 16", "PFM files hold 32-bit floats"},
        {"b.hdr", "--bit-depth 32", "HDR files are RGBE"},
        {"b.png", "--bit-depth 12", "--bit-depth"},
        {"b.exr", "--transfer srgb", "--transfer srgb: " + path("b.exr") + ": float formats store linear values"},
    };
    for (const auto& c : refused) {
        RunResult r = render(scene, path(c.out), c.flags);
        EXPECT_EQ(r.exitCode, 1) << c.flags << ": " << r.output;
        EXPECT_TRUE(contains(r.output, c.message)) << c.flags << ": " << r.output;
        EXPECT_FALSE(std::filesystem::exists(path(c.out))) << c.flags;
    }
}

TEST_F(RenderOutput, ExposureMultipliesByTwoToTheEvBeforeTheTransfer) {
    const std::string scene = write("grey.json", greyScene());
    ASSERT_EQ(render(scene, path("a.pfm"), "--exposure -1").exitCode, 0);
    ASSERT_EQ(render(scene, path("a.hdr"), "--exposure 1").exitCode, 0);
    ASSERT_EQ(render(scene, path("a.png"), "--exposure -1").exitCode, 0);
    EXPECT_EQ(readImageFile(path("a.pfm")).beauty.pixels.at(0), glm::vec3(0.25f));
    EXPECT_EQ(readImageFile(path("a.hdr")).beauty.pixels.at(0), glm::vec3(1.0f));  // RGBE holds 1 exactly
    EXPECT_EQ(firstCode(readStoredImage(path("a.png"))), 137);  // sRGB of 0.25: 0.5371 * 255
}

TEST_F(RenderOutput, PngAndExrCarryTheRenderMetadata) {
    const std::string scene = write("grey.json", greyScene());
    ASSERT_EQ(render(scene, path("a.exr"), "--aa uniform --spp 4 --seed 3").exitCode, 0);
    ASSERT_EQ(render(scene, path("a.png")).exitCode, 0);
    for (const std::string name : {"a.exr", "a.png"}) {
        const ImageMetadata m = readImageFile(path(name)).metadata;
        EXPECT_EQ(m.get("Software"), std::string("Eclair ") + ECLAIR_VERSION) << name;
        EXPECT_EQ(m.get("eclair.version"), ECLAIR_VERSION) << name;
        EXPECT_EQ(m.get("eclair.scene"), scene) << name;
        EXPECT_EQ(m.get("eclair.backend"), "cpu") << name;
        EXPECT_TRUE(contains(m.get("eclair.device").value_or(""), "CPU reference")) << name;
        EXPECT_EQ(m.get("eclair.size"), "4x3") << name;
        EXPECT_TRUE(m.get("eclair.render_seconds").has_value()) << name;
        EXPECT_EQ(m.get("eclair.rays.shadow"), "0") << name;  // no lights
        EXPECT_EQ(m.get("eclair.exposure"), "0") << name;
    }
    const ImageMetadata exr = readImageFile(path("a.exr")).metadata;
    EXPECT_EQ(exr.get("eclair.aa"), "uniform, spp 4, seed 3");
    EXPECT_EQ(exr.get("eclair.spp"), "4");
    EXPECT_EQ(exr.get("eclair.rays.camera"), "48");
    EXPECT_EQ(exr.get("eclair.rays.total"), "48");
    EXPECT_FALSE(exr.get("eclair.transfer").has_value());  // EXR is linear
    const ImageMetadata png = readImageFile(path("a.png")).metadata;
    EXPECT_EQ(png.get("eclair.aa"), "none");
    EXPECT_EQ(png.get("eclair.spp"), "1");
    EXPECT_EQ(png.get("eclair.rays.camera"), "12");
    EXPECT_EQ(png.get("eclair.transfer"), "srgb");
}

TEST_F(RenderOutput, CompareAsStoredComparesCodesWhateverTheTransfers) {
    const std::string scene = write("grey.json", greyScene());
    ASSERT_EQ(render(scene, path("srgb.png")).exitCode, 0);
    ASSERT_EQ(render(scene, path("linear.png"), "--transfer linear").exitCode, 0);
    // Colour-managed: the linear file's 128 is sRGB-encoded to 188.00x before the comparison.
    RunResult managed = run("compare " + path("linear.png") + " " + path("srgb.png"));
    ASSERT_EQ(managed.exitCode, 0) << managed.output;
    EXPECT_TRUE(contains(managed.output, "> 1/255     0.0000 %")) << managed.output;
    RunResult stored = run("compare " + path("linear.png") + " " + path("srgb.png") + " --as-stored");
    ASSERT_EQ(stored.exitCode, 0) << stored.output;
    EXPECT_TRUE(contains(stored.output, "max error   0.235294 (60/255)")) << stored.output;  // 188 - 128
    EXPECT_TRUE(contains(stored.output, "as stored (--as-stored: the transfers differ)")) << stored.output;
}

}  // namespace
}  // namespace eclair
