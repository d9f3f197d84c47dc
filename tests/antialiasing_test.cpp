// antialiasing_test.cpp — sample positions, uniform supersampling and adaptive refinement on
// both backends, and lavapipe's loop limit refused rather than rendered wrong.
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.h"
#include "io/scene_loader.h"
#include "scene/antialiasing.h"
#include "scene/errors.h"
#include "scene/image_compare.h"
#include "scene/pixel_sampler.h"
#include "scene/srgb.h"
#include "scene/thin_features.h"
#include "sample_pattern.h"
#include "test_support.h"
#include "vulkan/adaptive_refinement.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

// Every 4^k-sample prefix is stratified: one sample in each cell of a 2^k x 2^k grid.
TEST(PixelSampler, PrefixesOfFourToTheKAreStratified) {
    for (std::uint32_t seed : {0u, 7u}) {
        for (std::uint32_t y = 0; y < 6; ++y) {
            for (std::uint32_t x = 0; x < 6; ++x) {
                for (int side : {2, 4, 8}) {
                    std::set<int> cells;
                    for (int i = 0; i < side * side; ++i) {
                        glm::dvec2 o = sampleOffset(x, y, std::uint32_t(i), seed);
                        ASSERT_GE(o.x, 0.0);
                        ASSERT_LT(o.x, 1.0);
                        ASSERT_GE(o.y, 0.0);
                        ASSERT_LT(o.y, 1.0);
                        ASSERT_EQ(o.x * 16777216.0, std::floor(o.x * 16777216.0)) << "not a multiple of 2^-24";
                        cells.insert(int(o.y * side) * side + int(o.x * side));
                    }
                    EXPECT_EQ(int(cells.size()), side * side) << "pixel (" << x << ", " << y << "), " << side << "x" << side;
                }
            }
        }
    }
}

TEST(PixelSampler, PositionsDependOnPixelIndexAndSeedOnly) {
    EXPECT_EQ(sampleOffset(3, 4, 5, 0), sampleOffset(3, 4, 5, 0));
    EXPECT_NE(sampleOffset(3, 4, 5, 0), sampleOffset(4, 3, 5, 0));
    EXPECT_NE(sampleOffset(3, 4, 5, 0), sampleOffset(3, 4, 5, 1));
    EXPECT_NE(sampleOffset(3, 4, 0, 0), sampleOffset(3, 5, 0, 0));  // decorrelated between pixels
}

// The pattern as first written (a loop over the index's bits for Sobol' dimension 1, each scramble
// reversing the digits around its hash), kept here as the oracle of shaders/sample_pattern.h's
// loop-free form, which both backends read.
std::uint32_t reverseBitsByLoop(std::uint32_t x) {
    std::uint32_t r = 0;
    for (int b = 0; b < 32; ++b) r |= ((x >> b) & 1u) << (31 - b);
    return r;
}
std::uint32_t sobolSecondByLoop(std::uint32_t index) {
    std::uint32_t result = 0, v = 0x80000000u;
    for (; index != 0; index >>= 1, v ^= v >> 1) {
        if (index & 1u) result ^= v;
    }
    return result;
}
std::uint32_t owenScrambleByLoop(std::uint32_t x, std::uint32_t seed) {
    return reverseBitsByLoop(gpu::laineKarras(reverseBitsByLoop(x), seed));
}
glm::dvec2 sampleOffsetAsFirstWritten(std::uint32_t x, std::uint32_t y, std::uint32_t index, std::uint32_t seed) {
    const std::uint32_t shuffled = owenScrambleByLoop(index, gpu::pixelHash(x, y, seed, 0));
    const std::uint32_t bx = owenScrambleByLoop(reverseBitsByLoop(shuffled), gpu::pixelHash(x, y, seed, 1));
    const std::uint32_t by = owenScrambleByLoop(sobolSecondByLoop(shuffled), gpu::pixelHash(x, y, seed, 2));
    return glm::dvec2(double(bx >> 8), double(by >> 8)) / 16777216.0;
}

TEST(PixelSampler, LoopFreeSobolMatchesTheDirectionNumbers) {
    const std::uint32_t seed = std::random_device{}();
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 random(seed);
    for (std::uint32_t i = 0; i < (1u << 16); ++i) {
        ASSERT_EQ(gpu::bitfieldReverse(i), reverseBitsByLoop(i)) << i;
        ASSERT_EQ(gpu::bitfieldReverse(gpu::sobolSecondReversed(i)), sobolSecondByLoop(i)) << i;
    }
    for (int k = 0; k < 100000; ++k) {
        const std::uint32_t i = std::uint32_t(random());
        ASSERT_EQ(gpu::bitfieldReverse(gpu::sobolSecondReversed(i)), sobolSecondByLoop(i)) << i;
    }
}

