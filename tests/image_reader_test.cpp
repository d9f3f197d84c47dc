// image_reader_test.cpp — the readers on files made here byte by byte from the format specs (not
// by Eclair's writers): PNGs (16-bit grey; 8-bit RGB with gAMA 1.0 and tEXt), an uncompressed
// scanline OpenEXR with a half layer and a string attribute, a flat Radiance RGBE file and a
// PFM; and `eclair compare` between them.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "io/image_reader.h"
#include "scene/errors.h"

namespace eclair {
namespace {

using test::run;
using test::RunResult;
using HandMadeImages = test::ScratchFolderTest;

using Bytes = std::vector<std::uint8_t>;

void little32(Bytes& out, std::uint32_t v) {
    for (int s = 0; s < 32; s += 8) out.push_back(std::uint8_t(v >> s));
}
void little64(Bytes& out, std::uint64_t v) {
    for (int s = 0; s < 64; s += 8) out.push_back(std::uint8_t(v >> s));
}
void floatBits(Bytes& out, float f) {
    std::uint32_t v;
    std::memcpy(&v, &f, 4);
    little32(out, v);
}
void text(Bytes& out, const std::string& s) {
    out.insert(out.end(), s.begin(), s.end());
    out.push_back(0);
}
void attribute(Bytes& out, const std::string& name, const std::string& type, const Bytes& value) {
    text(out, name);
    text(out, type);
    little32(out, std::uint32_t(value.size()));
    out.insert(out.end(), value.begin(), value.end());
}

// A 2x1 EXR, no compression: R, G, B as float, depth.Y as half, and the attribute eclair.note.
// Pixels (1, 0.5, 0.25) and (1.5, 2, 3.5); depth 2 and 0.5 (halves 0x4000 and 0x3800).
Bytes handMadeExr() {
    Bytes exr{0x76, 0x2f, 0x31, 0x01};
    little32(exr, 2);  // version 2, single-part scanline
    Bytes channels;
    for (const auto& [name, type] : std::vector<std::pair<std::string, int>>{{"B", 2}, {"G", 2}, {"R", 2}, {"depth.Y", 1}}) {
        text(channels, name);
        little32(channels, std::uint32_t(type));
        little32(channels, 0);  // pLinear and reserved
        little32(channels, 1);  // x sampling
        little32(channels, 1);  // y sampling
    }
    channels.push_back(0);
    attribute(exr, "channels", "chlist", channels);
    attribute(exr, "compression", "compression", {0});
    Bytes box;
    for (std::uint32_t v : {0u, 0u, 1u, 0u}) little32(box, v);
    attribute(exr, "dataWindow", "box2i", box);
    attribute(exr, "displayWindow", "box2i", box);
    const std::string note = "made by hand";
    attribute(exr, "eclair.note", "string", Bytes(note.begin(), note.end()));
    attribute(exr, "lineOrder", "lineOrder", {0});
    Bytes one, centre;
    floatBits(one, 1.0f);
    floatBits(centre, 0.0f);
    floatBits(centre, 0.0f);
    attribute(exr, "pixelAspectRatio", "float", one);
    attribute(exr, "screenWindowCenter", "v2f", centre);
    attribute(exr, "screenWindowWidth", "float", one);
    exr.push_back(0);  // end of header
    little64(exr, exr.size() + 8);  // the offset table: one scanline, right after it
    Bytes line;
    for (float v : {0.25f, 3.5f}) floatBits(line, v);  // B
    for (float v : {0.5f, 2.0f}) floatBits(line, v);   // G
    for (float v : {1.0f, 1.5f}) floatBits(line, v);   // R
    line.insert(line.end(), {0x00, 0x40, 0x00, 0x38}); // depth.Y: halves 2 and 0.5, little-endian
    little32(exr, 0);  // y
    little32(exr, std::uint32_t(line.size()));
    exr.insert(exr.end(), line.begin(), line.end());
    return exr;
}

// A 2x1 Radiance file, flat RGBE (under 8 pixels wide, so no run-length scanlines): stb decodes
// m * 2^(e - 136), so (128, 64, 32, 129) is (1, 0.5, 0.25) and (96, 128, 192, 130) is (1.5, 2, 3).
Bytes handMadeHdr() {
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n";
    Bytes hdr;
    for (char c : header) hdr.push_back(std::uint8_t(c));
    for (int b : {128, 64, 32, 129, 96, 128, 192, 130}) hdr.push_back(std::uint8_t(b));
    return hdr;
}

// The same two pixels as the EXR, as a PFM (bottom row first; one row).
Bytes handMadePfm() {
    const std::string header = "PF\n2 1\n-1.0\n";
    Bytes pfm(header.begin(), header.end());
    for (float v : {1.0f, 0.5f, 0.25f, 1.5f, 2.0f, 3.5f}) floatBits(pfm, v);
    return pfm;
}

void big32(Bytes& out, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(v >> s));
}

// A PNG made by hand: signature, IHDR, the `extra` chunks, one IDAT (a stored deflate block of
// `raw`, the filtered scanlines), IEND; the chunk CRCs and the Adler-32 are computed here.
Bytes handMadePng(std::uint32_t width, std::uint32_t height, std::uint8_t bits, std::uint8_t colourType, const Bytes& raw,
                  const std::vector<std::pair<std::string, Bytes>>& extra = {}) {
    auto crc = [](const Bytes& bytes) {
        std::uint32_t c = 0xFFFFFFFFu;
        for (std::uint8_t b : bytes) {
            c ^= b;
            for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
        }
        return c ^ 0xFFFFFFFFu;
    };
    Bytes png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    auto chunk = [&](const std::string& type, const Bytes& data) {
        big32(png, std::uint32_t(data.size()));
        Bytes typed(type.begin(), type.end());
        typed.insert(typed.end(), data.begin(), data.end());
        png.insert(png.end(), typed.begin(), typed.end());
        big32(png, crc(typed));
    };
    Bytes header;
    big32(header, width);
    big32(header, height);
    for (std::uint8_t b : {bits, colourType, std::uint8_t(0), std::uint8_t(0), std::uint8_t(0)}) header.push_back(b);  // no interlace
    chunk("IHDR", header);
    for (const auto& [type, data] : extra) chunk(type, data);
    std::uint32_t s1 = 1, s2 = 0;
    for (std::uint8_t b : raw) {
        s1 = (s1 + b) % 65521u;
        s2 = (s2 + s1) % 65521u;
    }
    Bytes zlib{0x78, 0x01, 0x01, std::uint8_t(raw.size()), std::uint8_t(raw.size() >> 8), std::uint8_t(~raw.size()),
               std::uint8_t(~raw.size() >> 8)};
    zlib.insert(zlib.end(), raw.begin(), raw.end());
    big32(zlib, (s2 << 16) | s1);
    chunk("IDAT", zlib);
    chunk("IEND", {});
    return png;
}

std::string save(const std::string& path, const Bytes& bytes) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return path;
}

