// illumination_test.cpp — each term of the illumination model against values computed by hand,
// on both backends. Every scene is one pixel whose camera ray hits a known point.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "cpu/cpu_geometry.h"
#include "test_support.h"

namespace eclair {
namespace {

using test::renderWith;

constexpr double kPi = std::numbers::pi;
double radians(double degrees) { return degrees * kPi / 180.0; }

Material blank() { return test::blankMaterial(); }
std::uint32_t add(Scene& s, Material m) { return test::addMaterial(s, std::move(m)); }

void addPlane(Scene& s, Vec3 point, Vec3 normal, std::uint32_t material) {
    s.planes.push_back({point, glm::normalize(normal), material});
}

// One pixel looking from `from` to `at`; the camera ray is exactly at - from.
Scene onePixel(Vec3 from = {0, 0, -5}, Vec3 at = {0, 0, 0}) {
    Scene s = test::onePixelScene(from, at);
    s.render.maxDepth = 5;
    return s;
}

// The test plane: z = 0, facing the camera at z = -5, hit at the origin.
std::uint32_t addTargetPlane(Scene& s, Material m) {
    std::uint32_t id = add(s, std::move(m));
    addPlane(s, {0, 0, 0}, {0, 0, -1}, id);
    return id;
}

// Light at distance `distance` from the origin, `degrees` from the plane normal (towards +x).
PointLight lightAt(double degrees, double distance = 10.0, Vec3 intensity = Vec3(1.0)) {
    double a = radians(degrees);
    return {Vec3(std::sin(a), 0.0, -std::cos(a)) * distance, intensity, {1, 0, 0}};
}

// Backdrop plane at z = `z` facing `normal`, ambient only: it shows exactly `colour` when Ia = 1.
void addBackdrop(Scene& s, double z, Vec3 normal, Vec3 colour) {
    Material m = blank();
    m.ka = 1.0;
    m.diffuse = colour;
    addPlane(s, {0, 0, z}, normal, add(s, m));
}

class Illumination : public ::testing::TestWithParam<Backend> {
protected:
    void SetUp() override {
        if (GetParam() == Backend::Vulkan) ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    }
    Vec3 pixel(const Scene& s) {
        last_ = renderWith(GetParam(), s);
        return Vec3(last_.image.at(0, 0));
    }
    RenderResult last_;
};

// float32 on the GPU: a few ulps of relative error on values around 1. Pixels that measure path
// lengths need no more: a child ray starts a few ulps of |P| off its parent's surface (the hit
// point's error bound), not a scene-scale epsilon.
void expectColour(const Vec3& actual, const Vec3& expected, double relative = 2e-5) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(actual[c], expected[c], 2e-6 + relative * std::abs(expected[c])) << "channel " << c;
    }
}
constexpr double kPathLengthTolerance = 2e-5;

TEST_P(Illumination, AmbientIsKaTimesSdTimesIa) {
    Scene s = onePixel();
    s.ambient = {0.4, 0.6, 0.8};
    Material m = blank();
    m.ka = 0.5;
    m.diffuse = {1.0, 0.5, 0.25};
    addTargetPlane(s, m);
    expectColour(pixel(s), {0.2, 0.15, 0.1});
    EXPECT_EQ(last_.rays.camera, 1u);
    EXPECT_EQ(last_.rays.shadow, 0u);
}

TEST_P(Illumination, LambertFollowsNDotLAtSixtyDegrees) {
    Scene s = onePixel();
    Material m = blank();
    m.kd = 0.8;
    m.diffuse = {1.0, 0.5, 0.25};
    addTargetPlane(s, m);
    s.pointLights.push_back(lightAt(60.0));
    expectColour(pixel(s), 0.8 * 0.5 * Vec3(1.0, 0.5, 0.25));
    EXPECT_EQ(last_.rays.shadow, 1u);
}

TEST_P(Illumination, LightBehindTheSurfaceContributesNothing) {
    Scene s = onePixel();
    Material m = blank();
    m.kd = 1.0;
    addTargetPlane(s, m);
    PointLight behind = lightAt(0.0);
    behind.position = -behind.position;  // z = +10, behind the plane
    s.pointLights.push_back(behind);
    expectColour(pixel(s), Vec3(0.0));
    EXPECT_EQ(last_.rays.shadow, 0u);
}