TEST(PixelSampler, PositionsAreThoseOfThePatternAsFirstWritten) {
    const std::uint32_t seed = std::random_device{}();
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 random(seed);
    for (int k = 0; k < 20000; ++k) {
        const std::uint32_t x = std::uint32_t(random() % 8192), y = std::uint32_t(random() % 8192), index = std::uint32_t(random() % 4096),
                            s = k % 2 ? std::uint32_t(random()) : 0u;
        ASSERT_EQ(sampleOffset(x, y, index, s), sampleOffsetAsFirstWritten(x, y, index, s))
            << "pixel (" << x << ", " << y << "), sample " << index << ", seed " << s;
    }
}

TEST(Antialiasing, SettingsAreValidated) {
    Antialiasing aa;
    EXPECT_EQ(antialiasingProblem(aa), "");
    EXPECT_EQ(adaptiveLevels(aa), 4);  // 2 -> 8 -> 32, then two sweep-ups at 32
    EXPECT_EQ(adaptiveTarget(aa, 1), 8);
    EXPECT_EQ(adaptiveTarget(aa, 2), 32);
    EXPECT_EQ(adaptiveTarget(aa, 4), 32);
    EXPECT_EQ(adaptiveDenseSpp(aa), 16);  // dense blocks: 16 samples at most
    aa.maxSpp = 8;
    EXPECT_EQ(adaptiveDenseSpp(aa), 8);  // never above max_spp
    aa.denseBlocks = false;
    EXPECT_EQ(adaptiveDenseSpp(aa), 0);
    aa = Antialiasing{};
    aa.maxSpp = 48;
    EXPECT_NE(antialiasingProblem(aa).find("power of 2"), std::string::npos);
    aa.maxSpp = 64;  // 2 -> 8 -> 32 -> 64: the last level doubles
    EXPECT_EQ(antialiasingProblem(aa), "");
    EXPECT_EQ(adaptiveLevels(aa), 5);
    EXPECT_EQ(adaptiveTarget(aa, 3), 64);
    aa.sweepUps = 0;
    EXPECT_EQ(adaptiveLevels(aa), 3);
    aa.sweepUps = 3;
    EXPECT_NE(antialiasingProblem(aa).find("sweep_ups"), std::string::npos);
    aa.sweepUps = 2;
    aa.baseSpp = 1;
    aa.maxSpp = kMaxAdaptiveSpp;
    EXPECT_LE(adaptiveLevels(aa), kMaxAdaptiveLevels);
    aa.baseSpp = 2;
    aa.maxSpp = 2;
    EXPECT_NE(antialiasingProblem(aa).find("max_spp must be above base_spp"), std::string::npos);
    aa = Antialiasing{};
    aa.baseSpp = 3;
    EXPECT_NE(antialiasingProblem(aa).find("base_spp"), std::string::npos);
    aa = Antialiasing{};
    aa.threshold = 0.0;
    EXPECT_NE(antialiasingProblem(aa).find("threshold"), std::string::npos);
}

Scene withAa(Scene s, AaMode mode, int spp = 16) {
    s.render.aa.mode = mode;
    s.render.aa.spp = spp;
    return s;
}

// A red sphere on a grey backdrop, and a floor, lit by one light: edges and a hard shadow.
Scene edgeScene() {
    return test::sceneFromJson(R"({
      "camera": {"from": [0, 1, -5], "at": [0, 0.3, 0], "fov": 40},
      "image": {"width": 48, "height": 36},
      "ambient": [0.2, 0.2, 0.2], "background": [0.4, 0.4, 0.45],
      "materials": {"red": {"diffuse": [1, 0.1, 0.1]}, "floor": {"ks": 0}},
      "lights": [{"type": "point", "position": [-3, 5, -4]}],
      "objects": [{"type": "sphere", "center": [0, 0.5, 0], "radius": 0.8, "material": "red"},
                  {"type": "plane", "point": [0, -0.3, 0], "normal": [0, 1, 0], "material": "floor"}]})");
}

class Sampling : public ::testing::TestWithParam<Backend> {
protected:
    void SetUp() override {
        if (GetParam() == Backend::Vulkan) ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    }
    RenderResult render(const Scene& s) { return test::renderWith(GetParam(), s); }
    void expectDefaultNoWorseThanUniform16(const Scene& s, const Image& reference);
};

TEST_P(Sampling, FlatRegionGetsNoRefinement) {
    Scene s = test::sceneFromJson(R"({
      "image": {"width": 32, "height": 24}, "ambient": [1, 1, 1],
      "materials": {"flat": {"ka": 0.5, "kd": 0, "ks": 0}},
      "objects": [{"type": "plane", "point": [0, 0, 5], "normal": [0, 0, -1], "material": "flat"}]})");
    RenderResult r = render(withAa(s, AaMode::Adaptive));
    ASSERT_EQ(r.adaptiveLevelPixels.size(), std::size_t(adaptiveLevels(s.render.aa)));
    for (std::uint64_t listed : r.adaptiveLevelPixels) EXPECT_EQ(listed, 0u);
    EXPECT_EQ(r.rays.camera, 32u * 24u * std::uint64_t(s.render.aa.baseSpp));  // the base pass only
}

