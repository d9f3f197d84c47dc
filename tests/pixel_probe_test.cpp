// pixel_probe_test.cpp — the shader's pixel probes (camera ray, hit distance, hit point) and the
// ray-tree path signature both backends compute (shaders/path_signature.h).
#include <cmath>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.h"
#include "gpu_types.h"
#include "path_signature.h"
#include "scene/errors.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

// A mirror sphere straight ahead, a matte sphere behind the camera's mirror ray, one light.
constexpr const char* kMirrorScene = R"({
  "camera": {"from": [0, 0, -5], "at": [0, 0, 0], "fov": 30},
  "image": {"width": 9, "height": 9}, "background": [0.1, 0.2, 0.3],
  "render": {"max_depth": 3},
  "materials": {"mirror": {"ka": 0.1, "kd": 0.2, "kr": 0.8}, "matte": {"ka": 0.2, "kd": 0.8}},
  "lights": [{"type": "point", "position": [0, 10, -5], "intensity": [1, 1, 1]}],
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "mirror"},
              {"type": "sphere", "center": [0, 0, -9], "radius": 1, "material": "matte"}]})";

TEST(PathSignature, SumsOneContributionPerNodeWhateverTheOrder) {
    using namespace gpu;
    const uint a = signatureNode(kSignatureRoot, 5u, 0u), b = signatureNode(signatureMirrorChild(kSignatureRoot), 7u, 1u);
    EXPECT_EQ(a + b, b + a);
    EXPECT_NE(signatureNode(kSignatureRoot, 5u, 0u), signatureNode(kSignatureRoot, 6u, 0u));
    EXPECT_NE(signatureNode(kSignatureRoot, 5u, 0u), signatureNode(kSignatureRoot, 5u, 1u));
    EXPECT_NE(signatureMirrorChild(3u), signatureRefractedChild(3u));
    EXPECT_EQ(signatureMirrorChild(kSignaturePathMask), kSignaturePathMask - 1u) << "paths stay in 30 bits";
}

TEST(PathSignature, CentrePixelOfAMirrorSphereIsHitThenMatteSphereThenMiss) {
    // The centre ray hits the mirror (sphere 0), its mirror ray goes straight back through the
    // camera to the matte sphere 1 (lit, so no shadow bit), whose own mirror ray (kr 0) is not
    // traced: two nodes.
    const Scene s = test::sceneFromJson(kMirrorScene);
    using namespace gpu;
    const uint expected = signatureNode(kSignatureRoot, surfaceId(kPrimitiveSphere, 0u), 0u) +
                          signatureNode(signatureMirrorChild(kSignatureRoot), surfaceId(kPrimitiveSphere, 1u), 0u);
    const CpuRenderer reference(s);
    EXPECT_EQ(reference.pixelSignatures()[4 * 9 + 4], expected);

    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    const RenderResult r = gpu.render(s, {.probe = true});
    ASSERT_EQ(r.probes.size(), 81u);
    EXPECT_EQ(r.probes[4 * 9 + 4].signature, expected);
    // A corner ray misses everything: one node.
    EXPECT_EQ(r.probes[0].signature, signatureNode(kSignatureRoot, kSignatureMiss, 0u));
    EXPECT_EQ(reference.pixelSignatures()[0], r.probes[0].signature);
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

TEST(PixelProbe, ReportsTheCameraRayAndItsClosestHit) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const Scene s = test::sceneFromJson(kMirrorScene);
    GpuRenderer gpu(*test::vulkanContext());
    const RenderResult r = gpu.render(s, {.probe = true});
    const PixelProbe& centre = r.probes[4 * 9 + 4];
    EXPECT_NEAR(centre.direction.z, 1.0f, 1e-6f);
    EXPECT_NEAR(centre.t, 4.0f, 1e-5f) << "the mirror sphere's front, 4 units ahead";
    // Probes are in the coordinates the records use: the camera (z = -5) at the origin.
    EXPECT_NEAR(centre.point.z, -1.0f - float(s.camera.from.z), 1e-5f);
    EXPECT_EQ(r.probes[0].t, -1.0f) << "a miss";
    for (const PixelProbe& p : r.probes) EXPECT_NEAR(std::hypot(p.direction.x, p.direction.y, p.direction.z), 1.0f, 1e-6f);
    // Probing replaces the image; it needs one ray per pixel.
    Scene sampled = s;
    sampled.render.aa.mode = AaMode::Uniform;
    sampled.render.aa.spp = 4;
    EXPECT_THROW(gpu.render(sampled, {.probe = true}), UnsupportedError);
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

TEST(PathSignature, BackendsAgreeOnEveryPixelOfAGlassAndMirrorScene) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene s = test::sceneFromJson(R"({
      "camera": {"from": [0, 1, -6], "at": [0, 0, 0], "fov": 40},
      "image": {"width": 48, "height": 36}, "render": {"max_depth": 5},
      "materials": {"glass": {"ka": 0.02, "kd": 0.05, "kr": 0.1, "kt": 0.85, "ior": 1.5},
                    "mirror": {"ka": 0.1, "kd": 0.1, "kr": 0.8}, "matte": {"ka": 0.2, "kd": 0.8}},
      "lights": [{"type": "point", "position": [2, 5, -4], "intensity": [1, 1, 1]},
                 {"type": "point", "position": [-3, 4, -1], "intensity": [0.5, 0.5, 0.5]}],
      "objects": [{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "matte"},
                  {"type": "sphere", "center": [-0.8, 0, 0], "radius": 0.9, "material": "glass"},
                  {"type": "sphere", "center": [1.2, 0, 1], "radius": 0.9, "material": "mirror"},
                  {"type": "triangle", "vertices": [[-3, -1, 3], [3, -1, 3], [0, 2.5, 3]], "material": "matte"}]})");
    GpuRenderer gpu(*test::vulkanContext());
    const std::vector<std::uint32_t> reference = CpuRenderer(s).pixelSignatures();
    const RenderResult r = gpu.render(s, {.probe = true});
    long differing = 0, distinct = 0;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        differing += r.probes[i].signature != reference[i];
        distinct += i > 0 && reference[i] != reference[i - 1];
    }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(distinct, 40) << "the signatures tell the scene's regions apart";
    // A deeper tree changes the signature where the extra level is traced.
    s.render.maxDepth = 1;
    const std::vector<std::uint32_t> shallow = CpuRenderer(s).pixelSignatures();
    long changed = 0;
    for (std::size_t i = 0; i < reference.size(); ++i) changed += shallow[i] != reference[i];
    EXPECT_GT(changed, 100);
    EXPECT_TRUE(test::vulkanContext()->takeValidationMessages().empty());
}

}  // namespace
}  // namespace eclair