TEST_P(Illumination, PhongHighlightIsKsTimesVDotRToTheN) {
    // L at 30 degrees from N: R is mirrored about N, so V.R = cos 30.
    Scene s = onePixel();
    Material m = blank();
    m.ks = 0.5;
    m.shininess = 10.0;
    addTargetPlane(s, m);
    s.pointLights.push_back(lightAt(30.0));
    expectColour(pixel(s), Vec3(0.5 * std::pow(std::cos(radians(30.0)), 10.0)));
}

TEST_P(Illumination, ExponentZeroGivesFullHighlight) {
    Scene s = onePixel();
    Material m = blank();
    m.ks = 0.3;
    m.shininess = 0.0;
    addTargetPlane(s, m);
    s.pointLights.push_back(lightAt(30.0));
    expectColour(pixel(s), Vec3(0.3));
}

TEST_P(Illumination, FresnelWReplacesKsWithSchlick) {
    Scene s = onePixel();
    Material m = blank();
    m.ks = 0.9;  // ignored under fresnel
    m.shininess = 10.0;
    m.ior = 1.5;
    m.fresnel = true;
    addTargetPlane(s, m);
    s.pointLights.push_back(lightAt(30.0));
    double f0 = 0.04;  // ((1.5 - 1) / (1.5 + 1))^2
    double w = f0 + (1.0 - f0) * std::pow(1.0 - std::cos(radians(30.0)), 5.0);
    expectColour(pixel(s), Vec3(w * std::pow(std::cos(radians(30.0)), 10.0)));
}

TEST_P(Illumination, DistanceAttenuationIsOneOverQuadratic) {
    Scene s = onePixel();
    Material m = blank();
    m.kd = 1.0;
    addTargetPlane(s, m);
    PointLight light = lightAt(0.0, 10.0);
    light.attenuation = {1.0, 0.1, 0.01};  // 1 + 1 + 1 at d = 10
    s.pointLights.push_back(light);
    expectColour(pixel(s), Vec3(1.0 / 3.0));
}

TEST_P(Illumination, DistanceAttenuationIsClampedAtOne) {
    Scene s = onePixel();
    Material m = blank();
    m.kd = 1.0;
    addTargetPlane(s, m);
    PointLight light = lightAt(0.0, 10.0);
    light.attenuation = {0.5, 0.0, 0.0};  // 1 / 0.5 = 2, clamped to 1
    s.pointLights.push_back(light);
    expectColour(pixel(s), Vec3(1.0));
}

TEST_P(Illumination, DiffuseAndSpecularColoursArePerChannel) {
    Scene s = onePixel();
    Material m = blank();
    m.kd = 0.6;
    m.ks = 0.4;
    m.shininess = 10.0;
    m.diffuse = {1.0, 0.5, 0.2};
    m.specular = {0.1, 0.2, 0.9};
    addTargetPlane(s, m);
    Vec3 il{1.0, 0.8, 0.6};
    s.pointLights.push_back(lightAt(30.0, 10.0, il));
    double c = std::cos(radians(30.0));
    expectColour(pixel(s), il * (0.6 * c * m.diffuse + 0.4 * std::pow(c, 10.0) * m.specular));
}

TEST_P(Illumination, OpaqueOccluderCastsAHardShadow) {
    Scene s = onePixel();
    s.ambient = Vec3(0.5);
    Material m = blank();
    m.ka = 0.2;
    m.kd = 1.0;
    addTargetPlane(s, m);
    s.pointLights.push_back(lightAt(0.0, 10.0));  // at z = -10, behind the camera
    Material occluder = blank();
    s.spheres.push_back({{0, 0, -8}, 1.0, add(s, occluder)});
    expectColour(pixel(s), Vec3(0.1));  // ambient only
}

TEST_P(Illumination, TransparentOccluderFiltersByKtSdPerCrossing) {
    Scene s = onePixel();
    Material m = blank();
    m.kd = 1.0;
    addTargetPlane(s, m);
    s.pointLights.push_back(lightAt(0.0, 10.0));
    Material glass = blank();
    glass.kt = 0.5;
    glass.diffuse = {1.0, 0.5, 0.25};
    s.spheres.push_back({{0, 0, -8}, 1.0, add(s, glass)});
    Vec3 filter = 0.5 * glass.diffuse;
    expectColour(pixel(s), filter * filter);  // two crossings of the sphere
}

