// image_file_test.cpp — writeImageFile and readImageFile: PNG 8/16 within half a step of the
// transfer, EXR float exact and half exact on half values, PFM exact, metadata and layers read
// back, the sRGB or gAMA chunk in the bytes, the exposure, and bad layers or keys refused.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>

#include <unistd.h>

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include "io/image_io.h"
#include "io/image_reader.h"
#include "scene/errors.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("eclair_image_file_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }

private:
    fs::path dir_;
};

// A seeded random image: values over [-0.25, 1.25] so that both clamps are exercised.
Image randomImage(int width, int height, unsigned seed) {
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(-0.25f, 1.25f);
    Image image(width, height);
    for (glm::vec3& p : image.pixels) p = {value(rng), value(rng), value(rng)};
    return image;
}

ImageMetadata sampleMetadata() {
    ImageMetadata m;
    m.set("eclair.version", "0.4.0");
    m.set("eclair.scene", "scenes/showcase.json");
    m.set("eclair.note", "two lines\nand \xC3\xA9t\xC3\xA9 (UTF-8)");  // not ASCII: PNG iTXt
    return m;
}

std::vector<std::uint8_t> bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The chunk types of a PNG file, read from its bytes here (not through libpng).
std::vector<std::string> chunkTypes(const std::vector<std::uint8_t>& png, std::vector<std::uint8_t>* gamma = nullptr) {
    std::vector<std::string> types;
    for (std::size_t at = 8; at + 8 <= png.size();) {
        const std::uint32_t length = std::uint32_t(png[at]) << 24 | std::uint32_t(png[at + 1]) << 16 | std::uint32_t(png[at + 2]) << 8 | png[at + 3];
        const std::string type(png.begin() + std::ptrdiff_t(at + 4), png.begin() + std::ptrdiff_t(at + 8));
        if (type == "gAMA" && gamma) gamma->assign(png.begin() + std::ptrdiff_t(at + 8), png.begin() + std::ptrdiff_t(at + 12));
        types.push_back(type);
        at += 12 + length;
    }
    return types;
}

bool has(const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

// Each stored PNG code is the transfer's encoding of the clamped value to within half a step.
void expectPngWithinHalfAStep(const Image& written, const StoredImage& stored, int bits, Transfer transfer) {
    const double maximum = std::ldexp(1.0, bits) - 1.0;
    ASSERT_EQ(stored.file.beauty.width, written.width);
    ASSERT_EQ(stored.file.beauty.height, written.height);
    for (std::size_t i = 0; i < written.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double v = std::clamp(double(written.pixels[i][c]), 0.0, 1.0);
            const double exact = transfer == Transfer::Srgb ? linearToSrgb(v) : v;
            const double code = double(stored.file.beauty.pixels[i][c]) * maximum;
            ASSERT_NEAR(code, std::round(code), 1e-2) << "not an integer code";  // float code / 65535
            ASSERT_LE(std::abs(code - exact * maximum), 0.5 + 1e-4) << "pixel " << i << " channel " << c << " value " << v;
        }
    }
}

TEST_F(ImageFiles, PngEightBitSrgbRoundTripsWithinHalfAStepWithItsMetadata) {
    const Image image = randomImage(17, 9, 1401);
    writeImageFile(path("a.png"), {.beauty = image, .metadata = sampleMetadata()}, {});
    const StoredImage stored = readStoredImage(path("a.png"));
    EXPECT_EQ(stored.bitsPerChannel, 8);
    EXPECT_EQ(stored.encoding, PixelEncoding::Display);
    expectPngWithinHalfAStep(image, stored, 8, Transfer::Srgb);
    EXPECT_EQ(stored.file.metadata.entries, sampleMetadata().entries);
    // readImageFile undoes the transfer: the linear value of the stored code.
    const ImageFile linear = readImageFile(path("a.png"));
    EXPECT_FLOAT_EQ(linear.beauty.pixels[5].y, srgbToLinear(stored.file.beauty.pixels[5].y));
}

TEST_F(ImageFiles, PngSixteenBitRoundTripsWithinHalfAStep) {
    const Image image = randomImage(23, 11, 1402);
    writeImageFile(path("a.png"), {.beauty = image}, {.pngBits = 16});
    const StoredImage stored = readStoredImage(path("a.png"));
    EXPECT_EQ(stored.bitsPerChannel, 16);
    expectPngWithinHalfAStep(image, stored, 16, Transfer::Srgb);
}

TEST_F(ImageFiles, LinearPngRoundTripsWithinHalfAStepAndReadsBackAsLinear) {
    const Image image = randomImage(8, 8, 1403);
    writeImageFile(path("a.png"), {.beauty = image}, {.pngBits = 16, .transfer = Transfer::Linear});
    const StoredImage stored = readStoredImage(path("a.png"));
    EXPECT_EQ(stored.encoding, PixelEncoding::Linear);
    expectPngWithinHalfAStep(image, stored, 16, Transfer::Linear);
    EXPECT_EQ(readImageFile(path("a.png")).beauty.pixels, stored.file.beauty.pixels);
}

