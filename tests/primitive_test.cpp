// primitive_test.cpp — triangles, smooth triangles and open cones/cylinders against values
// computed by hand, on both backends, and watertightness where rays pass exactly through the
// vertices and edges of a mesh. Each hand-computed scene is one pixel whose ray hits a known point.
#include <cmath>
#include <iostream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "lab/stability_suite.h"
#include "test_support.h"

namespace eclair {
namespace {

using test::renderWith;

Material diffuseOnly(double kd = 1.0) {
    Material m;
    m.ka = m.ks = 0.0;
    m.kd = kd;
    m.diffuse = m.specular = Vec3(1.0);
    return m;
}

Scene onePixel(Vec3 from = {0, 0, -5}, Vec3 at = {0, 0, 0}) {
    Scene s = test::onePixelScene(from, at);
    s.background = {1.0, 0.0, 1.0};  // magenta: a miss
    s.materials.push_back(diffuseOnly());
    return s;
}

Triangle triangle(Vec3 a, Vec3 b, Vec3 c) {
    Triangle t;
    t.vertex = {a, b, c};
    return t;
}

class Primitives : public ::testing::TestWithParam<Backend> {
protected:
    void SetUp() override {
        if (GetParam() == Backend::Vulkan) ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    }
    Vec3 pixel(const Scene& s) { return Vec3(renderWith(GetParam(), s).image.at(0, 0)); }
};

void expectGrey(const Vec3& actual, double expected) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected, 2e-6 + 2e-5 * expected) << "channel " << c;
}

TEST_P(Primitives, TriangleIsLambertLitFromEitherSide) {
    for (bool flipped : {false, true}) {
        Scene s = onePixel();
        Triangle t = triangle({-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
        if (flipped) std::swap(t.vertex[1], t.vertex[2]);
        s.triangles.push_back(t);
        s.pointLights.push_back({Vec3(std::sin(M_PI / 3), 0, -std::cos(M_PI / 3)) * 10.0, Vec3(1.0), {1, 0, 0}});
        expectGrey(pixel(s), 0.5);  // N.L = cos 60
    }
}

TEST_P(Primitives, SmoothTriangleShadesWithTheInterpolatedNormal) {
    Scene s = onePixel();
    Triangle t = triangle({-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
    const Vec3 tilted(std::sin(M_PI / 6), 0, -std::cos(M_PI / 6));  // 30 degrees towards +x
    t.normal = {tilted, tilted, tilted};
    t.smooth = true;
    s.triangles.push_back(t);
    s.pointLights.push_back({tilted * 10.0, Vec3(1.0), {1, 0, 0}});
    expectGrey(pixel(s), 1.0);  // faceted it would be cos 30
}

TEST_P(Primitives, CylinderIsHitAtItsRadius) {
    Scene s = onePixel();
    s.cones.push_back({{0, -2, 0}, 1.0, {0, 2, 0}, 1.0, 0});
    const Vec3 light(3, 0, -4);
    s.pointLights.push_back({light, Vec3(1.0), {1, 0, 0}});
    const Vec3 p(0, 0, -1), n(0, 0, -1);
    expectGrey(pixel(s), glm::dot(n, glm::normalize(light - p)));
}

TEST_P(Primitives, ConeNormalLeansWithTheSlope) {
    Scene s = onePixel();
    // Radius 1 at y = -1 to 0.5 at y = 1: 0.75 at y = 0, slope k = -1/4.
    s.cones.push_back({{0, -1, 0}, 1.0, {0, 1, 0}, 0.5, 0});
    const Vec3 light(2, 5, -6);
    s.pointLights.push_back({light, Vec3(1.0), {1, 0, 0}});
    const Vec3 p(0, 0, -0.75), n = glm::normalize(Vec3(0, 0.25, -1));
    expectGrey(pixel(s), glm::dot(n, glm::normalize(light - p)));
}

TEST_P(Primitives, OpenCylinderHasNoCaps) {
    Scene s = onePixel({0, 5, 0.001}, {0, 0, 0});
    s.cones.push_back({{0, -1, 0}, 1.0, {0, 1, 0}, 1.0, 0});
    Vec3 c = pixel(s);
    EXPECT_EQ(c, Vec3(1, 0, 1)) << "the ray down the axis must leave through the open ends";
}

TEST_P(Primitives, RayThroughASharedEdgeOrVertexHits) {
    // A quad split along its diagonal, aimed at the diagonal's midpoint; a fan of six triangles
    // aimed at their shared vertex.
    Scene quad = onePixel({0.3, 0.2, -5}, {0, 0, 0});
    quad.triangles.push_back(triangle({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}));
    quad.triangles.push_back(triangle({-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}));
    quad.ambient = Vec3(1.0);
    quad.materials[0].ka = 0.5;
    expectGrey(pixel(quad), 0.5);

    Scene fan = onePixel({0.3, -0.7, -5}, {0.1, 0.2, 0.3});
    fan.ambient = Vec3(1.0);
    fan.materials[0].ka = 0.5;
    const Vec3 centre(0.1, 0.2, 0.3);
    for (int k = 0; k < 6; ++k) {
        double a0 = k * M_PI / 3, a1 = (k + 1) * M_PI / 3;
        fan.triangles.push_back(triangle(centre, centre + Vec3(std::cos(a0), std::sin(a0), 0.2 * k),
                                         centre + Vec3(std::cos(a1), std::sin(a1), 0.2 * (k + 1) * (k < 5))));
    }
    expectGrey(pixel(fan), 0.5);
}

// A height-field mesh in front of the camera whose vertices lie on every other pixel's camera
// ray, at random depths: each pixel in between aims exactly (before rounding) at an edge, each
// pixel on the grid at a vertex (the stability suite's S7 scene). No interior pixel may show the
// background.
TEST_P(Primitives, MeshIsWatertightForRaysThroughVerticesAndEdges) {
    const unsigned seed = 20261214;
    std::cout << "[ seed     ] " << seed << "\n";
    const Scene s = vertexAimedMeshScene(Vec3(0.0), seed);
    ASSERT_EQ(s.triangles.size(), 2u * 32u * 32u);
    RenderResult r = renderWith(GetParam(), s);
    int leaks = 0;
    for (int y = 1; y + 1 < s.height; ++y) {
        for (int x = 1; x + 1 < s.width; ++x) {
            if (Vec3(r.image.at(x, y)) == s.background) {
                if (++leaks <= 5) ADD_FAILURE() << "leak at pixel (" << x << ", " << y << "), seed " << seed;
            }
        }
    }
    EXPECT_EQ(leaks, 0) << "of " << (s.width - 2) * (s.height - 2) << " interior pixels";
}

INSTANTIATE_TEST_SUITE_P(Backends, Primitives, ::testing::Values(Backend::Cpu, Backend::Vulkan),
                         [](const auto& p) { return std::string(test::backendName(p.param)); });

}  // namespace
}  // namespace eclair
