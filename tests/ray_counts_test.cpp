// ray_counts_test.cpp — the rays a render reports, by kind, against counts known exactly: a
// horizon through the image where the sky's pixels trace one ray and the ground's a tree of
// three, so that on the GPU the lanes of one subgroup end their trees at different iterations
// (lavapipe once counted the last ray of such a lane twice, with a right image).
#include <string>

#include <gtest/gtest.h>

#include "test_support.h"

namespace eclair {
namespace {

// Looking along +z from the origin over the plane y = -1, 20 × 18 pixels: rows 0–8 (pixel
// centres above the horizon) see only the background, rows 9–17 the plane. An 18-pixel height
// puts the horizon between rows 8 and 9, inside lavapipe's 4 × 2 Morton blocks and 8 × 8
// workgroups. The light above the plane gives every ground hit one shadow ray; the plane's
// mirror child goes up and its refracted child down, and both miss.
Scene horizonScene(double kr, double kt) {
    Scene s = test::sceneFromJson(R"({
      "camera": {"from": [0, 0, 0], "at": [0, 0, 1], "fov": 60},
      "image": {"width": 20, "height": 18},
      "background": [0.2, 0.3, 0.5],
      "render": {"max_depth": 3},
      "materials": {"ground": {"kd": 0.6, "diffuse": [0.8, 0.7, 0.4]}},
      "lights": [{"type": "point", "position": [0, 10, 5]}],
      "objects": [{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "ground"}]})");
    s.materials[0].kr = kr;
    s.materials[0].kt = kt;
    s.materials[0].ior = 1.5;
    return s;
}

class RayCountsOfKnownTrees : public ::testing::TestWithParam<Backend> {
protected:
    void SetUp() override {
        if (GetParam() == Backend::Vulkan) ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    }
};

constexpr std::uint64_t kPixels = 20 * 18, kGroundPixels = 20 * 9;

TEST_P(RayCountsOfKnownTrees, GlassGroundCountsEachNodeOfItsThreeRayTreesOnce) {
    // The refracted child waits on the stack while the mirror child is traced.
    const RenderResult r = test::renderWith(GetParam(), horizonScene(0.5, 0.3));
    EXPECT_EQ(r.rays.camera, kPixels);
    EXPECT_EQ(r.rays.reflected, kGroundPixels);
    EXPECT_EQ(r.rays.refracted, kGroundPixels);
    EXPECT_EQ(r.rays.shadow, kGroundPixels);
}

TEST_P(RayCountsOfKnownTrees, MirrorGroundCountsEachNodeOfItsTwoRayTreesOnce) {
    const RenderResult r = test::renderWith(GetParam(), horizonScene(0.8, 0.0));
    EXPECT_EQ(r.rays.camera, kPixels);
    EXPECT_EQ(r.rays.reflected, kGroundPixels);
    EXPECT_EQ(r.rays.refracted, 0u);
    EXPECT_EQ(r.rays.shadow, kGroundPixels);
}

TEST_P(RayCountsOfKnownTrees, MatteGroundCountsOneRayATree) {
    // No reflection or refraction in the scene: the shader's tree is its camera ray, no loop.
    const RenderResult r = test::renderWith(GetParam(), horizonScene(0.0, 0.0));
    EXPECT_EQ(r.rays.camera, kPixels);
    EXPECT_EQ(r.rays.reflected, 0u);
    EXPECT_EQ(r.rays.refracted, 0u);
    EXPECT_EQ(r.rays.shadow, kGroundPixels);
}

INSTANTIATE_TEST_SUITE_P(Backends, RayCountsOfKnownTrees, ::testing::Values(Backend::Cpu, Backend::Vulkan),
                         [](const auto& p) { return std::string(test::backendName(p.param)); });

}  // namespace
}  // namespace eclair
