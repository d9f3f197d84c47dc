// camera_hits_test.cpp — the image pass split in two (GpuRenderOptions::cameraHitsFirst:
// kPassCameraHits lists the camera rays that hit, kPassShadeHits traces the rest of their ray
// trees) gives the one-pass image and ray counts bit for bit, over tiles, samples, empty and full
// lists; and the plan uses it only where it applies. Planted, each fails the first test: the
// shading pass reading a pixel's slot as if the tile were transposed (263 to 3,070 pixels differ
// per scene and tile), the camera ray counted again by the shading pass (the showcase: 6,144
// camera rays for 3,072), the list not emptied after a sample (2,816 pixels differ, shadow rays
// 219,648 for 68,989).
#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "test_support.h"
#include "vulkan/frame_plan.h"
#include "vulkan/gpu_renderer.h"

#include "gpu_types.h"

namespace eclair {
namespace {

void expectSameRender(GpuRenderer& gpu, const Scene& s, std::uint32_t tile, const std::string& what,
                      CameraHitSplit mode = CameraHitSplit::Always) {
    const RenderResult one = gpu.render(s, {.tileSize = tile, .cameraHitsFirst = CameraHitSplit::Never});
    const RenderResult split = gpu.render(s, {.tileSize = tile, .cameraHitsFirst = mode});
    EXPECT_EQ(test::differingPixels(split.image, one.image), 0) << what << ", tile " << tile;
    EXPECT_EQ(split.rays.camera, one.rays.camera) << what;
    EXPECT_EQ(split.rays.shadow, one.rays.shadow) << what;
    EXPECT_EQ(split.rays.reflected, one.rays.reflected) << what;
    EXPECT_EQ(split.rays.refracted, one.rays.refracted) << what;
}

TEST(CameraHitsFirst, GivesTheOnePassImageAndRayCountsBitForBit) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    VulkanContext& context = *test::vulkanContext();
    GpuRenderer gpu(context);
    Scene uniform = test::sized(loadScene(test::sourcePath("scenes/features/refraction.json")), 40, 30);
    uniform.render.aa.mode = AaMode::Uniform;  // four sample indices: the list emptied between them
    uniform.render.aa.spp = 4;
    Scene centres = test::sized(loadScene(test::sourcePath("scenes/showcase.json")), 64, 48);  // every primitive and ray kind
    centres.render.aa.mode = AaMode::None;
    const Scene scenes[] = {centres, uniform,
                            test::sized(loadScene(test::sourcePath("scenes/features/area_light.json")), 48, 36),
                            test::sized(loadScene(test::sourcePath("scenes/features/transparent_shadows.json")), 48, 36),
                            test::sized(loadScene(test::sourcePath("scenes/meshes/icosphere.obj")), 45, 37),  // sky around it
                            test::sized(loadScene(test::sourcePath("scenes/spd/rings-sf2.nff")), 48, 48)};  // cones
    for (const Scene& s : scenes) {
        expectSameRender(gpu, s, 0, s.sourcePath);
        expectSameRender(gpu, s, 16, s.sourcePath);  // many tiles, partial ones at the edges
    }
    for (const std::string& m : context.takeValidationMessages()) ADD_FAILURE() << m;
}

TEST(CameraHitsFirst, SplitsTheTilesTheSceneCoversAtMostHalfOf) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    VulkanContext& context = *test::vulkanContext();
    GpuRenderer gpu(context);
    // The icosphere in the middle of the frame: its corner tiles split, its middle ones do not,
    // and a frame needs both kinds of pipeline.
    const Scene s = test::sized(loadScene(test::sourcePath("scenes/meshes/icosphere.obj")), 64, 48);
    const FramePlan plan = planFrame(s, {.tileSize = 16}, context.info(), context.limits().maxStorageBufferRange);
    int split = 0, whole = 0;
    for (const PixelWindow& t : tilesOf(plan)) (splitsTile(plan, t) ? split : whole) += 1;
    EXPECT_GT(split, 0);
    EXPECT_GT(whole, 0);
    expectSameRender(gpu, s, 16, s.sourcePath, CameraHitSplit::WhereSparse);
    // Tile by tile: at most half covered splits, more does not.
    FramePlan p{.cameraHitsFirst = true, .covered = {0, 0, 8, 16}};
    EXPECT_TRUE(splitsTile(p, {0, 0, 16, 16}));   // half
    EXPECT_FALSE(splitsTile(p, {0, 0, 15, 16}));  // more than half
    EXPECT_TRUE(splitsTile(p, {16, 0, 32, 16}));  // none
    p.cameraHitsFirst = false;
    EXPECT_FALSE(splitsTile(p, {16, 0, 32, 16}));
    p = FramePlan{.cameraHitsFirst = true, .splitEveryTile = true, .covered = {0, 0, 16, 16}};
    EXPECT_TRUE(splitsTile(p, {0, 0, 16, 16}));
    for (const std::string& m : context.takeValidationMessages()) ADD_FAILURE() << m;
}

