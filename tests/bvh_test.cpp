// bvh_test.cpp — builder invariants, and the BVH walk equals brute force on seeded random rays
// (axis-aligned and box-grazing ones included).
#include <iostream>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "bvh_invariants.h"
#include "cpu/cpu_bvh_traversal.h"
#include "cpu/cpu_geometry.h"
#include "scene/bvh_builder.h"

namespace eclair {
namespace {

std::vector<Sphere> randomSpheres(std::mt19937& rng, int count) {
    std::uniform_real_distribution<double> position(-10.0, 10.0), radius(0.05, 1.0);
    std::vector<Sphere> spheres;
    for (int i = 0; i < count; ++i) {
        spheres.push_back({{position(rng), position(rng), position(rng)}, radius(rng), 0});
    }
    return spheres;
}

std::vector<Aabb> boundsOf(const std::vector<Sphere>& spheres) {
    std::vector<Aabb> b;
    for (const Sphere& s : spheres) b.push_back(eclair::boundsOf(s));
    return b;
}

// Nearest t > 0 of one sphere (the reference's own quadratic, as a brute-force oracle).
double sphereT(const Sphere& s, const cpu::Ray& ray) {
    Vec3 oc = ray.origin - s.center;
    double b = glm::dot(oc, ray.direction);
    double c = glm::dot(oc, oc) - s.radius * s.radius;
    double disc = b * b - c;
    if (disc < 0.0) return std::numeric_limits<double>::infinity();
    double root = std::sqrt(disc);
    for (double t : {-b - root, -b + root}) {
        if (t > 0.0) return t;
    }
    return std::numeric_limits<double>::infinity();
}

TEST(BvhBuilder, EveryPrimitiveOnceChildrenInsideParentsLeavesBounded) {
    const unsigned seed = 20261214;
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    for (int count : {1, 2, 7, 100, 2000}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(count) + " spheres");
        auto spheres = randomSpheres(rng, count);
        auto boxes = boundsOf(spheres);
        Bvh bvh = buildBvh(boxes, {.maxLeafSize = 4});
        EXPECT_EQ(test::bvhProblem(bvh, boxes, 4), "");
        EXPECT_EQ(bvh.stats.nodes, bvh.nodes.size());
        EXPECT_GE(bvh.stats.sahCost, 1.0);
    }
}

// Subtrees above a few thousand primitives go to other threads; the tree (node order, boxes,
// leaves, primitive order) and its statistics must not depend on how many there are.
TEST(BvhBuilder, SameTreeForAnyThreadCount) {
    const unsigned seed = 20261215;
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    const auto boxes = boundsOf(randomSpheres(rng, 40000));
    const Bvh one = buildBvh(boxes, {.threads = 1});
    ASSERT_EQ(test::bvhProblem(one, boxes, 8), "");
    for (unsigned threads : {2u, 3u, 8u}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(threads) + " threads");
        const Bvh many = buildBvh(boxes, {.threads = threads});
        ASSERT_EQ(many.nodes.size(), one.nodes.size());
        EXPECT_EQ(many.order, one.order);
        std::size_t differing = 0;
        for (std::size_t i = 0; i < one.nodes.size(); ++i) {
            const BvhNode &a = one.nodes[i], &b = many.nodes[i];
            for (std::size_t k = 0; k < 2; ++k) {
                differing += a.child[k] != b.child[k] || a.bounds[k].min != b.bounds[k].min ||
                             a.bounds[k].max != b.bounds[k].max;
            }
        }
        EXPECT_EQ(differing, 0u) << "child slots that differ from the one-thread tree";
        EXPECT_EQ(many.stats.sahCost, one.stats.sahCost);
        EXPECT_EQ(many.stats.depth, one.stats.depth);
        EXPECT_EQ(many.stats.leaves, one.stats.leaves);
    }
}

TEST(BvhBuilder, CoincidentCentroidsStillSplitToBoundedLeaves) {
    std::vector<Aabb> boxes(100, Aabb{Vec3(-1.0), Vec3(1.0)});
    Bvh bvh = buildBvh(boxes, {.maxLeafSize = 8});
    EXPECT_EQ(test::bvhProblem(bvh, boxes, 8), "");
    EXPECT_LE(bvh.stats.depth, 5);
}

// Found by fuzz_scene (tests/fuzz/corpus/scene/regression-bvh-nan-bin): boxes near the largest
// double made a bin index NaN before its conversion to int (undefined; UBSan's report).
TEST(BvhBuilder, BoundsNearTheLargestDoubleStillBuildAValidTree) {
    const double big = std::numeric_limits<double>::max();
    std::vector<Aabb> boxes;
    for (double x : {-big, -1e308, -1e300, -1.0, 0.0, 1.0, 1e19, 1e300, 1e308, big}) {
        boxes.push_back(Aabb{Vec3(x, -1.0, 0.0), Vec3(x, 1.0, 1e300)});
        boxes.push_back(Aabb{Vec3(-big, x, -big), Vec3(big, x, big)});
    }
    Bvh bvh = buildBvh(boxes, {.maxLeafSize = 2});
    EXPECT_EQ(test::bvhProblem(bvh, boxes, 2), "");
}

