// exact_oracle_test.cpp — the CPU reference against hand-computed pixel values (Lambert, a
// contact shadow, a mirror, a glass slab 1e-4 thick), at the origin and far from it: the reference
// is the truth to ~1e-6 wherever the scene is; the GPU to float precision.
#include <cmath>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.h"
#include "scene/camera_relative.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

// One pixel whose centre ray goes from `from` exactly through `at`.
Scene onePixel(const Vec3& from, const Vec3& at) {
    Scene s = test::onePixelScene(from, at);
    s.render.maxDepth = 4;
    return s;
}

Material lambert(const Vec3& colour, double ka = 0.0) {
    Material m;
    m.ka = ka;
    m.kd = 1.0;
    m.ks = 0.0;
    m.diffuse = colour;
    return m;
}

Material glow(const Vec3& colour) {
    Material m;
    m.ka = 1.0;
    m.kd = m.ks = 0.0;
    m.diffuse = colour;
    return m;
}

struct OracleCase {
    const char* name;
    Scene scene;
    Vec3 expected;
};

// The cases, with their answers worked by hand.
std::vector<OracleCase> oracleCases() {
    std::vector<OracleCase> cases;
    const Vec3 sd(1.0, 0.5, 0.25);
    {  // A floor point lit from (3, 4, 0): N.L = 4/5.
        Scene s = onePixel({0, 2, -2}, {0, 0, 0});
        s.materials = {lambert(sd)};
        s.planes.push_back({{0, 0, 0}, {0, 1, 0}, 0});
        s.pointLights.push_back({{3, 4, 0}, Vec3(1.0), {1, 0, 0}});
        cases.push_back({"Lambert", s, 0.8 * sd});
    }
    // A unit sphere resting on the floor at the origin, a light straight above it.
    auto resting = [&](const Vec3& at) {
        Scene s = onePixel({at.x + 0.5, 0.8, -3}, at);
        s.ambient = Vec3(0.5);
        s.materials = {lambert(sd, 0.2), glow({0, 0, 1})};
        s.planes.push_back({{0, 0, 0}, {0, 1, 0}, 0});
        s.spheres.push_back({{0, 1, 0}, 1.0, 1});
        s.pointLights.push_back({{0, 10, 0}, Vec3(1.0), {1, 0, 0}});
        return s;
    };
    cases.push_back({"contact shadow", resting({0, 0, -0.3}), 0.2 * 0.5 * sd});  // ambient only
    // 1.5 from the contact the light clears the sphere: N.L = 10 / |(-1.5, 10, 0)|.
    cases.push_back({"lit beside the sphere", resting({1.5, 0, 0}), 0.2 * 0.5 * sd + (10.0 / std::hypot(1.5, 10.0)) * sd});
    {  // A mirror floor (kr 0.75) at 45 degrees reflects a glowing wall.
        Scene s = onePixel({0, 1, -1}, {0, 0, 0});
        s.ambient = Vec3(1.0);
        Material mirror = glow(Vec3(0.0));
        mirror.ka = 0.0;
        mirror.kr = 0.75;
        s.materials = {mirror, glow(sd)};
        s.planes.push_back({{0, 0, 0}, {0, 1, 0}, 0});
        s.planes.push_back({{0, 0, 3}, {0, 0, -1}, 1});
        cases.push_back({"mirror", s, 0.75 * sd});
    }
    {  // A glass slab 1e-4 thick (kt 0.9, nothing local) in front of a glowing wall: 0.9^2.
        Scene s = onePixel({0.3, 0.2, -3}, {0, 0, 0});
        s.ambient = Vec3(1.0);
        Material glass = glow(Vec3(0.0));
        glass.ka = 0.0;
        glass.kt = 0.9;
        glass.ior = 1.5;
        s.materials = {glass, glow(sd)};
        s.planes.push_back({{0, 0, 0}, {0, 0, -1}, 0});
        s.planes.push_back({{0, 0, 1e-4}, {0, 0, 1}, 0});
        s.planes.push_back({{0, 0, 2}, {0, 0, -1}, 1});
        cases.push_back({"glass slab 1e-4 thick", s, 0.81 * sd});
    }
    return cases;
}

const Vec3 kOffsets[] = {Vec3(0.0), Vec3(1e3), Vec3(1e4), Vec3(1e5), Vec3(1e5, -3e4, 7e3)};

TEST(ExactOracle, CpuReferenceMatchesHandComputedPixelsWhereverTheSceneIs) {
    for (const OracleCase& c : oracleCases()) {
        for (const Vec3& t : kOffsets) {
            const Scene s = translatedScene(c.scene, t);
            Tally tally;
            const Vec3 pixel = CpuRenderer(s, 1).tracePixel(0, 0, tally);
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(pixel[k], c.expected[k], 1e-6 * std::abs(c.expected[k]) + 1e-12)
                    << c.name << " translated by (" << t.x << ", " << t.y << ", " << t.z << "), channel " << k;
            }
        }
    }
}

TEST(ExactOracle, VulkanMatchesHandComputedPixelsToFloatPrecisionWhereverTheSceneIs) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    for (const OracleCase& c : oracleCases()) {
        for (const Vec3& t : kOffsets) {
            const Vec3 pixel(gpu.render(translatedScene(c.scene, t)).image.at(0, 0));
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(pixel[k], c.expected[k], 2e-5 * std::abs(c.expected[k]) + 2e-6)
                    << c.name << " translated by (" << t.x << ", " << t.y << ", " << t.z << "), channel " << k;
            }
        }
    }
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

}  // namespace
}  // namespace eclair