TEST_P(Illumination, MirrorAddsKrTimesTheReflectedRay) {
    Scene s = onePixel();
    s.ambient = Vec3(1.0);
    Material mirror = blank();
    mirror.kr = 0.5;
    addTargetPlane(s, mirror);
    addBackdrop(s, -10.0, {0, 0, 1}, {0.3, 0.6, 0.9});
    expectColour(pixel(s), 0.5 * Vec3(0.3, 0.6, 0.9));
    EXPECT_EQ(last_.rays.reflected, 1u);
}

TEST_P(Illumination, RayAttenuationScalesAChildByItsDistance) {
    Scene s = onePixel();
    s.ambient = Vec3(1.0);
    s.render.rayAttenuation = {1.0, 0.1, 0.0};  // f(10) = 1 / 2
    Material mirror = blank();
    mirror.kr = 0.5;
    addTargetPlane(s, mirror);
    addBackdrop(s, -10.0, {0, 0, 1}, {0.3, 0.6, 0.9});
    expectColour(pixel(s), 0.25 * Vec3(0.3, 0.6, 0.9));
}

TEST_P(Illumination, SlabRefractsBySnellsLawAndExitsParallel) {
    // 45 degrees onto a glass slab 0 <= z <= 1. With f(d) = min(1, 1/d) the pixel measures the
    // path lengths: inside 1 / cos(theta_t), then 2 / cos 45 to the backdrop at z = 3.
    Scene s = onePixel({-5, 0, -5}, {0, 0, 0});
    s.ambient = Vec3(1.0);
    s.render.rayAttenuation = {0.0, 1.0, 0.0};
    Material glass = blank();
    glass.kt = 1.0;
    glass.ior = 1.5;
    std::uint32_t g = add(s, glass);
    addPlane(s, {0, 0, 0}, {0, 0, -1}, g);
    addPlane(s, {0, 0, 1}, {0, 0, 1}, g);
    Vec3 c{0.2, 0.5, 0.8};
    addBackdrop(s, 3.0, {0, 0, -1}, c);
    double thetaT = std::asin(std::sin(radians(45.0)) / 1.5);
    double inside = 1.0 / std::cos(thetaT);
    double after = 2.0 / std::cos(radians(45.0));
    expectColour(pixel(s), c / (inside * after), kPathLengthTolerance);
    EXPECT_EQ(last_.rays.refracted, 2u);
}

TEST_P(Illumination, SphereRefractsBySnellsLawOnBothSurfaces) {
    // A ray at height 0.5 into a unit glass sphere: incidence 30 degrees, chord 2 cos(theta_t),
    // then deviated by 2 (theta_i - theta_t) towards the axis, on to the backdrop at z = 3.
    Scene s = onePixel({0, 0.5, -5}, {0, 0.5, 0});
    s.ambient = Vec3(1.0);
    s.render.rayAttenuation = {0.0, 1.0, 0.0};
    Material glass = blank();
    glass.kt = 1.0;
    glass.ior = 1.5;
    s.spheres.push_back({{0, 0, 0}, 1.0, add(s, glass)});
    Vec3 c{0.9, 0.7, 0.5};
    addBackdrop(s, 3.0, {0, 0, -1}, c);

    double ti = radians(30.0), tt = std::asin(0.5 / 1.5);
    Vec3 entry{0.0, std::sin(ti), -std::cos(ti)};
    Vec3 inside{0.0, -std::sin(ti - tt), std::cos(ti - tt)};
    double chord = 2.0 * std::cos(tt);
    Vec3 exit = entry + chord * inside;
    double deviation = 2.0 * (ti - tt);
    double after = (3.0 - exit.z) / std::cos(deviation);
    expectColour(pixel(s), c / (chord * after), kPathLengthTolerance);
}

// Camera inside a glass half-space z < 1, looking at its surface from `degrees` off the normal.
Scene insideGlass(double degrees) {
    double a = radians(degrees);
    Scene s = onePixel({0, 0, 0}, {std::sin(a), 0, std::cos(a)});
    s.ambient = Vec3(1.0);
    Material glass = blank();
    glass.kt = 0.8;
    glass.kr = 0.1;
    glass.ior = 1.5;
    addPlane(s, {0, 0, 1}, {0, 0, 1}, add(s, glass));
    addBackdrop(s, 3.0, {0, 0, -1}, {1.0, 0.0, 0.0});   // outside: red
    addBackdrop(s, -3.0, {0, 0, 1}, {0.0, 0.0, 1.0});   // inside, behind the camera: blue
    return s;
}