TEST(BvhBuilder, EmptyInputGivesAnEmptyTree) {
    Bvh bvh = buildBvh({});
    EXPECT_TRUE(bvh.nodes.empty());
    EXPECT_TRUE(bvh.order.empty());
}

TEST(BvhTraversal, ClosestHitEqualsBruteForceOnRandomRays) {
    const unsigned seed = 777;
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    auto spheres = randomSpheres(rng, 500);
    Bvh bvh = buildBvh(boundsOf(spheres));
    std::uniform_real_distribution<double> position(-12.0, 12.0), unit(-1.0, 1.0);
    std::uniform_int_distribution<int> axis(0, 5);

    int mismatches = 0;
    const int rays = 100000;
    for (int i = 0; i < rays; ++i) {
        cpu::Ray ray;
        ray.origin = {position(rng), position(rng), position(rng)};
        if (i % 4 == 0) {
            // Exactly along an axis: zero direction components.
            Vec3 d(0.0);
            int a = axis(rng);
            d[a % 3] = a < 3 ? 1.0 : -1.0;
            ray.direction = d;
        } else if (i % 4 == 1) {
            // Grazing a sphere's box: aimed at a box corner or edge point.
            const Aabb box = eclair::boundsOf(spheres[static_cast<std::size_t>(i) % spheres.size()]);
            Vec3 target{i % 3 == 0 ? box.min.x : box.max.x, box.max.y, unit(rng) > 0 ? box.min.z : box.max.z};
            ray.direction = glm::normalize(target - ray.origin);
        } else {
            ray.direction = glm::normalize(Vec3(unit(rng), unit(rng), unit(rng)));
        }

        double bruteT = std::numeric_limits<double>::infinity();
        std::uint32_t bruteId = UINT32_MAX;
        for (std::uint32_t s = 0; s < spheres.size(); ++s) {
            double t = sphereT(spheres[s], ray);
            if (t < bruteT) bruteT = t, bruteId = s;
        }
        double tMax = std::numeric_limits<double>::infinity();
        std::uint32_t bvhId = UINT32_MAX;
        cpu::walkBvhNearestFirst(bvh, ray, tMax, [&](std::uint32_t first, std::uint32_t count, double& t) {
            for (std::uint32_t k = first; k < first + count; ++k) {
                double hit = sphereT(spheres[bvh.order[k]], ray);
                if (hit < t) t = hit, bvhId = bvh.order[k];
            }
        });
        if (bvhId != bruteId || tMax != bruteT) {
            ++mismatches;
            ADD_FAILURE() << "seed " << seed << ", ray " << i << ": BVH " << bvhId << " at " << tMax
                          << ", brute force " << bruteId << " at " << bruteT;
            if (mismatches > 5) return;
        }
    }
    EXPECT_EQ(mismatches, 0) << "seed " << seed;
}

// Spheres, open cones and triangles (a closed, faceted box mesh and random slivers), each with
// its own material so a wrong hit shows.
Scene mixedScene(std::mt19937& rng) {
    std::uniform_real_distribution<double> position(-10.0, 10.0), size(0.05, 1.0), unit(0.0, 1.0);
    Scene s;
    auto material = [&]() {
        Material m;
        m.kt = unit(rng);
        m.diffuse = Vec3(unit(rng), unit(rng), unit(rng));
        s.materials.push_back(m);
        return static_cast<std::uint32_t>(s.materials.size() - 1);
    };
    auto point = [&]() { return Vec3(position(rng), position(rng), position(rng)); };
    for (int i = 0; i < 100; ++i) s.spheres.push_back({point(), size(rng), material()});
    for (int i = 0; i < 100; ++i) {
        Vec3 base = point();
        s.cones.push_back({base, size(rng), base + 2.0 * Vec3(size(rng), size(rng), size(rng)), size(rng), material()});
    }
    for (int i = 0; i < 500; ++i) {
        Triangle t;
        Vec3 p = point();
        t.vertex = {p, p + 2.0 * Vec3(size(rng) - 0.5, size(rng) - 0.5, size(rng) - 0.5),
                    p + 2.0 * Vec3(size(rng) - 0.5, size(rng) - 0.5, size(rng) - 0.5)};
        t.material = material();
        s.triangles.push_back(t);
    }
    // An axis-aligned box mesh: flat BVH boxes and rays along its faces.
    const Vec3 lo(-3, -2, -1), hi(2, 3, 4);
    auto corner = [&](int k) { return Vec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z); };
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    std::uint32_t boxMaterial = material();
    for (const auto& f : faces) {
        Triangle a, b;
        a.vertex = {corner(f[0]), corner(f[1]), corner(f[2])};
        b.vertex = {corner(f[0]), corner(f[2]), corner(f[3])};
        a.material = b.material = boxMaterial;
        s.triangles.push_back(a);
        s.triangles.push_back(b);
    }
    return s;
}

