// record_chunks_test.cpp — Vulkan renders of scenes whose records exceed one buffer, reached at
// small sizes by lowering the record buffer limit (GpuRenderOptions::testRecordBufferBytes) so
// that a few thousand primitives span several chunks: the chunked kernel's image is bit-identical
// to the one-buffer render and agrees with the CPU reference; and tiles clamped to the device.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "scene/image_compare.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/record_layout.h"

namespace eclair {
namespace {

constexpr std::uint64_t kChunkBytes = 64 * 1024;

Triangle smoothTriangle(const Vec3& centre, const Vec3& a, const Vec3& b, const Vec3& c, std::uint32_t material) {
    Triangle t{.vertex = {a, b, c}, .smooth = true, .material = material};
    if (glm::dot(glm::cross(b - a, c - a), a + b + c - 3.0 * centre) < 0.0) std::swap(t.vertex[1], t.vertex[2]);
    for (std::size_t i = 0; i < 3; ++i) t.normal[i] = glm::normalize(t.vertex[i] - centre);
    return t;
}

// 3,504 primitives of every kind over a plane: 1,200 matte, mirror and glass spheres, a smooth
// UV sphere of 2,208 triangles and 96 cylinders. With 64 KiB record buffers (1,024 records per
// chunk) the primitives and vertex normals span 4 chunks each, the BVH nodes 2.
Scene chunkedScene() {
    Scene s;
    s.width = 96;
    s.height = 72;
    s.camera = {.from = {0, 6, -14}, .at = {0, 0, 2}, .up = {0, 1, 0}, .fov = 50};
    s.ambient = Vec3(0.2);
    s.background = Vec3(0.1, 0.1, 0.2);
    s.render.maxDepth = 3;
    Material matte, mirror, glass;
    matte.diffuse = {0.8, 0.5, 0.3};
    mirror.kr = 0.6, mirror.ks = 0.4, mirror.shininess = 60;
    glass.kt = 0.7, glass.kr = 0.1, glass.ior = 1.5, glass.kd = 0.1;
    s.materials = {matte, mirror, glass};
    s.pointLights = {{.position = {-6, 10, -6}}, {.position = {6, 8, -4}, .intensity = Vec3(0.5)}};
    s.planes.push_back({.point = {0, -1, 0}, .normal = {0, 1, 0}, .material = 0});
    for (int i = 0; i < 40; ++i) {
        for (int j = 0; j < 30; ++j) {
            s.spheres.push_back({Vec3(-10 + 0.5 * i, -0.8, 2 + 0.5 * j), 0.2, std::uint32_t((i + j) % 3)});
        }
    }
    const Vec3 centre(0, 1.5, 4);
    const int rings = 24, segments = 48;
    auto at = [&](int r, int k) {
        const double theta = std::numbers::pi * r / rings, phi = 2 * std::numbers::pi * k / segments;
        return centre + 1.5 * Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    };
    for (int r = 0; r < rings; ++r) {
        for (int k = 0; k < segments; ++k) {
            if (r > 0) s.triangles.push_back(smoothTriangle(centre, at(r, k), at(r, k + 1), at(r + 1, k), 1));
            if (r + 1 < rings) s.triangles.push_back(smoothTriangle(centre, at(r, k + 1), at(r + 1, k + 1), at(r + 1, k), 1));
        }
    }
    for (int k = 0; k < 96; ++k) {
        const double phi = 2 * std::numbers::pi * k / 96;
        const Vec3 base(7 * std::cos(phi), -1, 4 + 7 * std::sin(phi));
        s.cones.push_back({.base = base, .baseRadius = 0.15, .apex = base + Vec3(0, 1.2, 0), .apexRadius = 0.15,
                           .material = std::uint32_t(k % 3)});
    }
    return s;
}

void expectNoValidationMessages() {
    for (const std::string& m : test::vulkanContext()->takeValidationMessages()) ADD_FAILURE() << m;
}

TEST(RecordChunks, TheTestSceneSpansSeveralChunksOfEveryChunkableArray) {
    const Scene s = chunkedScene();
    EXPECT_EQ(s.spheres.size() + s.triangles.size() + s.cones.size(), 3504u);
    const std::vector<RecordArray> arrays = recordArraysOf(packScene(s), true);
    const RecordLayout layout = layoutRecords(arrays, {.bindingRange = std::uint64_t(1) << 27,
                                                       .bufferBytes = std::uint64_t(1) << 31,
                                                       .chunkBytes = kChunkBytes,
                                                       .deviceAddresses = true});
    ASSERT_TRUE(layout.chunked);
    for (const RecordArray& a : arrays) {
        if (a.chunkable) {
            EXPECT_GE(layout.chunksOf(a), 2u) << a.name;
        }
    }
}

TEST(RecordChunks, ChunkedRecordsRenderTheImageOfOneBufferBitForBit) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    const Scene s = chunkedScene();
    const RenderResult whole = gpu.render(s);
    const RenderResult chunked = gpu.render(s, {.testRecordBufferBytes = kChunkBytes});
    expectNoValidationMessages();
    EXPECT_TRUE(chunked.image.pixels == whole.image.pixels);
    EXPECT_EQ(chunked.rays.shadow, whole.rays.shadow);
    EXPECT_EQ(chunked.rays.reflected, whole.rays.reflected);
    EXPECT_EQ(chunked.rays.refracted, whole.rays.refracted);