TEST_F(HandMadeImages, SixteenBitGreyPngReadsAsSrgbCodes) {
    // Moved from compare_test.cpp (ImageReader.ReadsSixteenBitAndGreyPngs): pixels 0x0000, 0xFFFF.
    const StoredImage read = readStoredImage(save(path("grey16.png"), handMadePng(2, 1, 16, 0, {0, 0x00, 0x00, 0xFF, 0xFF})));
    EXPECT_EQ(read.bitsPerChannel, 16);
    EXPECT_EQ(read.encoding, PixelEncoding::Display);
    ASSERT_EQ(read.file.beauty.width, 2);
    EXPECT_EQ(read.file.beauty.at(0, 0), glm::vec3(0.0f));
    EXPECT_EQ(read.file.beauty.at(1, 0), glm::vec3(1.0f));
}

TEST_F(HandMadeImages, EightBitPngWithGammaOneReadsLinearWithItsText) {
    Bytes gamma;
    big32(gamma, 100000);
    const std::string text = std::string("Title") + '\0' + "by hand";
    const Bytes png = handMadePng(2, 1, 8, 2, {0, 51, 102, 255, 0, 128, 1},  // filter none, RGB RGB
                                  {{"gAMA", gamma}, {"tEXt", Bytes(text.begin(), text.end())}});
    const StoredImage read = readStoredImage(save(path("linear8.png"), png));
    EXPECT_EQ(read.bitsPerChannel, 8);
    EXPECT_EQ(read.encoding, PixelEncoding::Linear);
    ASSERT_EQ(read.file.beauty.width, 2);
    EXPECT_EQ(read.file.beauty.at(0, 0), glm::vec3(0.2f, 0.4f, 1.0f));  // 51, 102, 255 over 255
    EXPECT_EQ(read.file.beauty.at(1, 0), glm::vec3(0.0f, 128.0f / 255.0f, 1.0f / 255.0f));
    EXPECT_EQ(read.file.metadata.get("Title"), "by hand");
    EXPECT_EQ(readImageFile(path("linear8.png")).beauty.at(0, 0), glm::vec3(0.2f, 0.4f, 1.0f));  // no transfer to undo
}