TEST(BvhTraversal, SceneGeometryEqualsBruteForceForEveryPrimitiveKind) {
    const unsigned seed = 4711;
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    const Scene scene = mixedScene(rng);
    const cpu::SceneGeometry bvh(scene, cpu::PrimitiveSearch::Bvh);
    const cpu::SceneGeometry brute(scene, cpu::PrimitiveSearch::BruteForce);
    ASSERT_GT(bvh.bvhStats().nodes, 100u);
    std::uniform_real_distribution<double> position(-12.0, 12.0), unit(-1.0, 1.0), along(0.5, 30.0);
    std::uniform_int_distribution<int> axis(0, 5);
    std::uniform_int_distribution<std::size_t> pick(0, scene.triangles.size() - 1);

    int closestMismatches = 0, shadowMismatches = 0;
    const int rays = 100000;
    for (int i = 0; i < rays; ++i) {
        cpu::Ray ray;
        ray.origin = {position(rng), position(rng), position(rng)};
        if (i % 4 == 0) {
            Vec3 d(0.0);
            int a = axis(rng);
            d[a % 3] = a < 3 ? 1.0 : -1.0;
            if (i % 8 == 0) ray.origin[(a + 1) % 3] = -2.0;  // in the plane of a box face
            ray.direction = d;
        } else if (i % 4 == 1) {
            // Aimed at a triangle's vertex: grazes its box corner.
            ray.direction = glm::normalize(scene.triangles[pick(rng)].vertex[std::size_t(i % 3)] - ray.origin);
        } else {
            ray.direction = glm::normalize(Vec3(unit(rng), unit(rng), unit(rng)));
        }
        auto a = bvh.nearestHit(ray), b = brute.nearestHit(ray);
        // Equal up to ties: where two primitives meet (a ray through the shared edge of the box
        // mesh), the walk may prune the other one when the box entry rounds an ulp past the hit.
        bool same = a.has_value() == b.has_value() && (!a || std::abs(a->t - b->t) <= 1e-12 * b->t);
        if (!same && ++closestMismatches <= 5) {
            ADD_FAILURE() << "seed " << seed << ", ray " << i << ": BVH " << (a ? a->t : -1.0)
                          << " vs brute force " << (b ? b->t : -1.0);
        }
        const double distance = along(rng);
        Vec3 ta = bvh.shadowTransmittance(ray, distance), tb = brute.shadowTransmittance(ray, distance);
        if (glm::length(ta - tb) > 1e-12 && ++shadowMismatches <= 5) {
            ADD_FAILURE() << "seed " << seed << ", shadow ray " << i << ": BVH " << ta.x << " vs brute force " << tb.x;
        }
    }
    EXPECT_EQ(closestMismatches, 0) << "seed " << seed;
    EXPECT_EQ(shadowMismatches, 0) << "seed " << seed;
}

}  // namespace
}  // namespace eclair

namespace eclair {
namespace {

TEST(BvhTraversal, ReferenceWalksTreesOfAnyDepth) {
    // Spheres at x = 2^-k nest the tree about as deep as there are spheres (> 64, the GPU's limit).
    Scene s;
    s.materials.resize(1);
    for (int k = 0; k < 300; ++k) s.spheres.push_back({Vec3(std::ldexp(1.0, -k), 0, 0), std::ldexp(0.1, -k), 0});
    const cpu::SceneGeometry bvh(s, cpu::PrimitiveSearch::Bvh), brute(s, cpu::PrimitiveSearch::BruteForce);
    ASSERT_GT(bvh.bvhStats().depth, 64);
    for (int k = 0; k < 300; k += 7) {
        cpu::Ray ray{{std::ldexp(1.0, -k), 0, -1}, {0, 0, 1}};
        auto a = bvh.nearestHit(ray), b = brute.nearestHit(ray);
        ASSERT_TRUE(a && b) << k;
        EXPECT_EQ(a->t, b->t) << k;
        EXPECT_EQ(bvh.shadowTransmittance(ray, 10.0), brute.shadowTransmittance(ray, 10.0));
    }
}

}  // namespace
}  // namespace eclair
