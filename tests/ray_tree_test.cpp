// ray_tree_test.cpp — `eclair explain`'s ray trees: hand-built trees of small scenes with values
// computed by hand, cut nodes, and the tree's returned intensity against the rendered pixel.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/explain_command.h"
#include "app/ray_tree_text.h"
#include "cpu/cpu_renderer.h"
#include "io/scene_loader.h"
#include "scene/errors.h"
#include "scene/ray_tree_comparison.h"
#include "test_support.h"
#include "vulkan/kernel_specialization.h"

namespace eclair {
namespace {

constexpr double kTight = 1e-9;

Material blank(const std::string& name) { return test::blankMaterial(name); }
std::uint32_t add(Scene& s, Material m) { return test::addMaterial(s, std::move(m)); }

// One pixel whose centre ray runs exactly from `from` to `at`.
Scene onePixel(Vec3 from, Vec3 at, Vec3 up = {0, 1, 0}) {
    Scene s = test::onePixelScene(from, at, up);
    s.render.maxDepth = 5;
    s.sourcePath = "test scene";
    return s;
}

void expectVec(const Vec3& actual, const Vec3& expected, double tolerance, const char* what) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], tolerance) << what << " channel " << k;
}

// A 45° mirror plane through (0, 0, 2) sends the camera ray (along +z) up to a diffuse plane
// y = 3, lit by a point light at (0, 1, 2) straight below the hit.
Scene mirrorOverDiffusePlane() {
    Scene s = onePixel({0, 0, 0}, {0, 0, 1});
    s.ambient = Vec3(0.1);
    Material mirror = blank("mirror");
    mirror.kr = 0.8;
    Material matte = blank("matte");
    matte.ka = 0.2;
    matte.kd = 0.5;
    matte.ks = 0.25;
    matte.shininess = 10.0;
    matte.diffuse = {1.0, 0.5, 0.25};
    s.planes.push_back({{0, 0, 2}, glm::normalize(Vec3(0, 1, -1)), add(s, mirror)});
    s.planes.push_back({{0, 3, 0}, {0, -1, 0}, add(s, matte)});
    s.pointLights.push_back({{0, 1, 2}, Vec3(1.0), {1, 0, 0}});
    return s;
}

TEST(RayTree, MirrorOverDiffusePlaneHasHandComputedTerms) {
    const Scene scene = mirrorOverDiffusePlane();
    const ExplainedSample e = CpuRenderer(scene, 1).explainSample(0, 0, -1);
    const RayNode& camera = e.root;
    EXPECT_EQ(camera.kind, RayNodeKind::Camera);
    ASSERT_TRUE(camera.hit);
    EXPECT_EQ(camera.primitive, "plane");
    EXPECT_EQ(camera.index, 0u);
    EXPECT_EQ(camera.material, "mirror");
    EXPECT_NEAR(camera.distance, 2.0, kTight);
    expectVec(camera.ambient, Vec3(0.0), kTight, "mirror ambient");
    ASSERT_EQ(camera.lights.size(), 1u);
    EXPECT_NEAR(camera.lights[0].nDotL, std::sqrt(0.5), kTight);  // L = +y, N = (0, 1, -1)/√2
    EXPECT_NEAR(camera.lights[0].vDotR, 1.0, kTight);             // R = -z = V
    EXPECT_NEAR(camera.mirrorFactor, 0.8, kTight);
    EXPECT_EQ(camera.refractFactor, 0.0);

    ASSERT_EQ(camera.children.size(), 1u);
    const RayNode& up = camera.children[0];
    EXPECT_EQ(up.kind, RayNodeKind::Reflected);
    EXPECT_EQ(up.depth, 1);
    EXPECT_NEAR(up.weight, 0.8, kTight);
    expectVec(up.direction, {0, 1, 0}, kTight, "mirror direction");
    ASSERT_TRUE(up.hit);
    EXPECT_EQ(up.material, "matte");
    EXPECT_EQ(up.index, 1u);
    EXPECT_NEAR(up.distance, 3.0, 1e-3);  // less the spawn offset
    expectVec(up.ambient, {0.02, 0.01, 0.005}, kTight, "ka Sd Ia");
    ASSERT_EQ(up.lights.size(), 1u);
    const LightTerm& light = up.lights[0];
    EXPECT_NEAR(light.nDotL, 1.0, 1e-7);
    EXPECT_NEAR(light.vDotR, 1.0, 1e-7);
    EXPECT_EQ(light.attenuation, 1.0);
    expectVec(light.transmittance, Vec3(1.0), 0.0, "unoccluded");
    EXPECT_TRUE(light.occluders.empty());
    expectVec(light.diffuse, {0.5, 0.25, 0.125}, 1e-7, "kd Sd N.L");
    expectVec(light.specular, Vec3(0.25), 1e-6, "ks (V.R)^10");
    expectVec(up.local, {0.77, 0.51, 0.38}, 1e-6, "local");
    expectVec(up.intensity, {0.77, 0.51, 0.38}, 1e-6, "the diffuse plane's intensity");
    EXPECT_TRUE(up.children.empty());
    expectVec(camera.reflected, up.intensity, 0.0, "I_refl");
    expectVec(camera.intensity, 0.8 * Vec3(0.77, 0.51, 0.38), 1e-6, "kr I_refl");
}