TEST_F(ImageFiles, PngCarriesTheSrgbChunkOrGammaOneForLinear) {
    writeImageFile(path("srgb.png"), {.beauty = Image(2, 2)}, {});
    writeImageFile(path("linear.png"), {.beauty = Image(2, 2)}, {.transfer = Transfer::Linear});
    const std::vector<std::string> srgb = chunkTypes(bytesOf(path("srgb.png")));
    EXPECT_TRUE(has(srgb, "sRGB"));
    std::vector<std::uint8_t> gamma;
    const std::vector<std::string> linear = chunkTypes(bytesOf(path("linear.png")), &gamma);
    EXPECT_FALSE(has(linear, "sRGB"));
    EXPECT_TRUE(has(linear, "cHRM"));
    EXPECT_EQ(gamma, (std::vector<std::uint8_t>{0x00, 0x01, 0x86, 0xA0}));  // 100000: gamma 1.0
}

TEST_F(ImageFiles, PngMetadataIsTextChunksAndNonAsciiIsInternational) {
    writeImageFile(path("a.png"), {.beauty = Image(1, 1), .metadata = sampleMetadata()}, {});
    const std::vector<std::string> types = chunkTypes(bytesOf(path("a.png")));
    EXPECT_EQ(std::count(types.begin(), types.end(), "tEXt"), 2);
    EXPECT_EQ(std::count(types.begin(), types.end(), "iTXt"), 1);
}

TEST_F(ImageFiles, ExrFloatRoundTripsExactlyWithLayersAndMetadata) {
    ImageFile file{.beauty = randomImage(5, 3, 1404), .metadata = sampleMetadata()};
    file.beauty.at(0, 0) = {1e6f, -3.5f, 1e-7f};  // unclamped
    ImageLayer normal{.name = "normal", .channels = 3};
    ImageLayer depth{.name = "depth", .channels = 1};
    for (int i = 0; i < 15; ++i) {
        depth.values.push_back(0.5f + float(i) * 1.25f);
        for (int c = 0; c < 3; ++c) normal.values.push_back(float(c) - float(i) / 7.0f);
    }
    file.layers = {normal, depth};
    writeImageFile(path("a.exr"), file, {.exrPixels = ExrPixels::Float});
    const StoredImage stored = readStoredImage(path("a.exr"));
    EXPECT_EQ(stored.bitsPerChannel, 32);
    const ImageFile& back = stored.file;
    EXPECT_EQ(back.beauty.width, 5);
    EXPECT_EQ(back.beauty.pixels, file.beauty.pixels);
    ASSERT_EQ(back.layers.size(), 2u);  // in name order
    EXPECT_EQ(back.layers[0].name, "depth");
    EXPECT_EQ(back.layers[0].channels, 1);
    EXPECT_EQ(back.layers[0].values, depth.values);
    EXPECT_EQ(back.layers[1].name, "normal");
    EXPECT_EQ(back.layers[1].channels, 3);
    EXPECT_EQ(back.layers[1].values, normal.values);
    for (const auto& [key, value] : sampleMetadata().entries) EXPECT_EQ(back.metadata.get(key), value) << key;
}

TEST_F(ImageFiles, ExrHalfStoresHalfValuesExactly) {
    Image image(3, 1);
    image.at(0, 0) = {0.5f, 1.5f, -2.0f};
    image.at(1, 0) = {0.0009765625f, 1024.0f, 0.125f};  // 2^-10, 2^10, 2^-3
    image.at(2, 0) = {0.1f, 0.2f, 0.3f};                // not halves: nearest half
    writeImageFile(path("a.exr"), {.beauty = image}, {.exrPixels = ExrPixels::Half});
    const StoredImage stored = readStoredImage(path("a.exr"));
    EXPECT_EQ(stored.bitsPerChannel, 16);
    EXPECT_EQ(stored.file.beauty.at(0, 0), image.at(0, 0));
    EXPECT_EQ(stored.file.beauty.at(1, 0), image.at(1, 0));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(stored.file.beauty.at(2, 0)[c], image.at(2, 0)[c], image.at(2, 0)[c] / 2048.0f);
    EXPECT_GT(std::abs(stored.file.beauty.at(2, 0).x - 0.1f), 0.0f);  // really half
}

TEST_F(ImageFiles, HdrRoundTripsWithinRgbePrecisionAndWritesNegativesAsZero) {
    const Image image = randomImage(12, 5, 1409);
    writeImageFile(path("a.hdr"), {.beauty = image, .metadata = sampleMetadata()}, {});
    const ImageFile back = readImageFile(path("a.hdr"));
    ASSERT_EQ(back.beauty.width, 12);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const glm::vec3 written = glm::max(image.pixels[i], glm::vec3(0.0f));
        const float largest = std::max({written.x, written.y, written.z});
        for (int c = 0; c < 3; ++c) {
            // One shared exponent, 8-bit mantissas: within 2^-7 of the largest channel.
            ASSERT_NEAR(back.beauty.pixels[i][c], written[c], largest / 128.0f) << "pixel " << i << " channel " << c;
        }
    }
    EXPECT_TRUE(back.metadata.entries.empty());
}