TEST_P(Sampling, EdgesAreRefinedAndMatchUniformSampling) {
    RenderResult adaptive = render(withAa(edgeScene(), AaMode::Adaptive));
    RenderResult uniform = render(withAa(edgeScene(), AaMode::Uniform, 64));
    ASSERT_EQ(adaptive.adaptiveLevelPixels.size(), std::size_t(adaptiveLevels(Antialiasing{})));
    const std::uint64_t pixels = 48 * 36;
    EXPECT_GT(adaptive.adaptiveLevelPixels[0], 30u) << "the silhouette and the shadow edge";
    EXPECT_LT(adaptive.adaptiveLevelPixels[0], pixels / 2) << "but not the flat areas";
    ImageComparison c = compareImages(adaptive.image, uniform.image);
    std::cout << "[ adaptive ] vs uniform 64: " << c.summary() << "\n";
    EXPECT_LT(c.maxAbsDiff, 0.05) << c.summary();
}

// A pole 0.12 pixels wide, white on black, 40 x 40.
Scene thinPoleScene() {
    return test::sceneFromJson(R"({
      "camera": {"from": [0, 0, -5], "at": [0, 0, 0], "fov": 40},
      "image": {"width": 40, "height": 40}, "ambient": [1, 1, 1], "background": [0, 0, 0],
      "materials": {"white": {"ka": 1, "kd": 0, "ks": 0, "diffuse": [1, 1, 1]}},
      "objects": [{"type": "cylinder", "base": [0.013, -1.2, 0], "apex": [0.013, 1.2, 0], "radius": 0.0055,
                   "material": "white"}]})");
}

TEST_P(Sampling, OnePixelThinPoleIsFound) {
    // A pole 0.12 pixels wide: the base samples hit it in some pixels only; propagation finds the
    // rest. Thin features (which list all of its pixels after the base pass) are off.
    Scene s = withAa(thinPoleScene(), AaMode::Adaptive);
    s.render.aa.thinFeatures = false;
    RenderResult adaptive = render(s);
    RenderResult uniform = render(withAa(s, AaMode::Uniform, 64));
    double adaptiveSum = 0, uniformSum = 0;
    for (const glm::vec3& p : adaptive.image.pixels) adaptiveSum += p.x;
    for (const glm::vec3& p : uniform.image.pixels) uniformSum += p.x;
    EXPECT_GT(uniformSum, 2.5) << "the pole covers about 0.12 px in each of its 26 rows";
    EXPECT_NEAR(adaptiveSum, uniformSum, 0.1 * uniformSum) << "the pole's coverage";
    ImageComparison c = compareImages(adaptive.image, uniform.image);
    EXPECT_LT(c.maxAbsDiff, 0.1) << c.summary();
}

TEST_P(Sampling, PropagationDoesNotChaseASmoothGradient) {
    // A plane lit from close by: a smooth shading gradient steeper than the threshold between
    // neighbours, no edge. The base pass lists the steep part (neighbours disagree); propagation
    // must not then run on through it level after level.
    Scene s = test::sceneFromJson(R"({
      "camera": {"from": [0, 0, -3], "at": [0, 0, 0], "fov": 60},
      "image": {"width": 48, "height": 36}, "ambient": [0, 0, 0],
      "materials": {"matte": {"ka": 0, "kd": 1, "ks": 0}},
      "lights": [{"type": "point", "position": [0.3, 0.2, -0.15], "intensity": [1, 1, 1]}],
      "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, -1], "material": "matte"}]})");
    RenderResult r = render(withAa(s, AaMode::Adaptive));
    ASSERT_EQ(r.adaptiveLevelPixels.size(), 4u);
    std::cout << "[ gradient ] listed by level:";
    for (std::uint64_t n : r.adaptiveLevelPixels) std::cout << " " << n;
    std::cout << "\n";
    EXPECT_GT(r.adaptiveLevelPixels[0], 50u) << "the steep part disagrees with its neighbours";
    EXPECT_EQ(r.adaptiveLevelPixels[2] + r.adaptiveLevelPixels[3], 0u) << "nothing for the sweep-ups to find";
}

// A plane lit from close by at a threshold of 1/65536: every pair of neighbours and every
// pixel's two base samples differ by more than it, so the base pass lists every pixel and every
// block is dense, and every pixel is still uncertain at 8 samples (at 1/4096, two near the
// light's foot, where the shading is flattest, were not).
Scene everyPixelListedScene() {
    Scene s = test::sceneFromJson(R"({
      "camera": {"from": [0, 0, -3], "at": [0, 0, 0], "fov": 60},
      "image": {"width": 40, "height": 36}, "ambient": [0.05, 0.05, 0.05],
      "materials": {"matte": {"ka": 1, "kd": 0.8, "ks": 0}},
      "lights": [{"type": "point", "position": [0.3, 0.2, -1.5], "intensity": [0.7, 0.7, 0.7]}],
      "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, -1], "material": "matte"}]})");
    s.render.aa.mode = AaMode::Adaptive;
    s.render.aa.threshold = 1.0 / 65536.0;
    return s;
}