TEST(RayTree, NodesBeyondMaxDepthAndUnderMinWeightAreShownCut) {
    Scene scene = mirrorOverDiffusePlane();
    scene.render.maxDepth = 0;
    ExplainedSample e = CpuRenderer(scene, 1).explainSample(0, 0, -1);
    ASSERT_EQ(e.root.children.size(), 1u);
    EXPECT_EQ(e.root.children[0].cut, RayCut::MaxDepth);
    EXPECT_NEAR(e.root.children[0].weight, 0.8, kTight);
    expectVec(e.root.intensity, Vec3(0.0), 0.0, "nothing traced past the mirror");

    scene.render.maxDepth = 5;
    scene.render.minWeight = 0.9;
    e = CpuRenderer(scene, 1).explainSample(0, 0, -1);
    ASSERT_EQ(e.root.children.size(), 1u);
    EXPECT_EQ(e.root.children[0].cut, RayCut::MinWeight);
    EXPECT_NE(rayTreeText(e).find("cut by min_weight"), std::string::npos) << rayTreeText(e);
}

// The camera sits inside a glass sphere (r = 1, n = 1.5) at (0, -0.8, 0) and looks along +z: it
// meets the surface at 53.13° (sin 0.8 > 1/1.5), so every bounce is totally reflected.
Scene glassSphereFromInside() {
    Scene scene = onePixel({0, -0.8, 0}, {0, -0.8, 1});
    scene.ambient = Vec3(0.1);
    Material glass = blank("glass");
    glass.ka = 1.0;
    glass.kt = 0.9;
    glass.ior = 1.5;
    scene.spheres.push_back({{0, 0, 0}, 1.0, add(scene, glass)});
    scene.render.maxDepth = 2;
    return scene;
}

TEST(RayTree, GlassSphereTotalInternalReflectionMirrorsWithTheRefractedWeight) {
    const Scene scene = glassSphereFromInside();
    const ExplainedSample e = CpuRenderer(scene, 1).explainSample(0, 0, -1);

    const RayNode& camera = e.root;
    ASSERT_TRUE(camera.hit);
    EXPECT_EQ(camera.primitive, "sphere");
    EXPECT_NEAR(camera.distance, 0.6, kTight);
    EXPECT_TRUE(camera.totalInternalReflection);
    EXPECT_NEAR(camera.mirrorFactor, 0.9, kTight);  // (1 - kt) kr + kt
    EXPECT_EQ(camera.refractFactor, 0.0);
    ASSERT_EQ(camera.children.size(), 1u);
    const RayNode& first = camera.children[0];
    EXPECT_EQ(first.kind, RayNodeKind::TirMirror);
    expectVec(first.direction, {0, 0.96, 0.28}, kTight, "mirrored about (0, 0.8, -0.6)");
    EXPECT_NEAR(first.distance, 1.2, 1e-3);  // the chord 2 cos θ
    ASSERT_EQ(first.children.size(), 1u);
    const RayNode& second = first.children[0];
    EXPECT_EQ(second.kind, RayNodeKind::TirMirror);
    EXPECT_NEAR(second.weight, 0.81, kTight);
    ASSERT_EQ(second.children.size(), 1u);
    EXPECT_EQ(second.children[0].cut, RayCut::MaxDepth);
    EXPECT_NEAR(second.children[0].weight, 0.729, kTight);
    // Each node adds (1 - kt) ka Ia = 0.01: 0.01, 0.01 + 0.9·0.01, 0.01 + 0.9·0.019.
    expectVec(second.intensity, Vec3(0.01), 1e-12, "depth 2");
    expectVec(first.intensity, Vec3(0.019), 1e-12, "depth 1");
    expectVec(camera.intensity, Vec3(0.0271), 1e-12, "camera");
}

