// polygon_triangulation_test.cpp — ear clipping covers a concave polygon exactly: the triangles'
// areas sum to the polygon's, each keeps the polygon's winding, and none contains another vertex.
#include <cmath>
#include <iostream>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene/polygon_triangulation.h"
#include "scene/transform.h"

namespace eclair {
namespace {

// A gear outline like SPD's: `teeth` teeth of 4 vertices each (144 vertices for 36 teeth), so
// half the corners are reflex.
std::vector<Vec3> gear(int teeth, std::mt19937& rng) {
    std::uniform_real_distribution<double> jitter(-0.01, 0.01);
    std::vector<Vec3> p;
    for (int t = 0; t < teeth; ++t) {
        for (int k = 0; k < 4; ++k) {
            double angle = 2.0 * M_PI * (t + k / 4.0) / teeth;
            double radius = (k == 1 || k == 2) ? 1.2 : 1.0;
            p.push_back({radius * std::cos(angle) + jitter(rng), radius * std::sin(angle) + jitter(rng), 0.0});
        }
    }
    return p;
}

double signedArea2d(const std::vector<Vec3>& p) {
    double a = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 &u = p[i], &v = p[(i + 1) % p.size()];
        a += u.x * v.y - v.x * u.y;
    }
    return 0.5 * a;
}

void expectExactCover(const std::vector<Vec3>& polygon, const Vec3& planeNormal) {
    std::vector<TriangleIndices> triangles = triangulatePolygon(polygon);
    ASSERT_EQ(triangles.size(), polygon.size() - 2);
    const Vec3 n = glm::normalize(planeNormal);
    double area = 0.0;
    for (const TriangleIndices& t : triangles) {
        const Vec3 &a = polygon[t[0]], &b = polygon[t[1]], &c = polygon[t[2]];
        const double twice = glm::dot(glm::cross(b - a, c - a), n);
        EXPECT_GT(twice, 0.0) << "a triangle against the polygon's winding";
        area += 0.5 * twice;
        for (std::size_t k = 0; k < polygon.size(); ++k) {
            if (k == t[0] || k == t[1] || k == t[2]) continue;
            const Vec3& p = polygon[k];
            const double e0 = glm::dot(glm::cross(b - a, p - a), n), e1 = glm::dot(glm::cross(c - b, p - b), n),
                         e2 = glm::dot(glm::cross(a - c, p - c), n);
            EXPECT_FALSE(e0 > 1e-12 && e1 > 1e-12 && e2 > 1e-12) << "vertex " << k << " inside a triangle";
        }
    }
    EXPECT_NEAR(area, glm::length(newellNormal(polygon)) * 0.5, 1e-9);
}

TEST(PolygonTriangulation, GearOf144VerticesIsCoveredExactly) {
    const unsigned seed = 144;
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    std::vector<Vec3> p = gear(36, rng);
    ASSERT_EQ(p.size(), 144u);
    EXPECT_NEAR(glm::length(newellNormal(p)) * 0.5, signedArea2d(p), 1e-12);
    expectExactCover(p, {0, 0, 1});
}

TEST(PolygonTriangulation, TiltedClockwisePolygonKeepsItsWinding) {
    std::mt19937 rng(7);
    std::vector<Vec3> p = gear(12, rng);
    std::reverse(p.begin(), p.end());  // clockwise seen from +z
    Transform t = Transform::placement(Vec3(1.0), Vec3(1, 2, 3), 70.0, Vec3(5, -2, 1));
    for (Vec3& v : p) v = t.point(v);
    expectExactCover(p, t.normal(Vec3(0, 0, -1)));
}

TEST(PolygonTriangulation, CollinearAndDegeneratePolygons) {
    // A unit square with its edge midpoints: the collinear corners make no slivers.
    std::vector<Vec3> square = {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {1, 0.5, 0}, {1, 1, 0}, {0.5, 1, 0}, {0, 1, 0}, {0, 0.5, 0}};
    std::vector<TriangleIndices> t = triangulatePolygon(square);
    double area = 0.0;
    for (const auto& k : t) area += 0.5 * glm::cross(square[k[1]] - square[k[0]], square[k[2]] - square[k[0]]).z;
    EXPECT_DOUBLE_EQ(area, 1.0);
    for (const auto& k : t) {
        EXPECT_GT(glm::length(glm::cross(square[k[1]] - square[k[0]], square[k[2]] - square[k[0]])), 0.0);
    }
    EXPECT_TRUE(triangulatePolygon(std::vector<Vec3>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}).empty());
    EXPECT_TRUE(triangulatePolygon(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}}).empty());
}

}  // namespace
}  // namespace eclair
