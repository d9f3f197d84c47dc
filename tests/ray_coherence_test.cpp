// The kCoherence modes (Morton-ordered pixels, packet traversal of camera rays, leaves tested in
// batches by shadow and closest-hit rays, filled speculatively or not) and the spread order of
// workgroup rows (TilePush::groupRowStride) change which invocation traces which pixel and in
// which order a subgroup visits the BVH and tests its leaves, never a pixel: on meshes, on a scene of every
// primitive kind with mirrors and glass, and in an adaptive render, each mode's image is the
// one traced in order, bit for bit, in one tile and in several.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "test_support.h"
#include "scene/errors.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/kernel_specialization.h"

#include "gpu_types.h"

namespace eclair {
namespace {

void expectSameImageInEveryMode(const Scene& scene) {
    VulkanContext& context = *test::vulkanContext();
    GpuRenderer gpu(context);
    const RenderResult reference = gpu.render(scene, {.coherence = 0u, .spreadGroupRows = false});
    using namespace gpu;
    const std::uint32_t modes[] = {0u,
                                   kCoherenceMorton,
                                   kCoherencePacket,
                                   kCoherenceMorton | kCoherencePacket,
                                   kCoherenceShadowLeafBatches,
                                   kCoherenceShadowLeafBatches | kCoherenceSpeculativeLeaves,
                                   kCoherenceClosestLeafBatches,
                                   kCoherenceClosestLeafBatches | kCoherenceSpeculativeLeaves,
                                   kCoherenceClosestLeavesQueued,
                                   kCoherenceShadowLeavesQueued,
                                   kCoherenceMorton | kCoherenceClosestLeavesQueued | kCoherenceShadowLeavesQueued,
                                   kCoherenceBits};
    for (std::uint32_t bits : modes) {
        // Tile 0: the image in one tile (5 or 6 rows of workgroups); 32: tiles of 4 rows and fewer.
        for (std::uint32_t tile : {0u, 32u}) {
            GpuRenderOptions options{.tileSize = tile, .coherence = bits, .spreadGroupRows = true};
            const RenderResult r = gpu.render(scene, options);
            EXPECT_EQ(test::differingPixels(r.image, reference.image), 0) << scene.sourcePath << ", coherence " << bits << ", tile " << tile;
            EXPECT_EQ(r.rays.total(), reference.rays.total()) << scene.sourcePath << ", coherence " << bits << ", tile " << tile;
        }
    }
    for (const std::string& m : context.takeValidationMessages()) ADD_FAILURE() << m;
}

TEST(RayCoherence, EveryModeGivesTheDefaultImageOnAMesh) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    // 45 x 37: partial workgroups at the right and bottom edges.
    expectSameImageInEveryMode(test::sized(loadScene(test::sourcePath("scenes/meshes/icosphere.obj")), 45, 37));
}

TEST(RayCoherence, EveryModeGivesTheDefaultImageWithEveryPrimitiveAndRayKind) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    expectSameImageInEveryMode(test::sized(loadScene(test::sourcePath("scenes/showcase.json")), 64, 48));
}

TEST(RayCoherence, EveryModeGivesTheDefaultImageInAnAdaptiveRender) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene s = test::sized(loadScene(test::sourcePath("scenes/meshes.json")), 40, 32);
    s.render.aa.mode = AaMode::Adaptive;
    expectSameImageInEveryMode(s);
}

// 289 spheres on a floor under a 25 x 25-sample area light, 8 x 8 pixels: each pixel's 625
// shadow rays take short walks, most steps entering leaves, so queued leaves (one more loop
// iteration per leaf, as leaf batches add one per batch) bring the subgroups' loop counts near
// lavapipe's limit where the former walk stays under it (at 25 samples; at 27 both are refused).
Scene manyShortShadowWalks() {
    std::string spheres;
    for (int i = 0; i < 17; ++i) {
        for (int j = 0; j < 17; ++j) {
            spheres += R"(, {"type": "sphere", "center": [)" + std::to_string(i * 0.5 - 4) + ", -0.8, " +
                       std::to_string(j * 0.5 - 4) + R"(], "radius": 0.2, "material": "m"})";
        }
    }
    return test::sceneFromJson(R"({
      "image": {"width": 8, "height": 8}, "camera": {"from": [0, 3, -6], "at": [0, -1, 0], "fov": 50},
      "render": {"max_depth": 1}, "materials": {"m": {"kd": 0.8}},
      "lights": [{"type": "area", "corner": [-2, 6, -2], "edge_u": [4, 0, 0], "edge_v": [0, 0, 4], "samples": [25, 25]}],
      "objects": [{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "m"})" + spheres + "]}");
}

TEST(RayCoherence, QueuedLeavesNearTheLoopLimitFallBackToTheFormerWalk) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    VulkanContext& context = *test::vulkanContext();
    if (context.info().type != VK_PHYSICAL_DEVICE_TYPE_CPU) GTEST_SKIP() << "not a CPU device";
    const Scene s = manyShortShadowWalks();
    ASSERT_NE(defaultCoherence(context.info()) & gpu::kCoherenceShadowLeavesQueued, 0u);
    GpuRenderer gpu(context);
    // Chosen explicitly, the queue is refused (came near the limit), not rendered wrong.
    EXPECT_THROW(gpu.render(s, {.coherence = defaultCoherence(context.info())}), UnsupportedError);
    auto tracedAgain = [](const RenderResult& r) {
        return std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
            return n.find("traced again with the former BVH walk") != std::string::npos;
        });
    };
    const RenderResult former = gpu.render(s, {.coherence = 0u});
    EXPECT_FALSE(tracedAgain(former));
    // By default: traced again with the former walk, and said so.
    const RenderResult r = gpu.render(s);
    EXPECT_EQ(test::differingPixels(r.image, former.image), 0);
    EXPECT_TRUE(tracedAgain(r));
    for (const std::string& m : context.takeValidationMessages()) ADD_FAILURE() << m;
}

}  // namespace
}  // namespace eclair