// A plane seen from above, lit from (4, 4, 0) through a glass sphere (kt 0.5, Sd (1, .5, .25))
// centred on the shadow ray: two crossings filter the light by (kt Sd)^2.
Scene filteredShadow() {
    Scene scene = onePixel({0, 5, -5}, {0, 0, 0});
    Material floor = blank("floor");
    floor.kd = 1.0;
    Material filter = blank("filter");
    filter.kt = 0.5;
    filter.diffuse = {1.0, 0.5, 0.25};
    scene.planes.push_back({{0, 0, 0}, {0, 1, 0}, add(scene, floor)});
    scene.spheres.push_back({{2, 2, 0}, 0.5, add(scene, filter)});
    scene.pointLights.push_back({{4, 4, 0}, Vec3(1.0), {1, 0, 0}});
    return scene;
}

TEST(RayTree, FilteredShadowNamesItsOccluderAndTransmittance) {
    const Scene scene = filteredShadow();
    const ExplainedSample e = CpuRenderer(scene, 1).explainSample(0, 0, -1);

    ASSERT_TRUE(e.root.hit);
    EXPECT_EQ(e.root.material, "floor");
    EXPECT_NEAR(e.root.distance, 5.0 * std::sqrt(2.0), kTight);
    ASSERT_EQ(e.root.lights.size(), 1u);
    const LightTerm& light = e.root.lights[0];
    const Vec3 t = {0.25, 0.0625, 0.015625};
    expectVec(light.transmittance, t, kTight, "(kt Sd)^2");
    ASSERT_EQ(light.occluders.size(), 1u);
    EXPECT_EQ(light.occluders[0].primitive, "sphere");
    EXPECT_EQ(light.occluders[0].index, 0u);
    EXPECT_EQ(light.occluders[0].material, "filter");
    EXPECT_EQ(light.occluders[0].crossings, 2);
    EXPECT_NEAR(light.nDotL, std::sqrt(0.5), 1e-7);
    expectVec(light.diffuse, std::sqrt(0.5) * t, 1e-7, "kd N.L T");
    expectVec(e.root.intensity, std::sqrt(0.5) * t, 1e-7, "the pixel");
    EXPECT_NE(rayTreeText(e).find("through sphere 0 'filter' x2"), std::string::npos) << rayTreeText(e);
}

TEST(RayTree, ReturnedIntensityEqualsTheRenderedPixel) {
    for (const char* name : {"refraction", "reflection", "area_light", "transparent_shadows", "fresnel",
                             "total_internal_reflection", "ray_attenuation"}) {
        Scene scene = loadScene(test::sourcePath(std::string("scenes/features/") + name + ".json"));
        scene.width = 40;
        scene.height = 30;
        scene.render.aa.mode = AaMode::None;
        const CpuRenderer reference(scene, 2);
        const RenderResult render = reference.render();
        for (int y = 0; y < scene.height; y += 3) {
            for (int x = 0; x < scene.width; x += 3) {
                const glm::vec3 tree(reference.explainSample(x, y, -1).root.intensity);
                ASSERT_EQ(tree, render.image.at(x, y)) << name << " pixel " << x << ", " << y;
            }
        }
    }
}

