// nff_reader_test.cpp — every NFF directive maps onto the model as docs/scene-format.md says, and
// bad NFF names the file and line.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "io/nff_reader.h"
#include "scene/errors.h"

namespace eclair {
namespace {

// The SceneError message for `text`, or "" when it parses.
std::string errorFor(const std::string& text) {
    try {
        parseNff(text, "bad.nff");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

const char* kView = "v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 64 32\n";

TEST(NffReader, ReadsEveryDirective) {
    Scene s = parseNff(std::string("b 0.1 0.2 0.3 # sky\n") + kView + R"(
l 1 2 3
l 4 5 6 0.5 0.25 1
f 1 0.5 0.25 0.7 0.3 20 0.4 1.5
s 0 0 0 1
c 0 0 0 0.5
  0 2 0 0.25
p 3
0 0 0
1 0 0
0 1 0
pp 3
0 0 1 0 0 1
1 0 1 0 0 1
0 1 1 0 0 2
)",
                       "all.nff");
    EXPECT_EQ(s.camera.from, Vec3(0, 0, -5));
    EXPECT_EQ(s.camera.fov, 45.0);
    EXPECT_EQ(s.width, 64);
    EXPECT_EQ(s.height, 32);
    EXPECT_EQ(s.background, Vec3(0.1, 0.2, 0.3));
    EXPECT_EQ(s.ambient, Vec3(0.0));
    EXPECT_EQ(s.render.maxDepth, 4);  // SPD: five levels counting the eye ray
    ASSERT_EQ(s.pointLights.size(), 2u);
    const double share = 1.0 / std::sqrt(2.0);
    EXPECT_EQ(s.pointLights[0].intensity, Vec3(share));
    EXPECT_EQ(s.pointLights[1].intensity, Vec3(0.5, 0.25, 1.0) * share);
    EXPECT_EQ(s.pointLights[1].attenuation, Vec3(1, 0, 0));
    ASSERT_EQ(s.materials.size(), 1u);
    const Material& m = s.materials[0];
    EXPECT_EQ(m.diffuse, Vec3(1, 0.5, 0.25));
    EXPECT_EQ(m.kd, 0.7);
    EXPECT_EQ(m.ks, 0.3);
    EXPECT_EQ(m.kr, 0.3);  // Ks drives the highlight and the mirror ray
    EXPECT_EQ(m.specular, Vec3(1.0));
    EXPECT_EQ(m.shininess, 20.0);
    EXPECT_EQ(m.kt, 0.4);
    EXPECT_EQ(m.ior, 1.5);
    EXPECT_EQ(m.ka, 0.0);
    ASSERT_EQ(s.spheres.size(), 1u);
    ASSERT_EQ(s.cones.size(), 1u);  // split over two lines, as NFF.TXT writes it
    EXPECT_EQ(s.cones[0].apex, Vec3(0, 2, 0));
    EXPECT_EQ(s.cones[0].apexRadius, 0.25);
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_FALSE(s.triangles[0].smooth);
    EXPECT_TRUE(s.triangles[1].smooth);
    EXPECT_NEAR(glm::length(s.triangles[1].normal[2]), 1.0, 1e-15);  // normalised
}

TEST(NffReader, SpdConeOnOneLineAndOpaqueIorZero) {
    Scene s = parseNff(std::string(kView) + "f 1 1 1 1 0 100000 0 0\nc 0 0 0 1 0 0 1 1\n", "spd.nff");
    ASSERT_EQ(s.cones.size(), 1u);
    EXPECT_EQ(s.cones[0].baseRadius, 1.0);
    EXPECT_EQ(s.materials[0].ior, 1.0);
}

TEST(NffReader, ConcavePolygonIsEarClippedNotFanned) {
    // A comb: a fan from vertex 0 would cover the gaps between the teeth.
    Scene s = parseNff(std::string(kView) + R"(f 1 1 1 1 0 0 0 1
p 8
0 0 0
4 0 0
4 2 0
3 2 0
3 1 0
1 1 0
1 2 0
0 2 0
)", "comb.nff");
    ASSERT_EQ(s.triangles.size(), 6u);
    double area = 0.0;
    for (const Triangle& t : s.triangles) {
        Vec3 n = glm::cross(t.vertex[1] - t.vertex[0], t.vertex[2] - t.vertex[0]);
        EXPECT_GT(n.z, 0.0) << "winding kept";
        area += 0.5 * n.z;
        // No triangle covers the notch between the teeth, centred at (2, 1.5).
        Vec3 c = (t.vertex[0] + t.vertex[1] + t.vertex[2]) / 3.0;
        EXPECT_FALSE(c.x > 1.0 && c.x < 3.0 && c.y > 1.0) << "triangle in the notch";
    }
    EXPECT_DOUBLE_EQ(area, 6.0);  // 4 x 2 minus the 2 x 1 notch
}

TEST(NffReader, BadInputNamesFileAndLine) {
    const std::string view(kView);  // 7 lines
    EXPECT_EQ(errorFor(view + "f 1 1 1 1 0 0 0 1\ns 0 0 0 -1\n"),
              "bad.nff:9: negative sphere radius (NFF's inside-only spheres) is not supported");
    EXPECT_EQ(errorFor(view + "f 1 1 1 1 0 0 0 1\np 4\n0 0 0\n1 0 0\n"),
              "bad.nff:11: unexpected end of file, expected vertex coordinate");
    EXPECT_EQ(errorFor(view + "f 1 1 1 1 0 0 0 1\np 3\n0 0 0\n1 1 1\n2 2 2\n"),
              "bad.nff:9: p: degenerate polygon (zero area)");
    EXPECT_EQ(errorFor(view + "f 1 1 1 1 0 0 0 1\np 2\n0 0 0\n1 0 0\n"),
              "bad.nff:9: p: a polygon needs at least 3 vertices, got 2");
    EXPECT_EQ(errorFor(view + "f 1 1 1 1 0 0 0 1\ns 0 nan 0 1\n"),
              "bad.nff:9: sphere centre is not a finite number: \"nan\"");
    EXPECT_EQ(errorFor(view + "f 1 1 1 1 0 0 0 1\ns 0 0x 0 1\n"),
              "bad.nff:9: expected sphere centre, got \"0x\"");
    EXPECT_EQ(errorFor(view + "t 1 2 3\n"), "bad.nff:8: unknown NFF directive \"t\"");
    EXPECT_EQ(errorFor(view + "s 0 0 0 1\n"), "bad.nff:8: \"s\" before any material (\"f\")");
    EXPECT_EQ(errorFor("f 1 1 1 1 0 0 0 1\ns 0 0 0 1\n"), "bad.nff:2: \"s\" before the view (\"v\")");
    EXPECT_EQ(errorFor("b 0 0 0\n"), "bad.nff: no view (\"v\") in the file");
    EXPECT_EQ(errorFor("v\nfrom 0 0 0\nat 0 0 1\nup 0 0 1\nangle 45\nhither 1\nresolution 8 8\n"),
              "bad.nff:1: view: up is zero or parallel to the viewing direction");
    EXPECT_EQ(errorFor(view + "f 1 1 1 1 2 0 0 1\n"), "bad.nff:8: Ks must be in [0, 1]");
    EXPECT_EQ(errorFor(view + "f 1 1 1 1 0 0 0 1\nc 0 0 0 1 0 0 0 1\n"), "bad.nff:9: cone base and apex coincide");
}

}  // namespace
}  // namespace eclair