    const ImageComparison c = compareImages(chunked.image, test::renderWith(Backend::Cpu, s).image);
    std::cout << "[ parity   ] chunked records: " << c.summary() << "\n";
    EXPECT_TRUE(c.passes({})) << c.summary();
}

TEST(RecordChunks, ChunkedRecordsRefineAdaptiveAntialiasingAlike) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    Scene s = chunkedScene();
    s.width = 48, s.height = 36;
    s.render.aa.mode = AaMode::Adaptive;
    const RenderResult whole = gpu.render(s);
    const RenderResult chunked = gpu.render(s, {.testRecordBufferBytes = kChunkBytes});
    expectNoValidationMessages();
    EXPECT_TRUE(chunked.image.pixels == whole.image.pixels);
    EXPECT_EQ(chunked.adaptiveLevelPixels, whole.adaptiveLevelPixels);
}

TEST(RecordChunks, ChunkedPrimitiveIdsProbeTheSameSurfaces) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    const Scene s = chunkedScene();
    const RenderResult whole = gpu.render(s, {.probe = true});
    const RenderResult chunked = gpu.render(s, {.probe = true, .testRecordBufferBytes = kChunkBytes});
    expectNoValidationMessages();
    ASSERT_EQ(chunked.probes.size(), whole.probes.size());
    int differing = 0;
    for (std::size_t i = 0; i < whole.probes.size(); ++i) {
        const PixelProbe &a = chunked.probes[i], &b = whole.probes[i];
        differing += a.signature != b.signature || a.t != b.t || a.point != b.point;
    }
    EXPECT_EQ(differing, 0);
}

TEST(TileSize, ClampedToTheImageARequestBeyondTheBindingRangeRenders) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    // 4096^2 radiance records would be 256 MiB, beyond lavapipe's 128 MiB binding.
    GpuRenderer gpu(*test::vulkanContext());
    Scene s = loadScene(test::sourcePath("scenes/showcase.json"));
    s.width = 48;
    s.height = 40;
    s.render.aa.mode = AaMode::None;  // tile-sized radiance and probe records (the showcase is adaptive)
    const RenderResult large = gpu.render(s, {.tileSize = 4096});
    expectNoValidationMessages();
    EXPECT_TRUE(large.image.pixels == gpu.render(s, {.tileSize = 16}).image.pixels);
    gpu.render(s, {.tileSize = 4096, .probe = true});
    expectNoValidationMessages();
}

}  // namespace
}  // namespace eclair