TEST(RayTree, SampleKIsTheSampleTheRenderTraced) {
    Scene scene = loadScene(test::sourcePath("scenes/features/refraction.json"));
    scene.width = 32;
    scene.height = 24;
    scene.render.aa.mode = AaMode::Uniform;
    scene.render.aa.spp = 1;
    scene.render.aa.seed = 7;
    const CpuRenderer reference(scene, 2);
    const RenderResult render = reference.render();
    for (int y = 0; y < scene.height; y += 2) {
        for (int x = 0; x < scene.width; x += 2) {
            const Vec3 c = glm::clamp(reference.explainSample(x, y, 0).root.intensity, Vec3(0.0), Vec3(1.0));
            ASSERT_EQ(glm::vec3(c), render.image.at(x, y)) << x << ", " << y;
        }
    }
}

TEST(RayTree, PixelOutsideTheImageOrAnUntakenSampleIsRefused) {
    Scene scene = mirrorOverDiffusePlane();
    ExplainOptions o;
    o.x = 1;
    EXPECT_THROW(explainPixel(scene, o), SceneError);
    o.x = 0;
    o.sample = 0;
    EXPECT_THROW(explainPixel(scene, o), SceneError);  // no antialiasing: only the centre
    scene.render.aa.mode = AaMode::Uniform;
    scene.render.aa.spp = 4;
    o.sample = 4;
    EXPECT_THROW(explainPixel(scene, o), SceneError);
    o.sample = 3;
    EXPECT_NO_THROW(explainPixel(scene, o));
}

TEST(RayTree, JsonAndSvgHoldEveryNode) {
    const Scene scene = mirrorOverDiffusePlane();
    const ExplainedSample e = CpuRenderer(scene, 1).explainSample(0, 0, -1);
    const nlohmann::json j = rayTreeJson(e);
    EXPECT_EQ(j["root"]["material"], "mirror");
    EXPECT_EQ(j["root"]["children"][0]["material"], "matte");
    EXPECT_NEAR(j["root"]["children"][0]["lights"][0]["diffuse"][1].get<double>(), 0.25, 1e-7);
    const std::string svg = rayTreeSvg(e);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("&apos;matte&apos;"), std::string::npos);
    EXPECT_NE(svg.find("reflected 0.8"), std::string::npos) << svg;  // the edge's label
}

// The Vulkan kernel's recorded tree beside the CPU reference's: the same shape (kind, depth,
// surface of every traced node) and values within float tolerance, in absolute units.
void expectGpuTreeMatches(const Scene& scene, std::size_t expectedNodes) {
    ExplainOptions o;
    const ExplainedSample cpu = explainPixel(scene, o);
    const RayNode gpu = recordGpuRayTree(*test::vulkanContext(), scene, o);
    const RayTreeComparison c = compareRayTrees(cpu.root, gpu);
    EXPECT_TRUE(c.problems.empty()) << c.problems.front() << "\n" << rayTreeComparisonText(c, "gpu");
    ASSERT_EQ(c.nodes.size(), expectedNodes) << rayTreeComparisonText(c, "gpu");
    for (const ComparedNode& node : c.nodes) {
        for (const ComparedValue& v : node.values) {
            const std::string what = node.path + " " + v.name;
            if (std::string(v.name) == "distance") {
                EXPECT_LE(v.difference, 1e-4 * v.cpu.x) << what;
            } else if (std::string(v.name) == "origin") {
                EXPECT_LE(v.difference, 1e-4 * std::max(1.0, glm::length(v.cpu))) << what;
            } else {
                EXPECT_LE(v.difference, 1e-5) << what << ": cpu " << v.cpu.x << " gpu " << v.gpu.x;
            }
        }
    }
    for (const ComparedNode& node : c.nodes) {
        EXPECT_EQ(node.lights.size(), node.cpu->lights.size()) << node.path;
        for (const ComparedLight& light : node.lights) {
            for (const ComparedValue& v : light.values) {
                EXPECT_LE(v.difference, 1e-5) << node.path << (light.area ? " area light " : " point light ") << light.index << " " << v.name << ": cpu "
                                              << v.cpu.x << " gpu " << v.gpu.x;
            }
        }
    }
    EXPECT_NE(rayTreeComparisonText(c, "gpu").find("local"), std::string::npos);
}

