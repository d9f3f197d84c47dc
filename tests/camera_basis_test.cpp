// camera_basis_test.cpp — the camera's frame and the film-to-direction rule (and its inverse,
// film) that the CPU reference, the Vulkan packer and the stability probes share.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.h"
#include "scene/camera_basis.h"

namespace eclair {
namespace {

const Camera kTilted{{1, 2, -6}, {0.5, 0, 1}, {0.2, 1, 0}, 50.0};

double degreesBetween(const Vec3& a, const Vec3& b) {
    return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

TEST(CameraBasis, IsOrthonormalRightHandedAndLooksAtTheTarget) {
    const CameraBasis b = cameraBasis(kTilted, 160, 90);
    EXPECT_NEAR(glm::length(b.u), 1.0, 1e-15);
    EXPECT_NEAR(glm::length(b.v), 1.0, 1e-15);
    EXPECT_NEAR(glm::length(b.w), 1.0, 1e-15);
    EXPECT_NEAR(glm::dot(b.u, b.v), 0.0, 1e-15);
    EXPECT_NEAR(glm::dot(b.u, b.w), 0.0, 1e-15);
    EXPECT_NEAR(glm::dot(b.v, b.w), 0.0, 1e-15);
    EXPECT_GT(glm::dot(b.v, kTilted.up), 0.0) << "v leans towards the up hint";
    const Vec3 view = glm::normalize(kTilted.at - kTilted.from);
    EXPECT_NEAR(glm::length(b.w - view), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(b.direction(80, 45) - view), 0.0, 1e-15) << "the image centre looks at `at`";
    EXPECT_DOUBLE_EQ(b.aspect, 160.0 / 90.0);
}

TEST(CameraBasis, FilmEdgesSpanTheFieldOfView) {
    const CameraBasis b = cameraBasis(kTilted, 160, 90);
    // Top and bottom edge midpoints: the vertical field of view, edge to edge.
    EXPECT_NEAR(degreesBetween(b.direction(80, 0), b.direction(80, 90)), kTilted.fov, 1e-12);
    // Left and right: the horizontal one, 2 atan(aspect tan(fov / 2)).
    const double horizontal = 2.0 * std::atan(160.0 / 90.0 * std::tan(kTilted.fov * std::numbers::pi / 360.0)) * 180.0 / std::numbers::pi;
    EXPECT_NEAR(degreesBetween(b.direction(0, 45), b.direction(160, 45)), horizontal, 1e-12);
    // Film x grows to the right (u), film y downwards (-v).
    EXPECT_GT(glm::dot(b.direction(160, 45) - b.direction(0, 45), b.u), 0.0);
    EXPECT_LT(glm::dot(b.direction(80, 90) - b.direction(80, 0), b.v), 0.0);
}

// film inverts direction: film positions across and beyond the image come back to within 1e-9 px
// from any distance along their ray; behind the eye the depth is negative.
TEST(CameraBasis, FilmInvertsDirection) {
    const CameraBasis b = cameraBasis(kTilted, 160, 90);
    for (double fx : {-40.0, 0.0, 0.25, 80.0, 159.5, 200.0}) {
        for (double fy : {-10.0, 0.0, 45.0, 89.75, 120.0}) {
            for (double distance : {1e-3, 1.0, 1e4}) {
                const CameraBasis::FilmPoint f = b.film(distance * b.direction(fx, fy));
                EXPECT_NEAR(f.x, fx, 1e-9) << fx << ", " << fy;
                EXPECT_NEAR(f.y, fy, 1e-9) << fx << ", " << fy;
                EXPECT_NEAR(f.depth, distance * glm::dot(b.direction(fx, fy), b.w), 1e-12 * distance);
            }
            EXPECT_LT(b.film(-b.direction(fx, fy)).depth, 0.0);
        }
    }
}

// The reference traces the basis's directions: a small emitting sphere centred on the basis's ray
// through one pixel centre shows in that pixel and in no other.
TEST(CameraBasis, TheCpuReferenceTracesItsDirections) {
    Scene s;
    s.camera = kTilted;
    s.width = 32;
    s.height = 18;
    s.ambient = Vec3(1.0);
    s.render.maxDepth = 0;
    Material emitting;
    emitting.ka = 1.0;
    emitting.kd = emitting.ks = 0.0;
    s.materials.push_back(emitting);
    const Vec3 d = cameraBasis(s.camera, s.width, s.height).direction(27.5, 3.5);
    s.spheres.push_back({s.camera.from + 10.0 * d, 0.01, 0});  // a pixel is 0.5 across there
    const Image image = CpuRenderer(s, 1).render().image;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            EXPECT_EQ(image.at(x, y).x, (x == 27 && y == 3) ? 1.0f : 0.0f) << x << ", " << y;
        }
    }
}

}  // namespace
}  // namespace eclair