TEST_P(Sampling, DenseBlocksGetExactlyUniform16sSamples) {
    const Scene s = everyPixelListedScene();
    const std::uint64_t pixels = 40 * 36;  // the last block row is 4 rows high: 32 pixels, all listed
    RenderResult adaptive = render(s);
    ASSERT_EQ(adaptive.adaptiveLevelPixels.size(), 4u);
    EXPECT_EQ(adaptive.adaptiveLevelPixels[0], pixels) << "every pixel listed, every block dense";
    EXPECT_EQ(adaptive.adaptiveDenseBlocks, 5u * 5u) << "40 x 36: 5 x 5 blocks, the last row 4 pixels high";
    EXPECT_EQ(adaptive.adaptiveLevelPixels[1], pixels) << "every pixel uncertain at 8: on to 16";
    EXPECT_EQ(adaptive.adaptiveLevelPixels[2] + adaptive.adaptiveLevelPixels[3], 0u)
        << "every pixel at its 16 samples after level 2, and no further";
    EXPECT_EQ(adaptive.rays.camera, 16 * pixels);
    RenderResult uniform = render(withAa(s, AaMode::Uniform, 16));
    EXPECT_EQ(adaptive.image.pixels, uniform.image.pixels) << "uniform 16's samples, summed in the same order";

    Scene off = s;
    off.render.aa.denseBlocks = false;  // the rules alone refine these pixels to 32
    RenderResult refined = render(off);
    std::cout << "[ dense    ] camera rays per pixel: dense blocks " << double(adaptive.rays.camera) / double(pixels)
              << ", without " << double(refined.rays.camera) / double(pixels) << "\n";
    EXPECT_GT(refined.rays.camera, 24 * pixels);
}

// The pole scene of OnePixelThinPoleIsFound: a 0.12-px pole lists two or three columns of the
// blocks it crosses, fewer than kDenseBlockListed of their 64 pixels: dense blocks change nothing.
// (The edge scene at 48 x 36 is not sparse enough: its silhouette and shadow make dense blocks.)
TEST_P(Sampling, SparseEdgesMakeNoDenseBlock) {
    Scene s = thinPoleScene();
    s = withAa(s, AaMode::Adaptive);
    RenderResult with = render(s);
    s.render.aa.denseBlocks = false;
    RenderResult without = render(s);
    EXPECT_EQ(with.adaptiveLevelPixels, without.adaptiveLevelPixels);
    EXPECT_EQ(with.adaptiveDenseBlocks, 0u);
    EXPECT_EQ(with.rays.camera, without.rays.camera);
    EXPECT_EQ(with.image.pixels, without.image.pixels);
}

// Stepped refinement (render_limits.h) on the pole scene: the pole's two neighbouring columns,
// listed again by the pole's pixels after their own 8 samples (all black, one ray tree), go to 16
// samples, not 32. The CPU reference's samples layer gives every pixel's count: 16 only beside
// the pole (no pixel at 16 holds any of it; a step taken by a pixel whose samples disagree puts
// the pole's own pixels there), each such pixel's value uniform 16's bit for bit (the same
// positions, summed in the same order), and without steps no pixel at 16. On either backend the
// steps save exactly 16 camera rays for each of those pixels. Thin features are off: they list
// the pole's columns after the base pass and bring them to 16 samples too.
TEST_P(Sampling, PixelsBesideAThinPoleStopAtTwiceTheirSamples) {
    Scene s = withAa(thinPoleScene(), AaMode::Adaptive);
    s.render.aa.thinFeatures = false;
    Scene off = s;
    off.render.aa.steppedRefinement = false;
    const RenderResult layered = CpuRenderer(s, 2).render({}, {RenderLayer::Samples});
    const RenderResult layeredOff = CpuRenderer(off, 2).render({}, {RenderLayer::Samples});
    const RenderResult uniform = CpuRenderer(withAa(s, AaMode::Uniform, 16), 2).render();
    ASSERT_EQ(layered.layers.size(), 1u);
    const std::vector<float>& spp = layered.layers[0].values;
    std::uint64_t stepped = 0;
    for (std::size_t i = 0; i < spp.size(); ++i) {
        EXPECT_TRUE(spp[i] == 2 || spp[i] == 8 || spp[i] == 16 || spp[i] == 32) << spp[i] << " samples at pixel " << i;
        EXPECT_NE(layeredOff.layers[0].values[i], 16.0f) << "pixel " << i << " at 16 samples without steps";
        if (spp[i] != 16) continue;
        ++stepped;
        EXPECT_EQ(layered.image.pixels[i], glm::vec3(0.0f)) << "pixel " << i << " holds some of the pole at 16 samples";
        EXPECT_EQ(layered.image.pixels[i], uniform.image.pixels[i]) << "pixel " << i;
    }
    std::cout << "[ steps    ] " << stepped << " pixels beside the pole at 16 samples\n";
    EXPECT_GE(stepped, 40u) << "two columns of about 26 rows beside the pole";
    const RenderResult on = render(s), without = render(off);
    EXPECT_EQ(without.rays.camera - on.rays.camera, 16 * stepped);
}