// The GPU tree's one light term at `node`, checked to be point light 0.
const LightTerm& onlyPointLight(const RayNode& node) {
    EXPECT_EQ(node.lights.size(), 1u);
    EXPECT_FALSE(node.lights.at(0).area);
    EXPECT_EQ(node.lights.at(0).index, 0u);
    return node.lights.at(0);
}

TEST(RayTreeOnGpu, MirrorOverDiffusePlaneMatchesTheCpuTree) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    expectGpuTreeMatches(mirrorOverDiffusePlane(), 2);  // the mirror, then the matte plane (kr 0: no child)
}

TEST(RayTreeOnGpu, GlassSphereTotalInternalReflectionMatchesTheCpuTree) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const Scene scene = glassSphereFromInside();
    expectGpuTreeMatches(scene, 3);  // camera and two TIR mirrors (the third cut by max_depth)
    const RayNode gpu = recordGpuRayTree(*test::vulkanContext(), scene, ExplainOptions{});
    ASSERT_EQ(gpu.children.size(), 1u);
    EXPECT_EQ(gpu.children[0].kind, RayNodeKind::TirMirror);
    EXPECT_NEAR(gpu.mirrorFactor, 0.9, 1e-6);
    EXPECT_EQ(gpu.refractFactor, 0.0);
}

TEST(RayTreeOnGpu, FilteredShadowMatchesTheCpuTree) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    expectGpuTreeMatches(filteredShadow(), 1);  // the floor; its local colour holds (kt Sd)^2
}

TEST(RayTreeOnGpu, FilteredShadowRecordsTheLightsTransmittanceAndNDotL) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const RayNode gpu = recordGpuRayTree(*test::vulkanContext(), filteredShadow(), ExplainOptions{});
    const LightTerm& light = onlyPointLight(gpu);
    const Vec3 t = {0.25, 0.0625, 0.015625};  // (kt Sd)^2
    expectVec(light.transmittance, t, 1e-6, "GPU (kt Sd)^2");
    EXPECT_NEAR(light.nDotL, std::sqrt(0.5), 1e-6);
    EXPECT_EQ(light.samplesInFront, 1);
    EXPECT_EQ(light.samplesLit, 1);
    EXPECT_NEAR(light.attenuation, 1.0, 1e-6);
    EXPECT_NEAR(light.w, 0.0, 1e-6);  // ks 0
    expectVec(light.diffuse, std::sqrt(0.5) * t, 1e-6, "GPU kd N.L T");
    expectVec(light.specular, Vec3(0.0), 1e-6, "GPU specular");
}

TEST(RayTreeOnGpu, PinkShadowOfTheFeatureSceneHasTheRosesTransmittance) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const Scene scene = loadScene(test::sourcePath("scenes/features/transparent_shadows.json"));
    ExplainOptions o;
    o.x = o.y = 80;
    const RayNode gpu = recordGpuRayTree(*test::vulkanContext(), scene, o);
    const LightTerm& light = onlyPointLight(gpu);
    expectVec(light.transmittance, {0.64, 0.0576, 0.1024}, 1e-6, "two crossings of sphere 0 'rose'");
    EXPECT_NEAR(light.nDotL, 0.886955, 1e-6);
    const ExplainedSample cpu = explainPixel(scene, o);
    EXPECT_NEAR(light.nDotL, cpu.root.lights.at(0).nDotL, 1e-6);
}

