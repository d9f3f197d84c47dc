// surface_id_test.cpp — both backends name the surface a ray hits by gpu::surfaceId (kind, index
// in the scene's list of that kind; shaders/path_signature.h), for every kind, whatever order the
// BVH puts the primitives in.
#include <array>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.h"
#include "gpu_types.h"
#include "path_signature.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

// Four pixels in a row, each centre ray seeing one surface with no child rays and no lights: the
// second sphere, the second triangle, the second cylinder and the second plane. The first of each
// kind lies where no camera ray goes (behind the camera, or parallel to the rays).
constexpr const char* kFourKinds = R"({
  "camera": {"from": [0, 0, 0], "at": [0, 0, 1], "up": [0, 1, 0], "fov": 30},
  "image": {"width": 4, "height": 1},
  "materials": {"matte": {"ka": 0.2, "kd": 0.8}},
  "objects": [
    {"type": "sphere", "center": [0, 0, -10], "radius": 1, "material": "matte"},
    {"type": "sphere", "center": [8.04, 0, 10], "radius": 1, "material": "matte"},
    {"type": "triangle", "vertices": [[0, 5, -10], [1, 5, -10], [0, 6, -10]], "material": "matte"},
    {"type": "triangle", "vertices": [[1.7, -1, 10], [3.7, -1, 10], [2.7, 1.5, 10]], "material": "matte"},
    {"type": "cylinder", "base": [0, 0, -20], "apex": [0, 1, -20], "radius": 1, "material": "matte"},
    {"type": "cylinder", "base": [-2.68, -2, 10], "apex": [-2.68, 2, 10], "radius": 1, "material": "matte"},
    {"type": "plane", "point": [0, -100, 0], "normal": [0, 1, 0], "material": "matte"},
    {"type": "plane", "point": [0, 0, 30], "normal": [0, 0, -1], "material": "matte"}]})";

TEST(SurfaceId, BothBackendsNameEachKindByItsIndexInTheScene) {
    const Scene s = test::sceneFromJson(kFourKinds);
    using namespace gpu;
    // The camera's u axis is w x up = -x: pixel 0 looks towards +x.
    const std::array<uint, 4> surfaces = {surfaceId(kPrimitiveSphere, 1u), surfaceId(kPrimitiveTriangle, 1u),
                                          surfaceId(kPrimitiveCone, 1u), surfaceId(kSurfacePlane, 1u)};
    const std::vector<std::uint32_t> reference = CpuRenderer(s).pixelSignatures();
    ASSERT_EQ(reference.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(reference[i], signatureNode(kSignatureRoot, surfaces[i], 0u)) << "CPU reference, pixel " << i;
    }

    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    const RenderResult r = gpu.render(s, {.probe = true});
    ASSERT_EQ(r.probes.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(r.probes[i].signature, signatureNode(kSignatureRoot, surfaces[i], 0u)) << "Vulkan, pixel " << i;
    }
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

}  // namespace
}  // namespace eclair