// Thin features (thin_features.h) on the pole scene: every pixel the 0.12-px pole may cross is
// listed after the base pass and gets 16 samples at least (16 where they agree, 32 where they find
// the pole), while without them some of those pixels stop at the base 2 or at 8, their samples
// all missing the pole. Both backends list the same pixels and trace the same camera rays.
TEST_P(Sampling, ThinFeaturePixelsGetSixteenSamplesAtLeast) {
    const Scene s = withAa(thinPoleScene(), AaMode::Adaptive);
    Scene off = s;
    off.render.aa.thinFeatures = false;
    const std::vector<PixelSpan> spans = thinFeaturePixels(s, wholeImage(s.width, s.height), s.render.aa.baseSpp);
    ASSERT_FALSE(spans.empty());
    const RenderResult on = CpuRenderer(s, 2).render({}, {RenderLayer::Samples});
    const RenderResult without = CpuRenderer(off, 2).render({}, {RenderLayer::Samples});
    ASSERT_EQ(on.layers.size(), 1u);
    int listed = 0, shortWithout = 0;
    for (const PixelSpan& span : spans) {
        for (int x = span.x0; x < span.x1; ++x) {
            const std::size_t i = std::size_t(span.y) * std::size_t(s.width) + std::size_t(x);
            ++listed;
            EXPECT_GE(on.layers[0].values[i], 16.0f) << "pixel (" << x << ", " << span.y << ")";
            shortWithout += without.layers[0].values[i] < 16.0f;
        }
    }
    std::cout << "[ thin     ] " << listed << " pixels listed for the pole; " << shortWithout
              << " of them below 16 samples without thin features\n";
    EXPECT_GT(shortWithout, 0) << "the test would pass without thin features";
    EXPECT_EQ(on.adaptiveThinFeaturePixels, std::uint64_t(listed));
    EXPECT_EQ(without.adaptiveThinFeaturePixels, 0u);
    const RenderResult backend = render(s);
    EXPECT_EQ(backend.rays.camera, on.rays.camera) << "the same pixels refined as far on this backend";
    EXPECT_EQ(backend.adaptiveThinFeaturePixels, std::uint64_t(listed));
}

// The largest difference of two images' sRGB encodings (clamped to [0, 1]) in any channel, as
// bench-aa's "max err".
double largestSrgbDifference(const Image& tested, const Image& reference) {
    double largest = 0.0;
    for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double a = linearToSrgb(std::clamp(double(tested.pixels[i][c]), 0.0, 1.0));
            const double b = linearToSrgb(std::clamp(double(reference.pixels[i][c]), 0.0, 1.0));
            largest = std::max(largest, std::abs(a - b));
        }
    }
    return largest;
}

// The mean of the CPU reference's renders at 128 spp with seeds 1000 and 1001.
Image referenceOf(const Scene& s) {
    Image mean(s.width, s.height);
    for (std::uint32_t seed : {1000u, 1001u}) {
        Scene r = withAa(s, AaMode::Uniform, 128);
        r.render.aa.seed = seed;
        const Image half = CpuRenderer(r, 2).render().image;
        for (std::size_t i = 0; i < mean.pixels.size(); ++i) mean.pixels[i] += 0.5f * half.pixels[i];
    }
    return mean;
}

// The default adaptive render no worse than uniform 16's against `reference`: RMSE (linear) and
// largest sRGB difference.
void Sampling::expectDefaultNoWorseThanUniform16(const Scene& s, const Image& reference) {
    const Image adaptive = render(withAa(s, AaMode::Adaptive)).image, uniform = render(withAa(s, AaMode::Uniform, 16)).image;
    const double adaptiveRmse = compareImages(adaptive, reference).rmse, uniformRmse = compareImages(uniform, reference).rmse;
    const double adaptiveLargest = largestSrgbDifference(adaptive, reference);
    const double uniformLargest = largestSrgbDifference(uniform, reference);
    std::cout << "[ thin     ] " << s.width << " x " << s.height << ": RMSE adaptive " << adaptiveRmse << ", uniform 16 "
              << uniformRmse << "; largest sRGB difference " << adaptiveLargest << ", " << uniformLargest << "\n";
    EXPECT_LE(adaptiveRmse, uniformRmse);
    EXPECT_LE(adaptiveLargest, uniformLargest);
}

// Target 4's criterion as a gate on the report scene of thin geometry at its own size (160 x 120):
// against the CPU reference's mean of two 128-spp renders, the default adaptive render's RMSE
// (linear) and largest sRGB difference are no worse than uniform 16's (session 17, both backends:
// 0.003181 against 0.003344; 0.1019 both; session 16, before thin features, 0.003262).
// Propagation only to never-refined neighbours, planted in the CPU reference, loses pole pixels
// whose 8 samples all missed the pole: RMSE 0.003796, largest difference 0.1201 (session 16),
// and the test fails. (The largest *linear* difference is the default's 0.116 against uniform
// 16's 0.091: one pixel.)
TEST_P(Sampling, DefaultAdaptiveIsNoWorseThanUniform16OnThinPoles) {
    const Scene s = loadScene(test::sourcePath("scenes/aa/thin_poles.json"));
    static const Image reference = referenceOf(s);
    expectDefaultNoWorseThanUniform16(s, reference);
}

