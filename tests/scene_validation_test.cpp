// scene_validation_test.cpp — sceneProblem refuses every kind of bad value in a Scene built in
// C++, naming the field; the overrides are checked the same way; what only the whole model shows
// (a mesh scaled to nothing) is refused after loading.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <unistd.h>

#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "scene/errors.h"
#include "scene/scene_overrides.h"
#include "scene/scene_validation.h"
#include "test_support.h"

namespace eclair {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Every kind of item once, all valid.
Scene everyKind() {
    Scene s;
    Material glass;
    glass.name = "glass";
    glass.kt = 0.9;
    glass.ior = 1.5;
    s.materials = {glass, Material{}};  // the second one unnamed
    s.pointLights.push_back({{0, 5, -5}, Vec3(1.0), {1, 0, 0}});
    s.areaLights.push_back(AreaLight{});
    s.spheres.push_back({{0, 0, 0}, 1.0, 0});
    Triangle t;
    t.vertex = {Vec3(-1, -1, 2), Vec3(1, -1, 2), Vec3(0, 1, 2)};
    t.normal = {Vec3(0, 0, -1), Vec3(0, 0, -1), Vec3(0, 0, -1)};
    t.smooth = true;
    t.material = 1;
    s.triangles.push_back(t);
    s.cones.push_back({{2, -1, 0}, 0.5, {2, 1, 0}, 0.25, 1});
    s.planes.push_back({{0, -1, 0}, {0, 1, 0}, 1});
    return s;
}

TEST(SceneValidation, AValidSceneHasNoProblem) {
    EXPECT_FALSE(sceneProblem(everyKind())) << sceneProblem(everyKind()).message();
    EXPECT_FALSE(sceneProblem(Scene{})) << "the defaults are valid";
}

TEST(SceneValidation, EachKindOfBadValueIsRefusedNamingTheField) {
    struct Case {
        std::function<void(Scene&)> spoil;
        const char* expected;  // the whole message: key and problem
    };
    const Case cases[] = {
        {[](Scene& s) { s.width = 0; }, "image.width: must be in [1, 16384] (got 0)"},
        {[](Scene& s) { s.height = 16385; }, "image.height: must be in [1, 16384] (got 16385)"},
        {[](Scene& s) { s.camera.fov = 180.0; }, "camera.fov: vertical field of view must be in (0, 180) degrees (got 180)"},
        {[](Scene& s) { s.camera.from.x = kNan; }, "camera.from: element 0 is not finite (got nan)"},
        {[](Scene& s) { s.camera.at = s.camera.from; }, "camera.at: must differ from camera.from"},
        {[](Scene& s) { s.camera.up = Vec3(0.0); }, "camera.up: must not be the zero vector"},
        {[](Scene& s) { s.camera.up = {0, 0, 2}; }, "camera.up: must not be parallel to the viewing direction"},
        {[](Scene& s) { s.background.y = -0.5; }, "background: element 1 must be >= 0 (got -0.5)"},
        {[](Scene& s) { s.ambient.z = kInf; }, "ambient: element 2 is not finite (got inf)"},
        {[](Scene& s) { s.render.maxDepth = 65; }, "render.max_depth: must be in [0, 64] (got 65)"},
        {[](Scene& s) { s.render.minWeight = kNan; }, "render.min_weight: must be in [0, 1] (got nan)"},
        {[](Scene& s) { s.render.rayAttenuation = Vec3(0.0); },
         "render.ray_attenuation: attenuation [a0, a1, a2] must not be all zero"},
        {[](Scene& s) { s.render.aa.maxSpp = 48; }, "render.aa.max_spp: must be a power of 2 (e.g. 16, 32, 64)"},
        {[](Scene& s) { s.render.aa.spp = 0; }, "render.aa.spp: must be in [1, 4096]"},
        {[](Scene& s) { s.materials[0].kt = 1.5; }, "materials.glass.kt: must be in [0, 1] (got 1.5)"},
        {[](Scene& s) { s.materials[0].shininess = kInf; }, "materials.glass.n: must be finite (got inf)"},
        {[](Scene& s) { s.materials[1].ior = 0.0; }, "materials[1].ior: must be > 0 (got 0)"},
        {[](Scene& s) { s.materials[1].diffuse.x = -1.0; }, "materials[1].diffuse: element 0 must be >= 0 (got -1)"},
        {[](Scene& s) { s.pointLights[0].intensity.z = -2.0; }, "point_lights[0].intensity: element 2 must be >= 0 (got -2)"},
        {[](Scene& s) { s.pointLights[0].attenuation = Vec3(0.0); },
         "point_lights[0].attenuation: attenuation [a0, a1, a2] must not be all zero"},
        {[](Scene& s) { s.pointLights[0].position.y = kNan; }, "point_lights[0].position: element 1 is not finite (got nan)"},
        {[](Scene& s) { s.areaLights[0].samplesV = 0; }, "area_lights[0].samples: each count must be in [1, 64] (got 4 x 0)"},
        {[](Scene& s) { s.areaLights[0].edgeV = 3.0 * s.areaLights[0].edgeU; }, "area_lights[0].edge_v: must not be parallel to edge_u"},
        {[](Scene& s) { s.areaLights[0].edgeU = Vec3(0.0); }, "area_lights[0].edge_u: must not be the zero vector"},
        {[](Scene& s) { s.spheres[0].radius = -1.0; }, "spheres[0].radius: must be > 0 (got -1)"},
        {[](Scene& s) { s.spheres[0].material = 7; }, "spheres[0].material: index 7 is out of range (the scene has 2 materials)"},
        {[](Scene& s) { s.triangles[0].vertex[2] = s.triangles[0].vertex[0]; }, "triangles[0].vertices: degenerate triangle (zero area)"},
        {[](Scene& s) { s.triangles[0].vertex[2].y = kInf; }, "triangles[0].vertices.2: element 1 is not finite (got inf)"},
        {[](Scene& s) { s.triangles[0].normal[1] = {0, 0, 2}; }, "triangles[0].normals.1: must be a unit vector (length 2)"},
        {[](Scene& s) { s.triangles[0].material = 2; }, "triangles[0].material: index 2 is out of range (the scene has 2 materials)"},
        {[](Scene& s) { s.cones[0].baseRadius = s.cones[0].apexRadius = 0.0; }, "cones[0].apex_radius: both radii are zero"},
        {[](Scene& s) { s.cones[0].apex = s.cones[0].base; }, "cones[0].apex: must differ from base"},
        {[](Scene& s) { s.cones[0].apexRadius = -0.25; }, "cones[0].apex_radius: must be >= 0 (got -0.25)"},
        {[](Scene& s) { s.planes[0].normal = {0, 0.5, 0}; }, "planes[0].normal: must be a unit vector (length 0.5)"},
        {[](Scene& s) { s.planes[0].material = 9; }, "planes[0].material: index 9 is out of range (the scene has 2 materials)"},
    };
    for (const Case& c : cases) {
        Scene s = everyKind();
        c.spoil(s);
        EXPECT_EQ(sceneProblem(s).message(), c.expected);
    }
}

TEST(SceneValidation, TheFirstProblemIsThrownNamingTheSource) {
    Scene s = everyKind();
    s.spheres[0].radius = 0.0;
    try {
        requireValidScene(s, "scenes/a.json");
        FAIL() << "expected SceneError";
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(), "scenes/a.json: spheres[0].radius: must be > 0 (got 0)");
    }
    EXPECT_NO_THROW(requireValidScene(everyKind(), "scenes/a.json"));
}