TEST(CameraHitsFirst, HandlesAnEmptyAndAFullList) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    VulkanContext& context = *test::vulkanContext();
    GpuRenderer gpu(context);
    // The camera looks away from the sphere: no camera ray hits, the shading pass has no workgroup.
    Scene sky = test::sceneFromJson(R"({
      "camera": {"from": [0, 0, 0], "at": [0, 0, -1], "fov": 40},
      "image": {"width": 24, "height": 16},
      "background": [0.25, 0.5, 0.75],
      "materials": {"m": {"kd": 0.8}},
      "lights": [{"type": "point", "position": [0, 5, 0]}],
      "objects": [{"type": "sphere", "center": [0, 0, 5], "radius": 1, "material": "m"}]})");
    const RenderResult none = gpu.render(sky, {.cameraHitsFirst = CameraHitSplit::Always});
    EXPECT_EQ(none.rays.camera, 24u * 16u);
    EXPECT_EQ(none.rays.shadow, 0u);
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 24; ++x) ASSERT_EQ(none.image.at(x, y), glm::vec3(0.25f, 0.5f, 0.75f)) << x << "," << y;
    }
    // A plane fills the view: every camera ray hits, every pixel is shaded from the list.
    Scene floor = test::sceneFromJson(R"({
      "camera": {"from": [0, 1, 0], "at": [0, 0, 0], "up": [0, 0, 1], "fov": 40},
      "image": {"width": 24, "height": 16},
      "materials": {"m": {"kd": 0.8}},
      "lights": [{"type": "point", "position": [0, 5, 0]}],
      "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"}]})");
    const RenderResult all = gpu.render(floor, {.cameraHitsFirst = CameraHitSplit::Always});
    EXPECT_EQ(all.rays.camera, 24u * 16u);
    EXPECT_EQ(all.rays.shadow, 24u * 16u);
    EXPECT_EQ(test::differingPixels(all.image, gpu.render(floor, {.cameraHitsFirst = CameraHitSplit::Never}).image), 0);
    for (const std::string& m : context.takeValidationMessages()) ADD_FAILURE() << m;
}

TEST(CameraHitsFirst, FollowsTheDeviceTheOptionAndThePass) {
    const DeviceInfo cpu{.type = VK_PHYSICAL_DEVICE_TYPE_CPU}, gpu{.type = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU};
    const std::uint64_t range = 1u << 27;
    Scene s = test::sized(Scene{}, 64, 48);
    EXPECT_TRUE(planFrame(s, {}, cpu, range).cameraHitsFirst);
    EXPECT_FALSE(planFrame(s, {}, cpu, range).splitEveryTile);  // where sparse
    EXPECT_TRUE(planFrame(s, {.cameraHitsFirst = CameraHitSplit::Always}, cpu, range).splitEveryTile);
    EXPECT_FALSE(planFrame(s, {}, gpu, range).cameraHitsFirst);
    EXPECT_TRUE(planFrame(s, {.cameraHitsFirst = CameraHitSplit::Always}, gpu, range).cameraHitsFirst);
    EXPECT_FALSE(planFrame(s, {.cameraHitsFirst = CameraHitSplit::Never}, cpu, range).cameraHitsFirst);
    // Only the plain image pass: not with probes, a recorded tree, a layer or adaptive sampling.
    EXPECT_FALSE(planFrame(s, {.probe = true}, cpu, range).cameraHitsFirst);
    EXPECT_FALSE(planFrame(s, {.recordTree = GpuRenderOptions::TreeSample{1, 1, -1}}, cpu, range).cameraHitsFirst);
    EXPECT_FALSE(planFrame(s, {.layer = gpu::kLayerDiffuse}, cpu, range).cameraHitsFirst);
    Scene adaptive = s;
    adaptive.render.aa.mode = AaMode::Adaptive;
    EXPECT_FALSE(planFrame(adaptive, {}, cpu, range).cameraHitsFirst);
    // The list holds one tile's pixels after its head, and a tile's list fits one binding.
    const FramePlan plan = planFrame(s, {}, cpu, range);
    EXPECT_EQ(outputBytesOf(plan).cameraHits, sizeof(gpu::CameraHitHead) + 64u * 64u * sizeof(gpu::CameraHit));
    EXPECT_EQ(outputBytesOf(planFrame(s, {}, gpu, range)).cameraHits, sizeof(gpu::CameraHitHead) + sizeof(gpu::CameraHit));
    Scene big = test::sized(Scene{}, 4096, 4096);
    const std::uint64_t small = sizeof(gpu::CameraHitHead) + 100u * 100u * sizeof(gpu::CameraHit);
    const FramePlan clamped = planFrame(big, {.tileSize = 4096}, cpu, small);
    EXPECT_EQ(clamped.tile, 96u);  // the largest multiple of 8 whose square of hits fits after the head
    EXPECT_LE(outputBytesOf(clamped).cameraHits, small);
}

}  // namespace
}  // namespace eclair