TEST_P(Illumination, TotalInternalReflectionSendsTheTransmittedWeightToTheMirrorRay) {
    // sin 60 * 1.5 > 1: the refracted ray becomes the mirror ray, weight (1 - kt) kr + kt.
    expectColour(pixel(insideGlass(60.0)), Vec3(0.0, 0.0, 0.2 * 0.1 + 0.8));
    EXPECT_EQ(last_.rays.reflected, 1u);
    EXPECT_EQ(last_.rays.refracted, 0u);
}

TEST_P(Illumination, BelowTheCriticalAngleLightLeavesTheGlass) {
    // sin 30 * 1.5 < 1: kt of the outside plus (1 - kt) kr of the inside.
    expectColour(pixel(insideGlass(30.0)), Vec3(0.8, 0.0, 0.2 * 0.1));
    EXPECT_EQ(last_.rays.refracted, 1u);
}

TEST_P(Illumination, TransmissionMixesAsOneMinusKtReflectedPlusKtTransmitted) {
    Scene s = onePixel();
    s.ambient = Vec3(1.0);
    Material glass = blank();
    glass.ka = 0.1;
    glass.kt = 0.5;
    glass.kr = 0.2;
    glass.ior = 1.0;
    addTargetPlane(s, glass);
    Vec3 front{0.0, 1.0, 0.0}, back{1.0, 0.0, 0.0};
    addBackdrop(s, -10.0, {0, 0, 1}, front);
    addBackdrop(s, 3.0, {0, 0, -1}, back);
    expectColour(pixel(s), 0.5 * (Vec3(0.1) + 0.2 * front) + 0.5 * back);
}

// Two facing mirrors, each adding 0.1 of ambient at every bounce, kr = 0.5.
Scene hallOfMirrors(int maxDepth, double minWeight) {
    Scene s = onePixel();
    s.ambient = Vec3(0.1);
    s.render.maxDepth = maxDepth;
    s.render.minWeight = minWeight;
    Material mirror = blank();
    mirror.ka = 1.0;
    mirror.kr = 0.5;
    std::uint32_t m = add(s, mirror);
    addPlane(s, {0, 0, 0}, {0, 0, -1}, m);
    addPlane(s, {0, 0, -10}, {0, 0, 1}, m);
    return s;
}

double geometricSum(int lastPower) {
    double sum = 0.0;
    for (int k = 0; k <= lastPower; ++k) sum += 0.1 * std::pow(0.5, k);
    return sum;
}

TEST_P(Illumination, MaxDepthEndsTheRayTree) {
    for (int depth : {0, 1, 3}) {
        expectColour(pixel(hallOfMirrors(depth, 0.0)), Vec3(geometricSum(depth)));
        EXPECT_EQ(last_.rays.reflected, static_cast<std::uint64_t>(depth)) << "max depth " << depth;
    }
}

TEST_P(Illumination, MinWeightPrunesFaintRays) {
    // Weights 1, 0.5, 0.25 pass min_weight 0.2; 0.125 does not.
    expectColour(pixel(hallOfMirrors(10, 0.2)), Vec3(geometricSum(2)));
    EXPECT_EQ(last_.rays.reflected, 2u);
}

TEST_P(Illumination, AreaLightIsSampledAtItsCellCentres) {
    Scene s = onePixel();
    Material m = blank();
    m.kd = 1.0;
    addTargetPlane(s, m);
    AreaLight light;
    light.corner = {-1, -1, -4};
    light.edgeU = {2, 0, 0};
    light.edgeV = {0, 2, 0};
    light.samplesU = 3;
    light.samplesV = 2;
    light.intensity = Vec3(0.6);
    s.areaLights.push_back(light);
    double expected = 0.0;
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 3; ++i) {
            Vec3 p = light.corner + ((i + 0.5) / 3.0) * light.edgeU + ((j + 0.5) / 2.0) * light.edgeV;
            expected += (0.6 / 6.0) * glm::dot(Vec3(0, 0, -1), glm::normalize(p));
        }
    }
    expectColour(pixel(s), Vec3(expected));
    EXPECT_EQ(last_.rays.shadow, 6u);
}

INSTANTIATE_TEST_SUITE_P(Backends, Illumination, ::testing::Values(Backend::Cpu, Backend::Vulkan),
                         [](const auto& p) { return std::string(test::backendName(p.param)); });

}  // namespace
}  // namespace eclair
