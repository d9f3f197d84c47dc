// render_window_test.cpp — farm pieces: crop windows and K/N row bands, each piece bit-identical
// to the same pixels of the full render on both backends and in every antialiasing mode
// (adaptive refinement over the window and its halo), and `eclair merge` putting pieces together
// with its checks for scene, settings, size, overlaps and uncovered pixels.
#include <cstring>
#include <iostream>

#include <gtest/gtest.h>

#include "app/merge_command.h"
#include "cpu/cpu_renderer.h"
#include "io/image_io.h"
#include "io/piece_file.h"
#include "io/scene_loader.h"
#include "scene/errors.h"
#include "scene/piece_position.h"
#include "scene/pixel_window.h"
#include "scene/thin_features.h"
#include "binary_runner.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

Image cropOf(const Image& full, const PixelWindow& w) {
    Image piece(w.width(), w.height());
    for (int y = w.y0; y < w.y1; ++y) {
        for (int x = w.x0; x < w.x1; ++x) piece.at(x - w.x0, y - w.y0) = full.at(x, y);
    }
    return piece;
}

// "" when the two images hold the same bytes, else where they first differ.
std::string byteDifference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) return "sizes differ";
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            if (std::memcmp(&a.at(x, y), &b.at(x, y), sizeof(glm::vec3)) != 0) {
                return "first differs at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
            }
        }
    }
    return "";
}

TEST(PixelWindow, CropIsCheckedAgainstTheImageAndNamesTheFlag) {
    EXPECT_EQ(parseCropWindow("0,0,64,48", 64, 48), (PixelWindow{0, 0, 64, 48}));
    EXPECT_EQ(parseCropWindow("3,5,10,6", 64, 48), (PixelWindow{3, 5, 10, 6}));
    for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "a,0,4,4", "0,0,4,4x", "-1,0,4,4", "4,0,4,4", "0,5,4,4",
                            "0,0,65,4", "0,0,4,49", "0,,4,4"}) {
        try {
            parseCropWindow(bad, 64, 48);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const SceneError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("--crop " + std::string(bad) + ": ", 0), 0u) << e.what();
        }
    }
}

TEST(PixelWindow, TilePiecesAreRowBandsCoveringEveryRowOnce) {
    for (int n = 1; n <= 37; ++n) {
        int next = 0;
        for (int k = 1; k <= n; ++k) {
            const PixelWindow w = tilePieceWindow(k, n, 20, 37);
            EXPECT_EQ(w.x0, 0);
            EXPECT_EQ(w.x1, 20);
            EXPECT_EQ(w.y0, next) << k << "/" << n;
            EXPECT_GT(w.y1, w.y0) << k << "/" << n;
            next = w.y1;
        }
        EXPECT_EQ(next, 37) << n;
    }
    EXPECT_THROW(tilePieceWindow(0, 4, 20, 37), SceneError);
    EXPECT_THROW(tilePieceWindow(5, 4, 20, 37), SceneError);
    EXPECT_THROW(tilePieceWindow(1, 38, 20, 37), SceneError);
}

struct WindowCase {
    Backend backend;
    AaMode mode;
};

class PieceIdentity : public ::testing::TestWithParam<WindowCase> {};

