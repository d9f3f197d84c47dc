// gpu_layout_test.cpp — the std430 records are pinned by static_asserts in gpu_types.h; here we
// check that packing fills them as the shaders expect and that the stack limit is enforced.
#include <cmath>

#include <limits>

#include <gtest/gtest.h>

#include "cpu/cpu_geometry.h"
#include "scene/errors.h"
#include "test_support.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/kernel_specialization.h"

namespace eclair {
namespace {

TEST(GpuLayout, RecordSizesMatchTheShaderBudget) {
    EXPECT_EQ(sizeof(gpu::FrameUniforms), 176u);
    EXPECT_EQ(sizeof(gpu::PixelSamples), 48u);
    EXPECT_EQ(sizeof(gpu::AdaptiveControl), 176u);
    EXPECT_EQ(sizeof(gpu::TilePush), 48u);
    EXPECT_EQ(sizeof(gpu::RayCounters), 96u);
    EXPECT_EQ(sizeof(gpu::Material), 64u);
    EXPECT_EQ(sizeof(gpu::Primitive), 48u);
    EXPECT_EQ(sizeof(gpu::VertexNormals), 48u);
    EXPECT_EQ(sizeof(gpu::BvhNode), 64u);
    EXPECT_EQ(sizeof(gpu::Plane), 32u);
    EXPECT_EQ(sizeof(gpu::PointLight), 48u);
    EXPECT_EQ(sizeof(gpu::AreaLight), 80u);
    EXPECT_EQ(alignof(gpu::Material), 16u);
}

TEST(GpuLayout, SpawnErrorBoundsCountRoundingsOfHalfAFloatUlp) {
    EXPECT_EQ(gpu::kFloatUnitRoundoff, std::numeric_limits<float>::epsilon() / 2.0f);
    EXPECT_EQ(gpu::kNaiveScaledOffset & (gpu::kNaiveOffset | gpu::kNaiveCone | gpu::kNaiveBruteForce), 0u);
}

TEST(GpuLayout, PackSceneFillsEveryRecord) {
    Scene s = test::sceneFromJson(R"({
      "camera": {"from": [0,0,-4], "at": [0,0,0], "fov": 90},
      "image": {"width": 200, "height": 100},
      "render": {"max_depth": 3, "min_weight": 0.25, "ray_attenuation": [1, 0.5, 0.25]},
      "materials": {"glass": {"kd": 0.25, "ks": 0.5, "n": 7, "kr": 0.125, "kt": 0.75, "ior": 1.5,
                              "diffuse": [1, 0.5, 0.25], "fresnel": true}},
      "lights": [{"type": "area", "corner": [0,4,0], "edge_u": [1,0,0], "edge_v": [0,0,1],
                  "samples": [4, 2], "intensity": [8, 8, 8]}],
      "objects": [{"type": "sphere", "center": [1,2,3], "radius": 0.5, "material": "glass"}]})");
    GpuSceneData d = packScene(s, false);  // world coordinates, as given
    EXPECT_EQ(d.frame.width, 200u);
    EXPECT_EQ(d.frame.maxDepth, 3u);
    EXPECT_FLOAT_EQ(d.frame.minWeight, 0.25f);
    EXPECT_EQ(d.frame.rayAttenuation, gpu::vec3(1, 0.5, 0.25));
    EXPECT_FLOAT_EQ(d.frame.axisV.y, 1.0f);   // tan(45 degrees)
    EXPECT_FLOAT_EQ(d.frame.axisU.x, -2.0f);  // aspect 2, u = w x up = -x
    EXPECT_EQ(d.frame.primitiveCount, 1u);
    EXPECT_EQ(d.frame.areaLightCount, 1u);
    ASSERT_EQ(d.materials.size(), 1u);
    EXPECT_FLOAT_EQ(d.materials[0].fresnelF0, 0.04f);
    EXPECT_EQ(d.materials[0].fresnel, 1u);
    EXPECT_FLOAT_EQ(d.materials[0].kt, 0.75f);
    EXPECT_FLOAT_EQ(d.materials[0].shininess, 7.0f);
    EXPECT_EQ(d.primitives[0].a, gpu::vec3(1, 2, 3));
    EXPECT_FLOAT_EQ(d.primitives[0].b.x, 0.5f);
    EXPECT_EQ(d.primitives[0].tag >> gpu::kPrimitiveKindShift, gpu::kPrimitiveSphere);
    EXPECT_TRUE(d.vertexNormals.empty());
    EXPECT_EQ(d.areaLights[0].samplesU, 4u);
    EXPECT_EQ(d.areaLights[0].sampleIntensity, gpu::vec3(1.0f));  // 8 / (4 x 2)
}

TEST(GpuLayout, PackSceneMovesTheCameraToTheOriginInDouble) {
    Scene s;
    s.camera = {{1e5 + 0.25, -3e4, 7e3}, {1e5 + 0.25, -3e4, 7e3 + 1}, {0, 1, 0}, 40.0};
    s.materials.resize(1);
    s.spheres.push_back({{1e5 + 0.5, -3e4 + 2, 7e3 + 10}, 0.5, 0});
    s.planes.push_back({{1e5 + 50, -3e4 - 1, 7e3 - 50}, {0, 1, 0}, 0});  // a far point of the plane
    s.pointLights.push_back({{1e5, -3e4 + 5, 7e3}, Vec3(1.0), {1, 0, 0}});
    GpuSceneData d = packScene(s);
    EXPECT_EQ(gpu::vec3(d.frame.eye), gpu::vec3(0.0f));
    EXPECT_EQ(d.primitives[0].a, gpu::vec3(0.25f, 2.0f, 10.0f));  // exact in double, then in float
    EXPECT_EQ(d.planes[0].point, gpu::vec3(0.0f, -1.0f, 0.0f));   // the plane's point nearest the camera
    EXPECT_EQ(d.pointLights[0].position, gpu::vec3(-0.25f, 5.0f, 0.0f));
    GpuSceneData world = packScene(s, false);
    EXPECT_NE(world.primitives[0].a, d.primitives[0].a);
}

TEST(GpuLayout, PackSceneTagsEveryPrimitiveKind) {
    Scene s;
    s.materials.resize(3);
    Triangle t;
    t.vertex = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    t.normal = {Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 1)};
    t.smooth = true;
    t.material = 2;
    s.triangles.push_back(t);
    s.cones.push_back({Vec3(0, 0, 5), 1.0, Vec3(0, 0, 7), 0.5, 1});
    GpuSceneData d = packScene(s, false);
    ASSERT_EQ(d.primitives.size(), 2u);
    ASSERT_EQ(d.vertexNormals.size(), 2u);  // one record per primitive once any is smooth
    int seen = 0;
    for (std::size_t i = 0; i < d.primitives.size(); ++i) {
        const gpu::Primitive& p = d.primitives[i];
        gpu::uint kind = p.tag >> gpu::kPrimitiveKindShift;
        if (kind == gpu::kPrimitiveTriangle) {
            EXPECT_EQ(p.tag & gpu::kPrimitiveMaterialMask, 2u);
            EXPECT_NE(p.tag & gpu::kPrimitiveSmoothBit, 0u);
            EXPECT_EQ(gpu::vec3(p.c), gpu::vec3(0, 1, 0));
            EXPECT_EQ(gpu::vec3(d.vertexNormals[i].n2), gpu::vec3(0, 0, 1));
            seen |= 1;
        } else {
            ASSERT_EQ(kind, gpu::kPrimitiveCone);
            EXPECT_EQ(p.tag & gpu::kPrimitiveMaterialMask, 1u);
            EXPECT_EQ(p.b, gpu::vec4(0, 0, 1, 2));        // unit axis, length
            EXPECT_EQ(p.c, gpu::vec4(1, 0.5f, 0, 2));     // radii, the whole axis (an axis-aligned cone is not split)
            seen |= 2;
        }
    }
    EXPECT_EQ(seen, 3);
}

