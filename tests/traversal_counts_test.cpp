// traversal_counts_test.cpp — the shader's per-ray-class traversal counts (kSpecCountNodes,
// RenderResult::traversal, `eclair-lab bench-counts`) on a scene whose counts are known exactly,
// that they are compiled out of every default pipeline, and the POV-Ray +GS statistics reader.
#include <string>

#include <gtest/gtest.h>

#include "gpu_types.h"
#include "lab/povray_statistics.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/kernel_specialization.h"

namespace eclair {
namespace {

// 8x8 pixels, fov 30 from 5 units away: pixel centres leave the axis at tan(15 deg) (2i + 1 - 8) / 8
// per unit, so the sphere's box [-0.3, 0.3]^3 is entered (at z = -0.3, where the ray is widest
// inside it) by the centre 2x2 rays only: 4.7 * 0.268 / 8 = 0.157 < 0.3 < 4.7 * 0.268 * 3 / 8 =
// 0.472. Those four hit the sphere (0.24 from its centre) and each sends one shadow ray to the
// light behind the camera; it starts inside the box. The plane behind the camera faces away from
// every ray and lies beyond the light. One primitive: a BVH of one node (leaf left, right empty).
constexpr const char* kOneSphereScene = R"({
  "camera": {"from": [0, 0, -5], "at": [0, 0, 0], "fov": 30},
  "image": {"width": 8, "height": 8},
  "materials": {"matte": {"ka": 0.1, "kd": 0.9}},
  "lights": [{"type": "point", "position": [0, 0, -10], "intensity": [1, 1, 1]}],
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.3, "material": "matte"},
              {"type": "plane", "point": [0, 0, -20], "normal": [0, 0, -1], "material": "matte"}]})";

TEST(TraversalCounts, OneSphereSceneCountsEveryNodeAndTestExactly) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const Scene s = test::sceneFromJson(kOneSphereScene);
    GpuRenderer gpu(*test::vulkanContext());
    const RenderResult r = gpu.render(s, {.countNodes = true});
    ASSERT_EQ(r.bvh.nodes, 1u);
    EXPECT_EQ(r.rays.camera, 64u);
    EXPECT_EQ(r.rays.shadow, 4u);
    EXPECT_EQ(r.rays.reflected + r.rays.refracted, 0u);

    const TraversalCounts& camera = r.traversal[unsigned(TraversalClass::Camera)];
    EXPECT_EQ(camera.nodes, 64u);    // every camera ray fetches the root
    EXPECT_EQ(camera.spheres, 4u);   // the centre 2x2 enter the sphere's box
    EXPECT_EQ(camera.planes, 64u);   // every camera ray tests the plane
    EXPECT_EQ(camera.triangles + camera.cones, 0u);

    const TraversalCounts& shadow = r.traversal[unsigned(TraversalClass::Shadow)];
    EXPECT_EQ(shadow.nodes, 4u);
    EXPECT_EQ(shadow.spheres, 4u);
    EXPECT_EQ(shadow.planes, 4u);
    EXPECT_EQ(shadow.triangles + shadow.cones, 0u);

    const TraversalCounts& secondary = r.traversal[unsigned(TraversalClass::Secondary)];
    EXPECT_EQ(secondary.nodes + secondary.spheres + secondary.planes, 0u);
    EXPECT_EQ(r.bvhNodeVisits, 68u);  // the S10 total: all classes
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());

    // Off (the default), nothing is counted.
    const RenderResult plain = gpu.render(s, {});
    EXPECT_EQ(plain.traversal[0].nodes + plain.traversal[1].nodes + plain.traversal[0].planes, 0u);
    EXPECT_EQ(plain.bvhNodeVisits, 0u);
}

TEST(TraversalCounts, AreCompiledOutOfEveryDefaultPipeline) {
    const DeviceInfo lavapipe{.type = VK_PHYSICAL_DEVICE_TYPE_CPU, .subgroupAdd = false};
    const DeviceInfo discrete{.type = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, .subgroupAdd = true};
    for (const char* aa : {R"({"mode": "none"})", R"({"mode": "uniform", "spp": 4})", R"({"mode": "adaptive"})"}) {
        const Scene s = test::sceneFromJson(std::string(R"({"camera": {"from": [0,0,-5], "at": [0,0,0], "fov": 30},
          "image": {"width": 8, "height": 8}, "render": {"aa": )") + aa + R"(},
          "materials": {"m": {"kd": 1}}, "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}]})");
        for (const DeviceInfo& device : {lavapipe, discrete}) {
            const PipelineSpecializations p = pipelineSpecializations(s, GpuRenderOptions{}, device);
            for (const SpecializationValues* v : {&p.tracer, &p.refiner, &p.lists}) {
                EXPECT_EQ((*v)[gpu::kSpecCountNodes], 0u) << aa;
            }
        }
    }
}

// POV-Ray 3.7.0.10's +GS block for SPD rings-sf2 at 128x128 (+WT2 -A), as it printed it.
constexpr const char* kPovrayStatistics = R"(----------------------------------------------------------------------------
Render Statistics
Image Resolution 128 x 128
----------------------------------------------------------------------------
Pixels:            16384   Samples:               0   Smpls/Pxl: 0.00
Rays:              23719   Saved:               439   Max Level: 4/5
----------------------------------------------------------------------------
Ray->Shape Intersection          Tests       Succeeded  Percentage
----------------------------------------------------------------------------
Cone/Cylinder                   147442           23192     15.73
Sphere                            6946            1574     22.66
Triangle                         22839           12380     54.21
Bounding Box                   1748898          540459     30.90
----------------------------------------------------------------------------
Shadow Ray Tests:             54365   Succeeded:                 14163
Shadow Cache Hits:             8177
Reflected Rays:                7335
----------------------------------------------------------------------------
----------------------------------------------------------------------------
Render Time:
  Photon Time:      No photons
  Radiosity Time:   No radiosity
  Trace Time:       0 hours  0 minutes  0 seconds (0.676 seconds)
              using 2 thread(s) with 0.050 CPU-seconds total
POV-Ray finished
)";

TEST(PovrayStatistics, ReadsRaysShapeTestsAndTheShadowCache) {
    const auto p = parsePovrayStatistics(std::string("Parser Statistics\nTotal: 305\n") + kPovrayStatistics);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->rays, 23719u);
    EXPECT_EQ(p->shadowRayTests, 54365u);
    EXPECT_EQ(p->shadowCacheHits, 8177u);
    ASSERT_EQ(p->shapeTests.size(), 4u);
    EXPECT_EQ(p->shapeTests.at("Cone/Cylinder"), 147442u);
    EXPECT_EQ(p->shapeTests.at("Sphere"), 6946u);
    EXPECT_EQ(p->shapeTests.at("Triangle"), 22839u);
    EXPECT_EQ(p->shapeTests.at("Bounding Box"), 1748898u);
    EXPECT_DOUBLE_EQ(p->traceSeconds, 0.676);
    EXPECT_FALSE(parsePovrayStatistics("Parser Statistics\nRays: 5\n"));
}

}  // namespace
}  // namespace eclair
