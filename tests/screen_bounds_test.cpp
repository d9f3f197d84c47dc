// screen_bounds_test.cpp — the pixels a camera ray can hit the scene in (coveredPixels): every
// pixel where a camera ray through its film square hits a sphere lies inside, the rectangle is
// tight to within its one-pixel margin, and what it cannot bound (a plane, a box reaching behind
// the eye) is the whole image. Planted: the film's y axis not flipped (fy = (1 + sy) h / 2) puts
// 3,205 and 4,773 hit film positions outside for the two spheres off the axis. (The one-pixel
// margin, for rounding, is not what these spheres need: their boxes project wider than they do.)
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "scene/screen_bounds.h"
#include "test_support.h"

namespace eclair {
namespace {

// Whether the unit-direction ray from `o` hits the sphere (c, r) in front of o.
bool hitsSphere(const Vec3& o, const Vec3& d, const Vec3& c, double r) {
    const Vec3 oc = o - c;
    const double b = glm::dot(oc, d), q = glm::dot(oc, oc) - r * r;
    const double disc = b * b - q;
    return disc >= 0.0 && -b + std::sqrt(disc) > 0.0;
}

TEST(CoveredPixels, HoldEveryPixelWhoseCameraRaysHitTheScene) {
    for (const Vec3& centre : {Vec3(0.0), Vec3(1.5, -0.7, 0.5), Vec3(-2.6, 1.9, -1.0)}) {
        Scene s = test::sceneFromJson(R"({
          "camera": {"from": [0.3, 0.4, -6], "at": [0, 0, 0], "up": [0.1, 1, 0], "fov": 45},
          "image": {"width": 80, "height": 60},
          "materials": {"m": {"kd": 0.8}},
          "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "m"}]})");
        s.spheres[0].center = centre;
        const PixelWindow w = coveredPixels(s);
        const CameraBasis camera = cameraBasis(s.camera, s.width, s.height);
        int hits = 0, outside = 0;
        PixelWindow hit{.x0 = s.width, .y0 = s.height, .x1 = 0, .y1 = 0};
        for (int y = 0; y < s.height; ++y) {
            for (int x = 0; x < s.width; ++x) {
                for (double f : {0.0, 0.25, 0.5, 0.75, 0.999}) {
                    for (double g : {0.0, 0.25, 0.5, 0.75, 0.999}) {
                        if (!hitsSphere(s.camera.from, camera.direction(x + f, y + g), centre, 0.8)) continue;
                        ++hits;
                        outside += x < w.x0 || x >= w.x1 || y < w.y0 || y >= w.y1;
                        hit = {std::min(hit.x0, x), std::min(hit.y0, y), std::max(hit.x1, x + 1), std::max(hit.y1, y + 1)};
                    }
                }
            }
        }
        EXPECT_GT(hits, 100);
        EXPECT_EQ(outside, 0) << formatWindow(w);
        // Tight: the sphere's box projects a little wider than the sphere, plus the margin.
        EXPECT_LE(overlapPixels(w, w), 2 * overlapPixels(hit, hit)) << formatWindow(w) << " vs " << formatWindow(hit);
        EXPECT_LT(overlapPixels(w, w), s.width * s.height / 2);
    }
}

TEST(CoveredPixels, AreTheWholeImageForAPlaneOrABoxBehindTheEyeAndNoneForNothing) {
    Scene s = test::sceneFromJson(R"({
      "camera": {"from": [0, 0, -6], "at": [0, 0, 0], "fov": 45},
      "image": {"width": 40, "height": 30},
      "materials": {"m": {"kd": 0.8}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.5, "material": "m"},
                  {"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "m"}]})");
    EXPECT_EQ(coveredPixels(s), wholeImage(40, 30));  // a plane reaches every direction's horizon
    s.planes.clear();
    EXPECT_NE(coveredPixels(s), wholeImage(40, 30));
    s.spheres[0].center = Vec3(0, 0, -6.2);  // around the eye
    EXPECT_EQ(coveredPixels(s), wholeImage(40, 30));
    s.spheres[0].center = Vec3(0, 0, -20);  // wholly behind it: still the whole image (not bounded)
    EXPECT_EQ(coveredPixels(s), wholeImage(40, 30));
    s.spheres[0].center = Vec3(40, 0, 0);  // in front, out of view
    EXPECT_EQ(coveredPixels(s), PixelWindow{});
    s.spheres.clear();
    EXPECT_EQ(coveredPixels(s), PixelWindow{});
    EXPECT_EQ(overlapPixels({0, 0, 10, 10}, {5, 5, 20, 20}), 25);
    EXPECT_EQ(overlapPixels({0, 0, 10, 10}, {10, 0, 20, 10}), 0);
}

}  // namespace
}  // namespace eclair
