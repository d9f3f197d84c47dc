// The kCoherence modes (Morton-ordered pixels, packet traversal of camera rays, leaves tested in
// batches by shadow and closest-hit rays, filled speculatively or not) and the spread order of
// workgroup rows (TilePush::groupRowStride) change which invocation traces which pixel and in
// which order a subgroup visits the BVH and tests its leaves, never a pixel: on meshes, on a scene of every
// primitive kind with mirrors and glass, and in an adaptive render, each mode's image is the
// one traced in order, bit for bit, in one tile and in several.
#include <string>

#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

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

}  // namespace
}  // namespace eclair