TEST_F(ImageFiles, PfmRoundTripsExactlyAndHoldsNoMetadata) {
    const Image image = randomImage(4, 6, 1405);
    writeImageFile(path("a.pfm"), {.beauty = image, .metadata = sampleMetadata()}, {});
    const ImageFile back = readImageFile(path("a.pfm"));
    EXPECT_EQ(back.beauty.pixels, image.pixels);
    EXPECT_TRUE(back.metadata.entries.empty());
}

TEST_F(ImageFiles, ExposureMultipliesTheBeautyByTwoToTheEv) {
    Image image(2, 1);
    image.at(0, 0) = {0.25f, 1.0f, 3.0f};
    image.at(1, 0) = {-1.0f, 0.0f, 0.1f};
    ImageLayer depth{.name = "depth", .channels = 1, .values = {2.0f, 4.0f}};
    writeImageFile(path("up.exr"), {.beauty = image, .layers = {depth}}, {.exrPixels = ExrPixels::Float, .exposure = 1.5});
    writeImageFile(path("down.pfm"), {.beauty = image}, {.exposure = -2.0});
    const ImageFile up = readImageFile(path("up.exr"));
    const ImageFile down = readImageFile(path("down.pfm"));
    for (std::size_t i = 0; i < 2; ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_FLOAT_EQ(up.beauty.pixels[i][c], image.pixels[i][c] * std::exp2(1.5f));
            EXPECT_EQ(down.beauty.pixels[i][c], image.pixels[i][c] * 0.25f);  // exact: a power of two
        }
    }
    EXPECT_EQ(up.layers.at(0).values, depth.values);  // layers are not exposed
}

TEST_F(ImageFiles, PngAndPfmLayersGoToFilesBesideTheBeauty) {
    ImageLayer depth{.name = "depth", .channels = 1, .values = {0.0f, 0.25f, 1.0f, 0.5f}};
    ImageLayer albedo{.name = "albedo", .channels = 3, .values = std::vector<float>(12, 0.5f)};
    writeImageFile(path("out.png"), {.beauty = Image(2, 2), .layers = {depth, albedo}}, {.transfer = Transfer::Linear});
    writeImageFile(path("out.pfm"), {.beauty = Image(2, 2), .layers = {depth}}, {});
    EXPECT_EQ(names(), (std::vector<std::string>{"out.albedo.png", "out.depth.pfm", "out.depth.png", "out.pfm", "out.png"}));
    const StoredImage grey = readStoredImage(path("out.depth.png"));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(grey.file.beauty.pixels[std::size_t(i)].g, depth.values[std::size_t(i)], 0.5 / 255.0 + 1e-6);
    EXPECT_EQ(readImageFile(path("out.depth.pfm")).beauty.at(1, 0), glm::vec3(0.25f));
}

TEST_F(ImageFiles, BadLayersAndMetadataKeysAreClearErrorsAndWriteNothing) {
    auto expectError = [&](const std::string& name, const ImageFile& file, const std::string& message) {
        try {
            writeImageFile(path(name), file, {});
            ADD_FAILURE() << "expected SceneError for " << message;
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find(path(name) + ": " + message), std::string::npos) << e.what();
        }
    };
    const Image image(2, 1);
    expectError("a.exr", {.beauty = image, .layers = {{.name = "uv", .channels = 2, .values = {0, 0, 0, 0}}}},
                "layer \"uv\" has 2 channels (expected 1 or 3)");
    expectError("a.exr", {.beauty = image, .layers = {{.name = "depth", .channels = 1, .values = {0}}}},
                "layer \"depth\" holds 1 values (expected 2)");
    expectError("a.png", {.beauty = image, .layers = {{.name = "a/b", .channels = 1, .values = {0, 0}}}}, "layer \"a/b\"");
    ImageFile channels{.beauty = image};
    channels.metadata.set("channels", "RGB");
    expectError("a.exr", channels, "metadata key \"channels\" cannot be an EXR attribute");
    ImageFile longKey{.beauty = image};
    longKey.metadata.set(std::string(80, 'k'), "v");
    expectError("a.png", longKey, "metadata key \"" + std::string(80, 'k') + "\" cannot be a PNG keyword");
    EXPECT_TRUE(names().empty());
}

TEST_F(ImageFiles, CorruptFilesAreClearErrorsNamingTheFile) {
    writeImageFile(path("a.exr"), {.beauty = randomImage(8, 8, 1406)}, {});
    writeImageFile(path("a.png"), {.beauty = randomImage(8, 8, 1407)}, {});
    writeImageFile(path("a.hdr"), {.beauty = randomImage(8, 8, 1408)}, {});  // run-length lines
    for (const std::string name : {"a.exr", "a.png", "a.hdr"}) {
        std::vector<std::uint8_t> bytes = bytesOf(path(name));
        bytes.resize(bytes.size() / 2);
        std::ofstream(path("cut_" + name), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        try {
            readImageFile(path("cut_" + name));
            ADD_FAILURE() << "expected SceneError for " << name;
        } catch (const SceneError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path("cut_" + name) + ": not a readable", 0), 0u) << e.what();
        }
    }
}

}  // namespace
}  // namespace eclair