TEST_F(HandMadeImages, ExrReadsItsChannelsHalfLayerAndStringAttribute) {
    const ImageFile file = readImageFile(save(path("a.exr"), handMadeExr()));
    ASSERT_EQ(file.beauty.width, 2);
    ASSERT_EQ(file.beauty.height, 1);
    EXPECT_EQ(file.beauty.at(0, 0), glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_EQ(file.beauty.at(1, 0), glm::vec3(1.5f, 2.0f, 3.5f));
    ASSERT_EQ(file.layers.size(), 1u);
    EXPECT_EQ(file.layers[0].name, "depth");
    EXPECT_EQ(file.layers[0].channels, 1);
    EXPECT_EQ(file.layers[0].values, (std::vector<float>{2.0f, 0.5f}));
    EXPECT_EQ(file.metadata.get("eclair.note"), "made by hand");
    EXPECT_EQ(readStoredImage(path("a.exr")).bitsPerChannel, 32);
}

TEST_F(HandMadeImages, HdrDecodesRgbeExactly) {
    const StoredImage stored = readStoredImage(save(path("a.hdr"), handMadeHdr()));
    EXPECT_EQ(stored.format, "HDR");
    EXPECT_EQ(stored.encoding, PixelEncoding::Linear);
    ASSERT_EQ(stored.file.beauty.width, 2);
    EXPECT_EQ(stored.file.beauty.at(0, 0), glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_EQ(stored.file.beauty.at(1, 0), glm::vec3(1.5f, 2.0f, 3.0f));
}

TEST_F(HandMadeImages, TruncatedExrAndHdrAreErrorsNamingTheFile) {
    for (const auto& [name, bytes] : std::vector<std::pair<std::string, Bytes>>{{"cut.exr", handMadeExr()}, {"cut.hdr", handMadeHdr()}}) {
        Bytes cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() - 5));
        try {
            readImageFile(save(path(name), cut));
            ADD_FAILURE() << "expected SceneError for " << name;
        } catch (const SceneError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path(name) + ": not a readable", 0), 0u) << e.what();
        }
    }
}

TEST_F(HandMadeImages, CompareReadsExrHdrAndPfmWithTheirExactDifference) {
    const std::string exr = save(path("a.exr"), handMadeExr());
    const std::string hdr = save(path("a.hdr"), handMadeHdr());
    const std::string pfm = save(path("a.pfm"), handMadePfm());
    RunResult same = run("compare " + exr + " " + pfm + " --max-rmse 0");
    EXPECT_EQ(same.exitCode, 0) << same.output;
    EXPECT_NE(same.output.find("rmse        0\n"), std::string::npos) << same.output;
    EXPECT_NE(same.output.find("EXR 32-bit linear float vs PFM 32-bit linear float"), std::string::npos) << same.output;
    // One channel of six is 0.5 off: RMSE sqrt(0.25 / 6).
    RunResult off = run("compare " + hdr + " " + exr);
    ASSERT_EQ(off.exitCode, 0) << off.output;
    EXPECT_NE(off.output.find("rmse        0.204124\n"), std::string::npos) << off.output;
    EXPECT_NE(off.output.find("max error   0.5 "), std::string::npos) << off.output;
    EXPECT_NE(off.output.find("(1 of 2)"), std::string::npos) << off.output;
}

}  // namespace
}  // namespace eclair
