// bvh_references_test.cpp — reference splitting of slanted cones (scene/bvh_references.h): the
// pieces' axial ranges partition the cone's float axis, their boxes hold their part of the
// surface and are tighter than the whole cone's; on Vulkan a split scene renders the same image
// as the unsplit one (opaque and transparent shadows), and the occluder cache answers shadow rays
// without changing a shadow.
#include <cmath>
#include <iostream>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "scene/bvh_references.h"
#include "scene/image_compare.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

// A thin cylinder slanted in x and y, as the SPD rings' segments are.
Scene slantedCylinderScene() {
    Scene s;
    s.materials.resize(1);
    s.cones.push_back({Vec3(0.930995, 2.61313, 0), 0.07412, Vec3(0.287693, 1.7277, 0), 0.07412, 0});
    return s;
}

TEST(BvhReferences, SlantedCylinderSplitsIntoPiecesWhoseBoxesAreTighter) {
    const Scene s = slantedCylinderScene();
    const std::vector<BvhReference> refs = bvhReferences(s, boundedPrimitives(s));
    ASSERT_GT(refs.size(), 1u);
    const Aabb whole = boundsOf(s.cones[0]);
    double area = 0.0;
    for (std::uint32_t i = 0; i < refs.size(); ++i) {
        EXPECT_EQ(refs[i].piece, i);
        EXPECT_EQ(refs[i].pieces, refs.size());
        EXPECT_TRUE(whole.contains(refs[i].bounds)) << "piece " << i;
        area += refs[i].bounds.area();
    }
    std::cout << "[ pieces   ] " << refs.size() << ", summed box area " << area << " of the whole box's " << whole.area() << "\n";
    EXPECT_LT(area, 0.8 * whole.area());
}

TEST(BvhReferences, AxisAlignedCylinderStaysWhole) {
    Scene s;
    s.materials.resize(1);
    s.cones.push_back({Vec3(0, 0, 5), 1.0, Vec3(0, 0, 7), 0.5, 0});
    s.cones.push_back({Vec3(1, 2, 3), 0.1, Vec3(1, 9, 3), 0.1, 0});
    EXPECT_EQ(bvhReferences(s, boundedPrimitives(s)).size(), 2u);
}

TEST(BvhReferences, PieceRangesPartitionEveryFloatAxialDistance) {
    for (const float length : {1.0885f, 3.0f, 1e-3f, 1234.5f}) {
        for (std::uint32_t pieces = 1; pieces <= 8; ++pieces) {
            float start = 0, end = 0, previousEnd = 0;
            for (std::uint32_t i = 0; i < pieces; ++i) {
                conePieceRange(length, i, pieces, start, end);
                if (i == 0) EXPECT_EQ(start, 0.0f);
                else EXPECT_EQ(std::nextafter(previousEnd, std::numeric_limits<float>::infinity()), start)
                    << "length " << length << ", piece " << i << " of " << pieces << ": a gap or an overlap";
                EXPECT_LE(start, end);
                previousEnd = end;
            }
            EXPECT_EQ(end, length);
        }
    }
}

TEST(BvhReferences, PieceBoxesHoldTheirPartOfTheSurface) {
    const Scene s = slantedCylinderScene();
    const Cone& c = s.cones[0];
    const std::vector<BvhReference> refs = bvhReferences(s, boundedPrimitives(s));
    const Vec3 axis = glm::normalize(c.apex - c.base);
    const Vec3 u = glm::normalize(glm::cross(axis, Vec3(0, 0, 1))), v = glm::cross(axis, u);
    const double length = glm::length(c.apex - c.base);
    for (const BvhReference& r : refs) {
        for (int k = 0; k <= 16; ++k) {
            const double h = length * (double(r.piece) + k / 16.0) / r.pieces;
            for (int a = 0; a < 16; ++a) {
                const double angle = a * 0.392699;
                const Vec3 p = c.base + h * axis + c.baseRadius * (std::cos(angle) * u + std::sin(angle) * v);
                const Vec3 slack(1e-12);  // the point's own rounding; the packer rounds boxes outward to float
                EXPECT_TRUE(glm::all(glm::lessThanEqual(r.bounds.min - slack, p)) &&
                            glm::all(glm::lessThanEqual(p, r.bounds.max + slack)))
                    << "piece " << r.piece << ", h " << h;
            }
        }
    }
}

