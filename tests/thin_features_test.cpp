// thin_features_test.cpp — which pixels adaptive antialiasing lists for primitives narrower than
// the base samples' spacing (host/scene/thin_features.h): exact spans for a hand-projected pole,
// every pixel a thin primitive's surface projects into (randomized, seed printed), nothing for wide
// primitives or those not in front of the eye, the spacing that follows the base samples, and
// spans clipped to a region and merged.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "scene/camera_basis.h"
#include "scene/thin_features.h"

namespace eclair {
namespace {

// Looking down +z from the origin, fov 90: at depth z a unit spans 50 / z pixels of a 100 x 100
// image. The film's x runs along u = w x up = -x.
Scene straightAhead() {
    Scene s;
    s.camera = Camera{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 90.0};
    s.width = 100;
    s.height = 100;
    return s;
}

Cone pole(Vec3 base, Vec3 apex, double radius) {
    Cone c;
    c.base = base;
    c.apex = apex;
    c.baseRadius = c.apexRadius = radius;
    return c;
}

std::set<std::pair<int, int>> pixelsOf(const std::vector<PixelSpan>& spans) {
    std::set<std::pair<int, int>> out;
    for (const PixelSpan& s : spans) {
        for (int x = s.x0; x < s.x1; ++x) out.insert({x, s.y});
    }
    return out;
}

// A pole at depth 10 on the image's centre line, 0.05 px wide, from y = -1 to 1: film x = 50,
// film y 45 to 55. Its pixels are those whose centre lies within 0.025 + 0.7071 px of that
// segment: columns 49 and 50 (centres 49.5 and 50.5), rows 44 to 55 (centres 44.5 to 55.5).
TEST(ThinFeatures, AHandProjectedPoleListsTheTwoColumnsAroundIt) {
    Scene s = straightAhead();
    s.cones.push_back(pole({0, -1, 10}, {0, 1, 10}, 0.005));
    const std::vector<PixelSpan> spans = thinFeaturePixels(s, wholeImage(100, 100), 2);
    ASSERT_EQ(spans.size(), 12u);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(spans[std::size_t(i)], (PixelSpan{44 + i, 49, 51})) << "span " << i;
}

// Every point of a thin cone's or sphere's surface projects into a listed pixel: random thin
// primitives in front of a tilted camera, each surface sampled on a grid of 64 x 48 points, each
// point's film position (CameraBasis::film) checked against CameraBasis::direction.
TEST(ThinFeatures, EveryPixelAThinSurfaceProjectsIntoIsListed) {
    const std::uint32_t seed = std::random_device{}();
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Scene s;
    s.camera = Camera{{0.3, 1.1, -4}, {0, 0.5, 0}, {0.1, 1, 0}, 50.0};
    s.width = 160;
    s.height = 120;
    const CameraBasis camera = cameraBasis(s.camera, s.width, s.height);
    for (int i = 0; i < 40; ++i) {
        const Vec3 base{1.5 * unit(rng), 1.5 * unit(rng), 2.0 * unit(rng)};
        const Vec3 apex = base + Vec3{unit(rng), unit(rng), unit(rng)};
        // Radii up to 0.0008 at depth 1 or more: at most 0.21 px across, thin for two samples.
        Cone c = pole(base, apex, 0.0002 + 0.0003 * (unit(rng) + 1.0));
        c.apexRadius = 0.5 * c.baseRadius;
        s.cones.push_back(c);
        Sphere sphere;
        sphere.center = Vec3{1.5 * unit(rng), 1.5 * unit(rng), 2.0 * unit(rng)};
        sphere.radius = 0.0002 + 0.0003 * (unit(rng) + 1.0);
        s.spheres.push_back(sphere);
    }
    const std::set<std::pair<int, int>> listed = pixelsOf(thinFeaturePixels(s, wholeImage(s.width, s.height), 2));
    ASSERT_FALSE(listed.empty());
    int checked = 0;
    auto check = [&](const Vec3& p, const std::string& what) {
        const Vec3 d = p - s.camera.from;
        const auto [fx, fy, z] = camera.film(d);
        ASSERT_GT(z, 0.0) << what;
        ASSERT_LT(glm::length(camera.direction(fx, fy) - glm::normalize(d)), 1e-9) << what << ": film position inverted";
        if (fx < 0 || fy < 0 || fx >= s.width || fy >= s.height) return;
        ++checked;
        EXPECT_TRUE(listed.count({int(fx), int(fy)})) << what << " projects into pixel (" << int(fx) << ", " << int(fy)
                                                       << "), not listed (seed " << seed << ")";
    };
    for (std::size_t i = 0; i < s.cones.size(); ++i) {
        const Cone& c = s.cones[i];
        const Vec3 axis = glm::normalize(c.apex - c.base);
        const Vec3 e1 = glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
        const Vec3 e2 = glm::cross(axis, e1);
        for (int a = 0; a < 64; ++a) {
            const double t = a / 63.0, r = c.baseRadius + t * (c.apexRadius - c.baseRadius);
            for (int b = 0; b < 48; ++b) {
                const double phi = 2.0 * std::numbers::pi * b / 48.0;
                check(c.base + t * (c.apex - c.base) + r * (std::cos(phi) * e1 + std::sin(phi) * e2), "cone " + std::to_string(i));
            }
        }
    }
    for (std::size_t i = 0; i < s.spheres.size(); ++i) {
        for (int a = 0; a < 64; ++a) {
            const double theta = std::numbers::pi * a / 63.0;
            for (int b = 0; b < 48; ++b) {
                const double phi = 2.0 * std::numbers::pi * b / 48.0;
                const Vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
                check(s.spheres[i].center + s.spheres[i].radius * n, "sphere " + std::to_string(i));
            }
        }
    }
    EXPECT_GT(checked, 100000) << "most surface points are in the image";
}

// Off the view axis the film stretches a sphere's silhouette by 1 / cos theta (at the corners of
// a 100-degree view, 2.2 times): tiny spheres towards a wide view's corners, each at most 0.31 px
// across there, have every pixel their surface projects into listed. Planted, a radius bound
// without that stretch fails it.
TEST(ThinFeatures, ThinSpheresTowardsAWideViewsCornersAreListedWhereTheyShow) {
    const std::uint32_t seed = std::random_device{}();
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Scene s;
    s.camera = Camera{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 100.0};
    s.width = 160;
    s.height = 120;
    const CameraBasis camera = cameraBasis(s.camera, s.width, s.height);
    for (int i = 0; i < 400; ++i) {
        // Film position (sx, sy) in [-1, 1] with |sx| or |sy| above 0.8, depth 2.
        double sx = unit(rng), sy = unit(rng);
        (i % 2 ? sx : sy) = (unit(rng) < 0 ? -1.0 : 1.0) * (0.8 + 0.2 * std::abs(unit(rng)));
        const Vec3 direction = camera.w + camera.tanHalfFov * (sx * camera.aspect * camera.u + sy * camera.v);
        Sphere sphere;
        sphere.center = 2.0 * direction;
        sphere.radius = 0.0028;  // on the axis at depth 2: 0.14 px across
        s.spheres.push_back(sphere);
    }
    const std::set<std::pair<int, int>> listed = pixelsOf(thinFeaturePixels(s, wholeImage(s.width, s.height), 2));
    int checked = 0;
    for (const Sphere& sphere : s.spheres) {
        for (int a = 0; a < 48; ++a) {
            const double theta = std::numbers::pi * (a + 0.5) / 48.0;
            for (int b = 0; b < 48; ++b) {
                const double phi = 2.0 * std::numbers::pi * b / 48.0;
                const Vec3 p = sphere.center + sphere.radius * Vec3{std::sin(theta) * std::cos(phi), std::cos(theta),
                                                                    std::sin(theta) * std::sin(phi)};
                const auto [fx, fy, z] = camera.film(p);  // the eye at the origin
                if (fx < 0 || fy < 0 || fx >= s.width || fy >= s.height) continue;
                ++checked;
                ASSERT_TRUE(listed.count({int(fx), int(fy)})) << "a sphere's surface projects into pixel (" << int(fx) << ", "
                                                               << int(fy) << "), not listed (seed " << seed << ")";
            }
        }
    }
    EXPECT_GT(checked, 400000);
}

TEST(ThinFeatures, WidePrimitivesAndThoseNotInFrontOfTheEyeListNothing) {
    Scene s = straightAhead();
    s.cones.push_back(pole({0, -1, 10}, {0, 1, 10}, 0.2));         // 2 px wide
    s.cones.push_back(pole({0, 0, -1}, {0, 0, 10}, 0.001));        // starts behind the eye
    s.cones.push_back(pole({-5, 0, -3}, {-5, 1, -3}, 0.001));      // behind it
    Sphere big, behind, around;
    big.center = {1, 0, 10};
    big.radius = 0.1;                                               // 1 px across
    behind.center = {0, 0, -10};
    behind.radius = 0.001;
    around.center = {0, 0, 0.0005};
    around.radius = 0.001;                                          // holds the eye
    s.spheres = {big, behind, around};
    EXPECT_TRUE(thinFeaturePixels(s, wholeImage(100, 100), 2).empty());
}

// A tiny sphere 10^300 to the side at depth 1, one with a NaN centre (scene validation refuses
// those; this function must not care) and a wire whose near end projects a billion pixels off
// the image are left out, with no conversion of a huge or NaN film coordinate to a pixel index
// (UBSan checks that in the sanitized run).
TEST(ThinFeatures, FilmPositionsFarOffTheImageOrNotANumberListNothing) {
    Scene s = straightAhead();
    Sphere aside, undefined;
    aside.center = {-1e300, 0, 1};
    aside.radius = 1e-6;
    undefined.center = {std::nan(""), 0, 10};
    undefined.radius = 1e-6;
    s.spheres = {aside, undefined};
    s.cones.push_back(pole({1, 0, 1e-9}, {1, 0, 10}, 1e-15));
    EXPECT_TRUE(thinFeaturePixels(s, wholeImage(100, 100), 2).empty());
}

// A starfield: 200,000 tiny spheres over a 1024 x 1024 image make more spans than the Vulkan
// backend writes one by one; gaps are closed until they fit, and every star's pixel stays listed.
TEST(ThinFeatures, ManySpansCloseTheirGapsAndKeepEveryPixel) {
    Scene s = straightAhead();
    s.width = s.height = 1024;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 200000; ++i) {
        Sphere star;
        star.center = {10.0 * unit(rng), 10.0 * unit(rng), 10.0};
        star.radius = 0.001;
        s.spheres.push_back(star);
    }
    const std::vector<PixelSpan> spans = thinFeaturePixels(s, wholeImage(s.width, s.height), 2);
    EXPECT_LE(spans.size(), kMaxThinFeatureSpans);
    int widest = 0;
    for (const PixelSpan& span : spans) widest = std::max(widest, span.x1 - span.x0);
    std::cout << "[ spans    ] " << spans.size() << ", the widest " << widest << " px\n";
    EXPECT_GT(widest, 8) << "a star lists 2 columns at most: gaps were closed";
    std::vector<std::vector<char>> listed(1024, std::vector<char>(1024, 0));
    for (const PixelSpan& span : spans) {
        for (int x = span.x0; x < span.x1; ++x) listed[std::size_t(span.y)][std::size_t(x)] = 1;
    }
    const CameraBasis camera = cameraBasis(s.camera, s.width, s.height);
    for (const Sphere& star : s.spheres) {
        const auto [fx, fy, z] = camera.film(star.center - s.camera.from);
        ASSERT_TRUE(listed[std::size_t(fy)][std::size_t(fx)]) << "the star at film (" << fx << ", " << fy << ")";
    }
}

// 0.3 px wide: narrower than half the spacing of 2 samples (0.354 px) and of 1 (0.5 px), not of 4
// (0.25 px).
TEST(ThinFeatures, ThinMeansNarrowerThanHalfTheBaseSamplesSpacing) {
    Scene s = straightAhead();
    s.cones.push_back(pole({0, -1, 10}, {0, 1, 10}, 0.03));  // 2 x 50 x 0.03 / 9.97 = 0.301 px
    EXPECT_FALSE(thinFeaturePixels(s, wholeImage(100, 100), 1).empty());
    EXPECT_FALSE(thinFeaturePixels(s, wholeImage(100, 100), 2).empty());
    EXPECT_TRUE(thinFeaturePixels(s, wholeImage(100, 100), 4).empty());
}

// Two poles a pixel apart share their rows' spans; a region keeps the spans' pixels inside it.
TEST(ThinFeatures, SpansAreMergedAndClippedToTheRegion) {
    Scene s = straightAhead();
    s.cones.push_back(pole({0, -1, 10}, {0, 1, 10}, 0.005));        // columns 49-50
    s.cones.push_back(pole({-0.2, -1, 10}, {-0.2, 1, 10}, 0.005));  // film x 51 (u is -x): columns 50-51
    const std::vector<PixelSpan> whole = thinFeaturePixels(s, wholeImage(100, 100), 2);
    ASSERT_EQ(whole.size(), 12u);
    for (const PixelSpan& span : whole) EXPECT_EQ(span, (PixelSpan{span.y, 49, 52}));
    const PixelWindow region{.x0 = 50, .y0 = 40, .x1 = 90, .y1 = 50};
    std::set<std::pair<int, int>> expected;
    for (const auto& [x, y] : pixelsOf(whole)) {
        if (x >= region.x0 && x < region.x1 && y >= region.y0 && y < region.y1) expected.insert({x, y});
    }
    EXPECT_EQ(pixelsOf(thinFeaturePixels(s, region, 2)), expected);
    EXPECT_EQ(expected.size(), 12u) << "rows 44 to 49, columns 50 and 51";
}

}  // namespace
}  // namespace eclair