// The same at 96 x 72, where the poles and wires are 0.10-0.18 px wide and two base samples miss
// them in most of their pixels, and in their neighbours' too: without thin features
// (thin_features.h) the default lost to uniform 16 here (session 16: RMSE 0.00475 against
// 0.00427, largest difference 0.088 against 0.082, against 256-spp renders), the wires' pixels
// against the sky left sky-blue. With them 0.004130 against 0.004282, 0.0822 both; thin features
// off, planted, fail it (0.004734, 0.0844).
TEST_P(Sampling, DefaultAdaptiveIsNoWorseThanUniform16OnThinPolesAtASmallSize) {
    Scene s = loadScene(test::sourcePath("scenes/aa/thin_poles.json"));
    s.width = 96;
    s.height = 72;
    static const Image reference = referenceOf(s);
    expectDefaultNoWorseThanUniform16(s, reference);
}

// A dense block's pixels are all listed and refined as any listed pixel, but to 16 samples at
// most: to 8, and on to 16 while uncertain. The CPU reference's samples layer shows every
// pixel's count: a block with a pixel at 16 (a dense block: other pixels go 2, 8, 32) holds none
// at the base 2 and none at 32, and some of its pixels stop at 8. Stepped refinement is off: it
// would stop pixels of other blocks at 16 too.
TEST(DenseBlocks, RefineEveryPixelOfTheBlockToSixteenAtMost) {
    Scene s = loadScene(test::sourcePath("scenes/showcase.json"));
    s.width = 80;
    s.height = 60;
    s = withAa(s, AaMode::Adaptive);
    s.render.aa.steppedRefinement = false;
    const RenderResult r = CpuRenderer(s, 2).render({}, {RenderLayer::Samples});
    ASSERT_EQ(r.layers.size(), 1u);
    const std::vector<float>& spp = r.layers[0].values;
    int denseBlocks = 0, stoppedAt8 = 0;
    for (int by = 0; by < s.height; by += kDenseBlock) {
        for (int bx = 0; bx < s.width; bx += kDenseBlock) {
            std::map<float, int> counts;
            for (int y = by; y < std::min(by + kDenseBlock, s.height); ++y) {
                for (int x = bx; x < std::min(bx + kDenseBlock, s.width); ++x) ++counts[spp[std::size_t(y * s.width + x)]];
            }
            for (const auto& [n, pixels] : counts) {
                EXPECT_TRUE(n == 2 || n == 8 || n == 16 || n == 32) << n << " samples in block (" << bx << ", " << by << ")";
            }
            if (counts[16] == 0) continue;
            ++denseBlocks;
            EXPECT_EQ(counts[2], 0) << "a pixel of dense block (" << bx << ", " << by << ") left at the base samples";
            EXPECT_EQ(counts[32], 0) << "a pixel of dense block (" << bx << ", " << by << ") past 16 samples";
            stoppedAt8 += counts[8];
        }
    }
    EXPECT_GT(denseBlocks, 0) << "the showcase's glass and shadows make dense blocks";
    EXPECT_LE(std::uint64_t(denseBlocks), r.adaptiveDenseBlocks);
    EXPECT_GT(stoppedAt8, 0) << "a dense block's pixels certain at 8 stop there";
}

INSTANTIATE_TEST_SUITE_P(Backends, Sampling, ::testing::Values(Backend::Cpu, Backend::Vulkan),
                         [](const auto& p) { return std::string(test::backendName(p.param)); });

TEST(SamplingParity, UniformVulkanMatchesTheCpuReference) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    for (const char* name : {"shadows", "refraction", "area_light"}) {
        Scene s = loadScene(test::sourcePath(std::string("scenes/features/") + name + ".json"));
        s.width = 64;
        s.height = 48;
        s = withAa(s, AaMode::Uniform, 4);
        ImageComparison c = compareImages(test::renderWith(Backend::Vulkan, s).image, test::renderWith(Backend::Cpu, s).image);
        std::cout << "[ parity   ] uniform 4 spp " << name << ": " << c.summary() << "\n";
        EXPECT_TRUE(c.passes({})) << name << ": " << c.summary();
    }
}