TEST(RayTreeOnGpu, MirrorOverDiffusePlaneRecordsEachNodesLightTerms) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const RayNode gpu = recordGpuRayTree(*test::vulkanContext(), mirrorOverDiffusePlane(), ExplainOptions{});
    const LightTerm& mirror = onlyPointLight(gpu);
    EXPECT_NEAR(mirror.nDotL, std::sqrt(0.5), 1e-6);  // L = +y, N = (0, 1, -1)/√2
    EXPECT_NEAR(mirror.vDotR, 1.0, 1e-6);
    expectVec(mirror.diffuse, Vec3(0.0), 1e-6, "the mirror's kd 0");
    ASSERT_EQ(gpu.children.size(), 1u);
    const LightTerm& matte = onlyPointLight(gpu.children[0]);
    EXPECT_NEAR(matte.nDotL, 1.0, 1e-6);
    EXPECT_NEAR(matte.vDotR, 1.0, 1e-6);
    EXPECT_NEAR(matte.w, 0.25, 1e-6);
    expectVec(matte.transmittance, Vec3(1.0), 0.0, "unoccluded");
    expectVec(matte.diffuse, {0.5, 0.25, 0.125}, 1e-6, "kd Sd N.L");
    expectVec(matte.specular, Vec3(0.25), 1e-5, "ks (V.R)^10");
}

TEST(RayTreeOnGpu, AreaLightHalfBehindTheSurfaceHasTheCpusMeans) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = mirrorOverDiffusePlane();
    // Rows at y 2.625, 2.875, 3.125, 3.375: the matte plane y = 3 (facing -y) sees the first two.
    scene.areaLights.push_back({.corner = {-1, 2.5, 1}, .edgeU = {2, 0, 0}, .edgeV = {0, 1, 0}, .intensity = Vec3(0.5)});
    expectGpuTreeMatches(scene, 2);
    const RayNode gpu = recordGpuRayTree(*test::vulkanContext(), scene, ExplainOptions{});
    ASSERT_EQ(gpu.children.size(), 1u);
    ASSERT_EQ(gpu.children[0].lights.size(), 2u);
    const LightTerm& area = gpu.children[0].lights[1];
    EXPECT_TRUE(area.area);
    EXPECT_EQ(area.samples, 16);
    EXPECT_EQ(area.samplesInFront, 8);
    EXPECT_GT(area.nDotL, 0.0);
    EXPECT_LE(area.nDotL, 1.0);  // a mean, not the sum over 8 samples
}

TEST(RayTreeOnGpu, MoreLightTermsThanTheRecorderKeepsAreRefused) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = filteredShadow();
    scene.render.shadows = false;
    for (std::uint32_t i = 0; i < gpu::kRayTreeLightCapacity; ++i) {
        scene.pointLights.push_back({{4, 4, double(i)}, Vec3(0.001), {1, 0, 0}});
    }
    try {
        recordGpuRayTree(*test::vulkanContext(), scene, ExplainOptions{});
        FAIL() << "a tree of " << scene.pointLights.size() << " light terms was recorded";
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find("257 light terms"), std::string::npos) << e.what();
    }
}

TEST(RayTreeOnGpu, DefaultPipelinesDoNotRecordATree) {
    Scene scene = mirrorOverDiffusePlane();
    const DeviceInfo device{.type = VK_PHYSICAL_DEVICE_TYPE_CPU};
    for (const AaMode aa : {AaMode::None, AaMode::Uniform, AaMode::Adaptive}) {
        scene.render.aa.mode = aa;
        const PipelineSpecializations p = pipelineSpecializations(scene, GpuRenderOptions{}, device);
        for (const SpecializationValues* v : {&p.tracer, &p.refiner, &p.lists}) {
            EXPECT_EQ((*v)[gpu::kSpecRecordTree], 0u);
        }
    }
    GpuRenderOptions record;
    record.recordTree = GpuRenderOptions::TreeSample{.x = 3, .y = 2, .sample = 1};
    const PipelineSpecializations p = pipelineSpecializations(scene, record, device);
    EXPECT_EQ(p.tracer[gpu::kSpecRecordTree], 1u);
    EXPECT_EQ(p.tracer[gpu::kSpecRecordPixel], 2u << 16 | 3u);
    EXPECT_EQ(p.tracer[gpu::kSpecRecordSample], 1u);
}

}  // namespace
}  // namespace eclair