TEST(SceneOverrides, ChangeOnlyWhatIsSet) {
    Scene s = everyKind();
    SceneOverrides o;
    o.width = 64;
    o.shadows = false;
    o.aaMode = AaMode::Uniform;
    o.spp = 4;
    applyOverrides(s, o);
    EXPECT_EQ(s.width, 64);
    EXPECT_EQ(s.height, Scene{}.height);
    EXPECT_FALSE(s.render.shadows);
    EXPECT_EQ(s.render.maxDepth, Scene{}.render.maxDepth);
    EXPECT_EQ(s.render.aa.mode, AaMode::Uniform);
    EXPECT_EQ(s.render.aa.spp, 4);
    EXPECT_EQ(s.render.aa.maxSpp, Antialiasing{}.maxSpp);

    Antialiasing adaptive;
    adaptive.mode = AaMode::Adaptive;
    adaptive.baseSpp = 4;
    adaptive.maxSpp = 64;
    adaptive.seed = 9;
    SceneOverrides all;
    all.setAntialiasing(adaptive);
    EXPECT_EQ(withOverrides(s, all).render.aa.maxSpp, 64);
    EXPECT_EQ(withOverrides(s, all).render.aa.seed, 9u);
}

TEST(SceneOverrides, ABadOverrideIsRefusedNamingTheKey) {
    auto refusal = [](const SceneOverrides& o) -> std::string {
        Scene s = everyKind();
        s.sourcePath = "a.json";
        try {
            applyOverrides(s, o);
        } catch (const SceneError& e) {
            return e.what();
        }
        return "";
    };
    SceneOverrides width;
    width.width = 0;
    EXPECT_EQ(refusal(width), "a.json with the overrides: image.width: must be in [1, 16384] (got 0)");
    SceneOverrides depth;
    depth.maxDepth = -1;
    EXPECT_EQ(refusal(depth), "a.json with the overrides: render.max_depth: must be in [0, 64] (got -1)");
    SceneOverrides threshold;
    threshold.threshold = 0.0;
    EXPECT_EQ(refusal(threshold), "a.json with the overrides: render.aa.threshold: must be in (0, 1]");
}

// A mesh placed by a transform that scales it to nothing: every face reads as valid, the merged
// triangles have no area left, and the load refuses the model.
TEST(SceneLoader, AModelOnlyTheMergeBreaksIsRefused) {
    // Written outside scenes/, which SceneLoader.EveryShippedSceneLoads lists at the same time.
    const std::filesystem::path folder = std::filesystem::temp_directory_path() /
        ("eclair-validation-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    const std::string path = (folder / "scale-to-nothing.json").string();
    std::ofstream(path) << R"({"objects": [{"type": "mesh", "file": ")" +
                               test::sourcePath("scenes/meshes/icosphere.obj") +
                               R"(", "transform": {"scale": 1e-200}}]})";
    std::string error;
    try {
        loadScene(path);
    } catch (const SceneError& e) {
        error = e.what();
    }
    std::filesystem::remove_all(folder);
    EXPECT_EQ(error.rfind(path + ": triangles[", 0), 0u) << error;
    EXPECT_NE(error.find("].vertices: degenerate triangle (zero area)"), std::string::npos) << error;
}

}  // namespace
}  // namespace eclair