// The showcase (mirror, glass, shadows, edges everywhere) and the thin poles (whose poles and
// wires, 0.2 px wide at this size, adaptive refinement lists as thin features) at 56 x 42: every
// piece, four row bands and crops cutting through edges at odd places, holds the full render's bytes.
TEST_P(PieceIdentity, PiecesHoldTheFullRendersBytes) {
    const WindowCase c = GetParam();
    if (c.backend == Backend::Vulkan) ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    for (const char* file : {"scenes/showcase.json", "scenes/aa/thin_poles.json"}) {
        SCOPED_TRACE(file);
        Scene s = loadScene(test::sourcePath(file));
        s.width = 56;
        s.height = 42;
        s.render.aa.mode = c.mode;
        s.render.aa.spp = 4;
        if (std::string(file).find("thin") != std::string::npos) {
            ASSERT_FALSE(thinFeaturePixels(s, wholeImage(s.width, s.height), s.render.aa.baseSpp).empty());
        }
        auto render = [&](const PixelWindow& w) {
            if (c.backend == Backend::Cpu) return CpuRenderer(s, 2).render(w);
            RenderResult r = GpuRenderer(*test::vulkanContext()).render(s, {.tileSize = 16, .window = w});
            for (const std::string& m : test::vulkanContext()->takeValidationMessages()) ADD_FAILURE() << m;
            return r;
        };
        const RenderResult full = render(wholeImage(s.width, s.height));
        if (c.mode == AaMode::Adaptive) {
            ASSERT_GT(full.adaptiveLevelPixels.size(), 2u);
            std::cout << "[ pieces   ] full render refined by level:";
            for (std::uint64_t n : full.adaptiveLevelPixels) std::cout << " " << n;
            std::cout << "\n";
            ASSERT_GT(full.adaptiveLevelPixels[1], 0u) << "propagation must reach the pieces' halos";
        }
        std::vector<PixelWindow> windows;
        for (int k = 1; k <= 4; ++k) windows.push_back(tilePieceWindow(k, 4, s.width, s.height));
        windows.push_back({13, 7, 31, 23});
        windows.push_back({40, 30, 41, 31});  // one pixel
        windows.push_back({0, 20, 56, 21});   // one row across the spheres
        for (const PixelWindow& w : windows) {
            const RenderResult piece = render(w);
            EXPECT_EQ(piece.window, w);
            EXPECT_EQ(byteDifference(piece.image, cropOf(full.image, w)), "") << "window " << formatWindow(w);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, PieceIdentity,
    ::testing::Values(WindowCase{Backend::Cpu, AaMode::None}, WindowCase{Backend::Cpu, AaMode::Uniform},
                      WindowCase{Backend::Cpu, AaMode::Adaptive}, WindowCase{Backend::Vulkan, AaMode::None},
                      WindowCase{Backend::Vulkan, AaMode::Uniform}, WindowCase{Backend::Vulkan, AaMode::Adaptive}),
    [](const auto& p) { return std::string(test::backendName(p.param.backend)) + aaModeName(p.param.mode); });

class Merge : public test::ScratchFolderTest {
protected:
    // A 6 x 4 piece file: pixel values from the full image's position, so a misplaced piece shows.
    std::string piece(const std::string& name, const PixelWindow& w, const std::string& settings = "aa=none",
                      int fullWidth = 6, int fullHeight = 4) {
        Image image(w.width(), w.height());
        for (int y = w.y0; y < w.y1; ++y) {
            for (int x = w.x0; x < w.x1; ++x) image.at(x - w.x0, y - w.y0) = glm::vec3(float(x), float(y), 0.5f);
        }
        const std::string p = path(name);
        ImageMetadata m;
        m.set(kPieceSceneKey, "a.json");
        m.set(kPieceSceneHashKey, "0123456789abcdef");
        m.set(kPieceSettingsKey, settings);
        setPiecePosition(m, {fullWidth, fullHeight, w});
        writePiece(p, image, m);
        return p;
    }

    std::string mergeError(const std::vector<std::string>& pieces) {
        try {
            mergePieces(pieces);
        } catch (const SceneError& e) {
            return e.what();
        }
        return "(merged)";
    }
};

TEST_F(Merge, PutsPiecesWhereTheirMetadataSays) {
    // PFM with the metadata beside it, float EXR with it inside.
    const Image full = mergePieces({piece("b.exr", {0, 2, 6, 4}), piece("a.pfm", {0, 0, 4, 2}), piece("c.exr", {4, 0, 6, 2})});
    ASSERT_EQ(full.width, 6);
    ASSERT_EQ(full.height, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 6; ++x) EXPECT_EQ(full.at(x, y), glm::vec3(float(x), float(y), 0.5f)) << x << ", " << y;
    }
}

TEST_F(Merge, RefusesOverlapsGapsAndPiecesOfOtherRenders) {
    const std::string a = piece("a.pfm", {0, 0, 6, 2}), b = piece("b.pfm", {0, 1, 6, 4});
    EXPECT_EQ(mergeError({a, b}), a + " and " + b + " overlap: 6 pixel(s) of " + b + " already covered, first at (0, 1)");
    const std::string c = piece("c.pfm", {0, 2, 6, 3});
    EXPECT_EQ(mergeError({a, c}), "the pieces " + a + ", " + c + " leave 6 of the 6 x 4 image's pixels uncovered, first at (0, 3)");
    const std::string d = piece("d.pfm", {0, 2, 6, 4}, "aa=uniform spp=4");
    EXPECT_NE(mergeError({a, d}).find(d + ": settings 'aa=uniform spp=4' differs from " + a + "'s 'aa=none'"),
              std::string::npos) << mergeError({a, d});
    const std::string e = piece("e.pfm", {0, 2, 6, 4}, "aa=none", 6, 5);
    EXPECT_NE(mergeError({a, e}).find(e + ": full size '6,5' differs from " + a + "'s '6,4'"), std::string::npos);
    writeImage(path("bare.pfm"), Image(6, 2));
    EXPECT_NE(mergeError({a, path("bare.pfm")}).find(path("bare.pfm.json")), std::string::npos);
    writeImage(path("small.pfm"), Image(6, 1));
    std::filesystem::copy_file(a + ".json", path("small.pfm.json"));
    EXPECT_NE(mergeError({path("small.pfm")}).find("6 x 1 pixels, but its window 0,0,6,2 is 6 x 2"), std::string::npos);
    EXPECT_EQ(mergeError({}), "merge: no pieces given");
    const std::string png = piece("p.png", {0, 2, 6, 4});
    EXPECT_EQ(mergeError({a, png}), png + ": a png piece is quantised; merge reads exact pieces, .exr (float) or .pfm");
    writeImageFile(path("half.exr"), ImageFile{.beauty = Image(6, 2), .layers = {}, .metadata = {}}, ImageEncoding{});
    EXPECT_NE(mergeError({a, path("half.exr")}).find("half-float EXR is not exact"), std::string::npos);
}

// End to end on the binary: four --tile K/4 pieces (EXR float by default) and the merge equal one
// render, byte for byte.
TEST_F(Merge, TilePiecesMergeIntoTheSingleRender) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const std::string scene = test::sourcePath("scenes/showcase.json");
    const std::string common = " --scale 0.15 --aa adaptive -q --device llvmpipe";
    ASSERT_EQ(test::run("render " + scene + common + " -o " + path("full.pfm")).exitCode, 0);
    std::string pieces;
    for (int k = 1; k <= 4; ++k) {
        const std::string out = path("showcase-tile-" + std::to_string(k) + "-of-4.exr");
        const test::RunResult r = test::run("render " + scene + common + " --tile " + std::to_string(k) + "/4", "cd " + path("") + " &&");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        ASSERT_TRUE(std::filesystem::exists(out)) << r.output;
        pieces += " " + out;
    }
    const test::RunResult merged = test::run("merge" + pieces + " -o " + path("merged.pfm"));
    ASSERT_EQ(merged.exitCode, 0) << merged.output;
    EXPECT_EQ(byteDifference(readPfm(path("merged.pfm")), readPfm(path("full.pfm"))), "");
    const test::RunResult missing = test::run("merge " + path("showcase-tile-1-of-4.exr") + " " +
                                              path("showcase-tile-3-of-4.exr") + " -o " + path("m.png"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.output.find("uncovered"), std::string::npos) << missing.output;
    EXPECT_FALSE(std::filesystem::exists(path("m.png")));
}

TEST(RenderWindowCommandLine, BadCropAndTileAreRefusedNamingTheFlag) {
    const std::string scene = test::sourcePath("scenes/features/ambient.json");
    const test::RunResult crop = test::run("render " + scene + " --backend cpu --width 32 --height 24 --crop 0,0,33,4 -o /dev/null/x.png");
    EXPECT_EQ(crop.exitCode, 1);
    EXPECT_NE(crop.output.find("--crop 0,0,33,4: the window leaves the 32 x 24 image"), std::string::npos) << crop.output;
    const test::RunResult tile = test::run("render " + scene + " --backend cpu --tile 5/4");
    EXPECT_EQ(tile.exitCode, 1);
    EXPECT_NE(tile.output.find("--tile 5/4: piece K/N needs integers 1 <= K <= N"), std::string::npos) << tile.output;
    const test::RunResult rows = test::run("render " + scene + " --backend cpu --height 3 --tile 1/4");
    EXPECT_EQ(rows.exitCode, 1);
    EXPECT_NE(rows.output.find("--tile 1/4: N row bands need at least N rows"), std::string::npos) << rows.output;
    const test::RunResult both = test::run("render " + scene + " --crop 0,0,4,4 --tile 1/4");
    EXPECT_EQ(both.exitCode, 1);
    EXPECT_NE(both.output.find("give one"), std::string::npos) << both.output;
    const test::RunResult size = test::run("render " + scene + " --tile 4");
    EXPECT_EQ(size.exitCode, 1);
    EXPECT_NE(size.output.find("--tile 4: a tile side must be 8 to 4096"), std::string::npos) << size.output;
}

}  // namespace
}  // namespace eclair