// rings-sf2 (slanted cylinders and joint spheres), small.
Scene rings(int side) {
    Scene s = loadScene(test::sourcePath("scenes/spd/rings-sf2.nff"));
    s.width = s.height = side;
    return s;
}

void expectSameImage(const Image& a, const Image& b, const char* what) {
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    long differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i];
    EXPECT_EQ(differing, 0) << what;
}

TEST(ReferenceSplitting, SplitConesRenderTheSameImageAsWholeOnes) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    Scene opaque = rings(96);
    Scene glass = opaque;  // transparent shadows: a crossing counted twice would darken them
    for (Material& m : glass.materials) {
        m.kt = 0.5;
        m.ior = 1.0;
    }
    for (const Scene* s : {&opaque, &glass}) {
        const RenderResult whole = gpu.render(*s, {.maxConePieces = 1});
        const RenderResult split = gpu.render(*s, {.maxConePieces = 8});
        EXPECT_GT(split.bvh.leaves, whole.bvh.leaves);
        EXPECT_EQ(split.rays.total(), whole.rays.total());
        expectSameImage(split.image, whole.image, s == &opaque ? "opaque" : "transparent shadows");
    }
}

TEST(OccluderCache, AnswersShadowRaysWithoutChangingAShadow) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    Scene s = rings(96);
    s.render.maxDepth = 1;
    const RenderResult r = gpu.render(s, {.countNodes = true, .occluderCache = true});
    const RenderResult reference = test::renderWith(Backend::Cpu, s);
    const ImageComparison c = compareImages(r.image, reference.image);
    std::cout << "[ cache    ] " << r.occluderCacheHits << " of " << r.rays.shadow << " shadow rays answered; GPU vs CPU "
              << c.summary() << "\n";
    EXPECT_GT(r.occluderCacheHits, r.rays.shadow / 40);  // per invocation only it answered 1 %
    EXPECT_EQ(c.over32, 0) << c.summary();
    EXPECT_LE(c.fractionOver1(), 0.001) << c.summary();
}

// The cache may save work and nothing else: with it compiled out (kSpecOccluderCache false) every
// pixel and every ray count must be the same, bit for bit, for opaque occluders, for occluders that
// let half the light through beside opaque ones (only a zero transmittance is cached), and for an
// area light (a slot of its own, one cached primitive for all its samples). A cached primitive
// trusted without its crossing test (planted) changes 46 %, 53 % and 57 % of these pixels.
TEST(OccluderCache, ChangesNoPixelAndNoRayCount) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    Scene opaque = rings(64);
    opaque.render.maxDepth = 1;
    Scene mixed = opaque;
    for (std::size_t i = 0; i < mixed.materials.size(); i += 2) {
        mixed.materials[i].kt = 0.5;
        mixed.materials[i].ior = 1.0;
    }
    Scene area = opaque;
    const PointLight first = area.pointLights.front();
    area.pointLights.erase(area.pointLights.begin());
    area.areaLights.push_back({.corner = first.position - Vec3(0.5, 0.5, 0.0), .edgeU = Vec3(1, 0, 0), .edgeV = Vec3(0, 1, 0),
                               .samplesU = 3, .samplesV = 3, .intensity = first.intensity});
    for (const auto& [s, what] : {std::pair{&opaque, "opaque"}, {&mixed, "half transparent"}, {&area, "area light"}}) {
        const RenderResult on = gpu.render(*s, {.countNodes = true, .occluderCache = true});
        const RenderResult off = gpu.render(*s, {.countNodes = true, .occluderCache = false});
        std::cout << "[ cache    ] " << what << ": " << on.occluderCacheHits << " of " << on.rays.shadow
                  << " shadow rays answered by the cache\n";
        EXPECT_GT(on.occluderCacheHits, on.rays.shadow / 40) << what;
        EXPECT_EQ(off.occluderCacheHits, 0u) << what;
        EXPECT_EQ(on.rays.total(), off.rays.total()) << what;
        EXPECT_EQ(on.rays.shadow, off.rays.shadow) << what;
        expectSameImage(on.image, off.image, what);
    }
}

}  // namespace
}  // namespace eclair