TEST(GpuLayout, PackSceneRefusesABvhDeeperThanTheTraversalStack) {
    // Spheres at x = 2^-k: every split can only peel off the outermost few, so the tree is about
    // as deep as there are spheres.
    Scene s;
    s.materials.resize(1);
    for (int k = 0; k < 300; ++k) s.spheres.push_back({Vec3(std::ldexp(1.0, -k), 0, 0), std::ldexp(0.1, -k), 0});
    try {
        packScene(s);
        FAIL() << "no error";
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find("exceeds the shader's traversal stack of 64"), std::string::npos) << e.what();
    }
}

TEST(GpuLayout, StackSizeFollowsMaxDepthAndIsChecked) {
    auto stackFor = [](int maxDepth) {
        return specializationFor(SceneFeatures{}, RenderSettings{.maxDepth = maxDepth}, GpuRenderOptions{}, DeviceInfo{},
                                 gpu::kPassImage)[gpu::kSpecStackSize];
    };
    EXPECT_EQ(stackFor(0), 1u);
    EXPECT_EQ(stackFor(5), 6u);
    EXPECT_EQ(stackFor(31), gpu::kMaxStackSize);
    EXPECT_THROW(stackFor(32), UnsupportedError);
}

}  // namespace
}  // namespace eclair