TEST(SamplingParity, AdaptiveVulkanMatchesTheCpuReference) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene s = loadScene(test::sourcePath("scenes/showcase.json"));
    s.width = 80;
    s.height = 60;
    s = withAa(s, AaMode::Adaptive);
    RenderResult gpu = test::renderWith(Backend::Vulkan, s), cpu = test::renderWith(Backend::Cpu, s);
    ASSERT_EQ(gpu.adaptiveLevelPixels.size(), cpu.adaptiveLevelPixels.size());
    for (std::size_t k = 0; k < gpu.adaptiveLevelPixels.size(); ++k) {
        double a = double(gpu.adaptiveLevelPixels[k]), b = double(cpu.adaptiveLevelPixels[k]);
        EXPECT_LE(std::abs(a - b), 0.005 * b + 2) << "level " << k + 1 << ": " << a << " vs " << b;
    }
    const double gpuDense = double(gpu.adaptiveDenseBlocks), cpuDense = double(cpu.adaptiveDenseBlocks);
    EXPECT_GT(cpuDense, 0.0) << "the showcase's glass and shadows make dense blocks";
    EXPECT_LE(std::abs(gpuDense - cpuDense), 0.02 * cpuDense + 1) << gpuDense << " vs " << cpuDense << " dense blocks";
    // The samples each pixel got, summed: the dense blocks' cap of 16 missing on the GPU alone is
    // 48 % more camera rays here (74,988 vs 50,614); the two agree within 0.01 % (at 256 x 256,
    // 376,796 vs 376,790: pixels on either side of a threshold in float and double).
    const double gpuCamera = double(gpu.rays.camera), cpuCamera = double(cpu.rays.camera);
    EXPECT_LE(std::abs(gpuCamera - cpuCamera), 0.005 * cpuCamera) << gpuCamera << " vs " << cpuCamera << " camera rays";
    ImageComparison c = compareImages(gpu.image, cpu.image);
    std::cout << "[ parity   ] adaptive showcase: " << c.summary() << "\n";
    EXPECT_TRUE(c.passes({})) << c.summary();
}

// Thin features on both backends, for each base: the thin poles at 96 x 72 (poles and wires under
// a quarter of a pixel: thin for bases 1, 2 and 4 alike, 257 pixels) list the same pixels, refine
// them as far (camera rays within 0.5 %, as the showcase's; equal in session 17) and give the
// same image.
TEST(SamplingParity, ThinFeaturesRefineAlikeOnBothBackendsForEveryBase) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene s = loadScene(test::sourcePath("scenes/aa/thin_poles.json"));
    s.width = 96;
    s.height = 72;
    s = withAa(s, AaMode::Adaptive);
    for (int base : {1, 2, 4}) {
        SCOPED_TRACE("base " + std::to_string(base));
        s.render.aa.baseSpp = base;
        const RenderResult gpu = test::renderWith(Backend::Vulkan, s), cpu = test::renderWith(Backend::Cpu, s);
        std::cout << "[ parity   ] thin poles, base " << base << ": " << cpu.adaptiveThinFeaturePixels
                  << " thin-feature pixels; camera rays " << gpu.rays.camera << " vs " << cpu.rays.camera << "\n";
        EXPECT_GT(cpu.adaptiveThinFeaturePixels, 0u);
        EXPECT_EQ(gpu.adaptiveThinFeaturePixels, cpu.adaptiveThinFeaturePixels);
        const double gpuCamera = double(gpu.rays.camera), cpuCamera = double(cpu.rays.camera);
        EXPECT_LE(std::abs(gpuCamera - cpuCamera), 0.005 * cpuCamera) << gpuCamera << " vs " << cpuCamera << " camera rays";
        ImageComparison c = compareImages(gpu.image, cpu.image);
        EXPECT_TRUE(c.passes({})) << c.summary();
    }
}

// The refinement's dispatches: a pixel at the base 2 fills the lanes of [2, 4) and [4, 8) (windows
// aligned to 8 gave it [0, 8) with two lanes idle), one at 8 starts [8, 16); odd bases and one
// lane a pixel cover every index once, in order.
TEST(LaneWindows, StartAtEachPowerOfTwoCountAndCoverEverySampleOnce) {
    using W = std::vector<LaneWindow>;
    EXPECT_EQ(laneWindows(2, 8, 8), (W{{2, 2}, {4, 4}}));
    EXPECT_EQ(laneWindows(2, 32, 8), (W{{2, 2}, {4, 4}, {8, 8}, {16, 8}, {24, 8}}));
    EXPECT_EQ(laneWindows(2, 16, 8), (W{{2, 2}, {4, 4}, {8, 8}}));
    EXPECT_EQ(laneWindows(4, 64, 4), (W{{4, 4}, {8, 4}, {12, 4}, {16, 4}, {20, 4}, {24, 4}, {28, 4}, {32, 4},
                                       {36, 4}, {40, 4}, {44, 4}, {48, 4}, {52, 4}, {56, 4}, {60, 4}}));
    EXPECT_EQ(laneWindows(3, 12, 8), (W{{3, 1}, {4, 4}, {8, 8}}));
    EXPECT_EQ(laneWindows(1, 4, 1), (W{{1, 1}, {2, 1}, {3, 1}}));
    EXPECT_TRUE(laneWindows(8, 8, 8).empty());
    for (int from : {1, 2, 3, 4}) {
        for (int lanes : {1, 2, 4, 8}) {
            int next = from;
            for (const LaneWindow& w : laneWindows(from, 1024, lanes)) {
                ASSERT_EQ(w.first, next) << "from " << from << ", " << lanes << " lanes";
                ASSERT_TRUE(w.lanes >= 1 && w.lanes <= lanes && (w.lanes & (w.lanes - 1)) == 0);
                ASSERT_EQ(w.first % w.lanes, 0) << "a window starts at a multiple of its lanes";
                next += w.lanes;
            }
            EXPECT_GE(next, 1024);
        }
    }
}

