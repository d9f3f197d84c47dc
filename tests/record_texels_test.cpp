// record_texels_test.cpp — BVH nodes, primitives, materials, point lights and planes fetched as texels (kSpecRecordTexels) give
// the storage buffers' image bit for bit, and the switch follows the device, the option, the
// layout and the buffer views' limit. A primitive's texels read in the wrong order (planted: b and
// c swapped) changes 264 to 2,281 pixels of each scene here.
#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/kernel_specialization.h"

#include "gpu_types.h"

namespace eclair {
namespace {

TEST(RecordTexels, GiveTheStorageBuffersImageBitForBit) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    VulkanContext& context = *test::vulkanContext();
    GpuRenderer gpu(context);
    Scene adaptive = test::sized(loadScene(test::sourcePath("scenes/meshes.json")), 40, 32);
    adaptive.render.aa.mode = AaMode::Adaptive;
    const Scene scenes[] = {test::sized(loadScene(test::sourcePath("scenes/showcase.json")), 64, 48),  // every primitive and ray kind
                            test::sized(loadScene(test::sourcePath("scenes/meshes/icosphere.obj")), 45, 37),
                            test::sized(loadScene(test::sourcePath("scenes/spd/rings-sf2.nff")), 48, 48),  // cones
                            adaptive};
    for (const Scene& s : scenes) {
        const RenderResult buffers = gpu.render(s, {.recordTexels = false});
        const RenderResult texels = gpu.render(s, {.recordTexels = true});
        EXPECT_EQ(test::differingPixels(texels.image, buffers.image), 0) << s.sourcePath;
        EXPECT_EQ(texels.rays.total(), buffers.rays.total()) << s.sourcePath;
    }
    for (const std::string& m : context.takeValidationMessages()) ADD_FAILURE() << m;
}

TEST(RecordTexels, FollowTheDeviceTheOptionTheLayoutAndTheViewLimit) {
    const DeviceInfo cpu{.type = VK_PHYSICAL_DEVICE_TYPE_CPU}, gpu{.type = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU};
    const std::uint64_t limit = 1u << 27;  // lavapipe's maxTexelBufferElements
    EXPECT_TRUE(recordTexelsFor({}, cpu, false, 4000, limit));
    EXPECT_FALSE(recordTexelsFor({}, gpu, false, 4000, limit));
    EXPECT_TRUE(recordTexelsFor({.recordTexels = true}, gpu, false, 4000, limit));
    EXPECT_FALSE(recordTexelsFor({.recordTexels = false}, cpu, false, 4000, limit));
    EXPECT_FALSE(recordTexelsFor({}, cpu, true, 4000, limit));  // chunked: no views
    EXPECT_TRUE(recordTexelsFor({}, cpu, false, limit, limit));  // exactly as many texels as a view holds
    EXPECT_FALSE(recordTexelsFor({}, cpu, false, limit + 1, limit));
    // The largest array decides, in its own texels per record.
    GpuSceneData data;
    data.bvhNodes.resize(10);    // 40 texels
    data.primitives.resize(11);  // 33
    data.materials.resize(3);    // 12
    data.pointLights.resize(2);  // 6
    data.planes.resize(1);       // 2
    EXPECT_EQ(largestRecordTexels(data), 40u);
    data.primitives.resize(14);  // 42
    EXPECT_EQ(largestRecordTexels(data), 42u);
    data.materials.resize(11);   // 44
    EXPECT_EQ(largestRecordTexels(data), 44u);
    data.pointLights.resize(15); // 45
    EXPECT_EQ(largestRecordTexels(data), 45u);
    data.planes.resize(23);      // 46
    EXPECT_EQ(largestRecordTexels(data), 46u);

    PipelineSpecializations p = pipelineSpecializations(Scene{}, {}, cpu);
    EXPECT_EQ(p.tracer[gpu::kSpecRecordTexels], 0u);  // set once the layout is known
    setRecordTexels(p, true);
    for (const SpecializationValues* v : {&p.tracer, &p.refiner, &p.lists}) EXPECT_EQ((*v)[gpu::kSpecRecordTexels], 1u);
}

}  // namespace
}  // namespace eclair