// The refinement's sample lanes (GpuRenderOptions::sampleLanes) trace a pixel's consecutive
// samples side by side in one dispatch and add them in ascending order: the image, the levels'
// lists and the rays are those of one dispatch per sample index, bit for bit, for base samples
// that do (2) and do not (1, 3) start at a multiple of the lanes.
TEST(SamplingParity, SampleLanesGiveTheImageOfOneDispatchPerSampleBitForBit) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const DeviceInfo& device = test::vulkanContext()->info();
    if (!device.subgroupShuffle || device.minSubgroupSize < 2) GTEST_SKIP() << "no subgroup shuffles";
    GpuRenderer renderer(*test::vulkanContext());
    Scene s = loadScene(test::sourcePath("scenes/showcase.json"));
    s.width = 80;
    s.height = 60;
    s = withAa(s, AaMode::Adaptive);
    for (int base : {2, 1, 3}) {
        s.render.aa.baseSpp = base;
        const RenderResult one = renderer.render(s, {.sampleLanes = 1});
        ASSERT_GT(one.adaptiveLevelPixels.at(1), 0u) << "a second level refines";
        for (std::uint32_t lanes = 2; lanes <= std::min(8u, device.minSubgroupSize); lanes *= 2) {
            const RenderResult r = renderer.render(s, {.sampleLanes = lanes});
            EXPECT_EQ(r.image.pixels, one.image.pixels) << "base " << base << ", " << lanes << " lanes";
            EXPECT_EQ(r.adaptiveLevelPixels, one.adaptiveLevelPixels) << "base " << base << ", " << lanes << " lanes";
            EXPECT_EQ(r.rays.camera, one.rays.camera) << "base " << base << ", " << lanes << " lanes";
            EXPECT_EQ(r.rays.total(), one.rays.total()) << "base " << base << ", " << lanes << " lanes";
        }
    }
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

TEST(SamplingParity, TilingDoesNotChangeSampledImages) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer renderer(*test::vulkanContext());
    for (AaMode mode : {AaMode::Uniform, AaMode::Adaptive}) {
        Scene s = withAa(edgeScene(), mode, 4);
        EXPECT_EQ(renderer.render(s, {.tileSize = 16}).image.pixels, renderer.render(s, {.tileSize = 128}).image.pixels)
            << aaModeName(mode);
    }
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

TEST(SamplingParity, EachAdaptiveLevelIsTimedWithinTheRender) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const Scene s = withAa(edgeScene(), AaMode::Adaptive);
    const RenderResult r = test::renderWith(Backend::Vulkan, s);
    if (r.adaptiveDetectSeconds < 0.0) GTEST_SKIP() << "the device cannot time compute";
    ASSERT_EQ(r.adaptiveLevelSeconds.size(), r.adaptiveLevelPixels.size());
    double levels = 0.0;
    for (double seconds : r.adaptiveLevelSeconds) {
        EXPECT_GE(seconds, 0.0);
        levels += seconds;
    }
    EXPECT_GT(r.adaptiveLevelSeconds[0], 0.0) << "level 1 refines the edges";
    EXPECT_LE(levels + r.adaptiveDetectSeconds, r.renderSeconds);
    EXPECT_TRUE(test::renderWith(Backend::Cpu, s).adaptiveLevelSeconds.empty());
    test::vulkanContext()->takeValidationMessages();
}

TEST(SamplingParity, LavapipeLoopLimitIsRefusedNotRenderedWrong) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    if (test::vulkanContext()->info().type != VK_PHYSICAL_DEVICE_TYPE_CPU) GTEST_SKIP() << "not a CPU device";
    // One camera ray whose tree runs far more than 65,535 loop iterations: a 64 x 64 area light
    // seen from a mirror floor and three mirrors.
    Scene s = test::sceneFromJson(R"({
      "image": {"width": 8, "height": 8}, "render": {"max_depth": 6},
      "materials": {"mirror": {"kr": 0.9}},
      "lights": [{"type": "area", "corner": [-2, 6, -2], "edge_u": [4, 0, 0], "edge_v": [0, 0, 4], "samples": [64, 64]}],
      "objects": [{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "mirror"},
                  {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "mirror"},
                  {"type": "sphere", "center": [2.2, 0, 0], "radius": 1, "material": "mirror"},
                  {"type": "sphere", "center": [-2.2, 0, 0], "radius": 1, "material": "mirror"}]})");
    try {
        GpuRenderer(*test::vulkanContext()).render(s);
        FAIL() << "rendered past the loop limit";
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find("65,535 loop iterations"), std::string::npos) << e.what();
    }
    test::vulkanContext()->takeValidationMessages();
}

}  // namespace
}  // namespace eclair
