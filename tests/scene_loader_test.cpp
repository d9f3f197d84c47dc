// scene_loader_test.cpp — good scenes parse; every kind of bad input names the file and key.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/scene_loader.h"
#include "scene/aabb.h"
#include "scene/errors.h"
#include "test_support.h"

namespace eclair {
namespace {

// Scenes the tests write into scenes/ begin so, and the sweep of shipped scenes passes them by.
constexpr const char* kScratchPrefix = "loader_test_";

// The SceneError message for `json`, or "" when it parses.
std::string errorFor(const std::string& json) {
    try {
        parseSceneJson(json, "bad.json");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

const char* kMinimal = R"({
  "materials": {"m": {}},
  "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}]
})";

TEST(SceneLoader, ParsesTheIssueExampleWithComments) {
    Scene s = test::sceneFromJson(R"({
      "camera": {"from": [0,1,-6], "at": [0,0,0], "up": [0,1,0], "fov": 40},
      "image": {"width": 32, "height": 24},
      "background": [0.05,0.05,0.1],          // colour of rays that hit nothing
      "ambient": [0.2,0.2,0.2],
      "render": {"max_depth": 5, "min_weight": 0.0, "ray_attenuation": [1,0,0]},
      "materials": {"glass": {"ka": 0.1, "kd": 0.1, "ks": 0.5, "n": 64, "diffuse": [1,1,1],
                              "specular": [1,1,1], "kr": 0.1, "kt": 0.9, "ior": 1.5, "fresnel": false},
                    "floor": {}},
      "lights": [{"type": "point", "position": [5,5,-5], "intensity": [1,1,1], "attenuation": [1,0,0]},
                 {"type": "area", "corner": [0,4,0], "edge_u": [1,0,0], "edge_v": [0,0,1], "samples": [4,2],
                  "intensity": [1,1,1], "attenuation": [1,0,0]}],
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "glass"},
                  {"type": "plane", "point": [0,-1,0], "normal": [0,2,0], "material": "floor"}] })");
    EXPECT_EQ(s.width, 32);
    EXPECT_EQ(s.render.maxDepth, 5);
    ASSERT_EQ(s.materials.size(), 2u);
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_DOUBLE_EQ(s.materials[s.spheres[0].material].kt, 0.9);
    ASSERT_EQ(s.planes.size(), 1u);
    EXPECT_DOUBLE_EQ(s.planes[0].normal.y, 1.0);  // normalised
    EXPECT_EQ(s.pointLights.size(), 1u);
    ASSERT_EQ(s.areaLights.size(), 1u);
    EXPECT_EQ(s.areaLights[0].samplesU, 4);
    EXPECT_EQ(s.areaLights[0].samplesV, 2);
}

TEST(SceneLoader, EveryShippedSceneLoads) {
    int scenes = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(test::sourcePath("scenes"))) {
        std::string ext = e.path().extension().string();
        if (ext != ".json" && ext != ".nff" && ext != ".obj") continue;
        if (e.path().filename().string().starts_with(kScratchPrefix)) continue;  // another test's
        EXPECT_NO_THROW(loadScene(e.path().string())) << e.path();
        ++scenes;
    }
    EXPECT_GE(scenes, 23);  // showcase, meshes, 14 feature scenes, 5 SPD scenes, 2 OBJ meshes
}

// A file name in scenes/ that no other test, nor another process of this suite (ctest runs
// them two at a time), writes or removes: one test's file once vanished under the other's load.
std::string scratchSceneName() {
    return std::string(kScratchPrefix) + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
           std::to_string(::getpid()) + ".json";
}

// Scene text written next to the shipped scenes, so relative paths resolve into scenes/.
Scene sceneInScenesFolder(const std::string& json, const std::string& name = scratchSceneName()) {
    const std::string path = test::sourcePath("scenes/" + name);
    std::ofstream(path) << json;
    struct Remove {
        std::string path;
        ~Remove() { std::filesystem::remove(path); }
    } remove{path};
    return loadScene(path);
}

std::string loadError(const std::string& json, const std::string& name = scratchSceneName()) {
    try {
        sceneInScenesFolder(json, name);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(SceneLoader, MeshIsPlacedScaledRotatedTranslated) {
    Scene s = sceneInScenesFolder(R"({
      "materials": {"red": {"diffuse": [1, 0, 0]}},
      "objects": [{"type": "mesh", "file": "meshes/l_prism.obj", "material": "red",
                   "transform": {"scale": [2, 1, 1], "rotate": {"axis": [0, 0, 1], "degrees": 90},
                                 "translate": [10, 0, 0]}}]})");
    ASSERT_EQ(s.materials.size(), 1u);  // the override replaces the MTL materials
    ASSERT_FALSE(s.triangles.empty());
    Aabb box;
    for (const Triangle& t : s.triangles) {
        EXPECT_EQ(t.material, 0u);
        box.grow(boundsOf(t));
    }
    // The prism spans [0,2] x [0,2] x [0,0.5]: scaled x2 in x, then turned 90 degrees about z
    // (x -> y, y -> -x), then moved by 10 in x.
    EXPECT_NEAR(box.min.x, 8.0, 1e-12);
    EXPECT_NEAR(box.max.x, 10.0, 1e-12);
    EXPECT_NEAR(box.min.y, 0.0, 1e-12);
    EXPECT_NEAR(box.max.y, 4.0, 1e-12);
    EXPECT_NEAR(box.max.z, 0.5, 1e-12);
}

TEST(SceneLoader, MirroringTransformKeepsWindingNormalsOutside) {
    const char* json = R"({"objects": [{"type": "mesh", "file": "meshes/icosphere.obj"%s}]})";
    char plain[256], mirrored[256];
    std::snprintf(plain, sizeof plain, json, "");
    std::snprintf(mirrored, sizeof mirrored, json, R"(, "transform": {"scale": [-1, 1, 1]})");
    for (const char* text : {plain, mirrored}) {
        Scene s = sceneInScenesFolder(text);
        for (const Triangle& t : s.triangles) {
            Vec3 n = glm::cross(t.vertex[1] - t.vertex[0], t.vertex[2] - t.vertex[0]);
            Vec3 centre = (t.vertex[0] + t.vertex[1] + t.vertex[2]) / 3.0;
            ASSERT_GT(glm::dot(n, centre), 0.0) << "winding normal points inwards";
            ASSERT_GT(glm::dot(t.normal[0], t.vertex[0]), 0.0) << "vertex normal points inwards";
        }
    }
}

TEST(SceneLoader, IncludeTakesGeometryMaterialsAndOptionallyLights) {
    Scene with = sceneInScenesFolder(R"({"objects": [{"type": "include", "file": "spd/tree-sf3.nff"}]})");
    Scene without = sceneInScenesFolder(
        R"({"objects": [{"type": "include", "file": "spd/tree-sf3.nff", "lights": false,
                         "transform": {"scale": 2}}]})");
    EXPECT_EQ(with.cones.size(), 15u);
    EXPECT_EQ(with.spheres.size(), 15u);
    EXPECT_EQ(with.pointLights.size(), 7u);
    EXPECT_TRUE(without.pointLights.empty());
    EXPECT_EQ(without.spheres[0].radius, 2.0 * with.spheres[0].radius);
    EXPECT_EQ(with.materials.size(), without.materials.size());
}

TEST(SceneLoader, ImportErrorsNameTheObjectAndTheFile) {
    EXPECT_NE(loadError(R"({"objects": [{"type": "mesh", "file": "meshes/nope.obj"}]})")
                  .find("objects[0].file: in \"meshes/nope.obj\": "), std::string::npos);
    EXPECT_NE(loadError(R"({"objects": [{"type": "mesh", "file": "spd/tree-sf3.nff"}]})")
                  .find("a mesh must be an .obj file"), std::string::npos);
    EXPECT_NE(loadError(R"({"objects": [{"type": "include", "file": "spd/tree-sf3.nff",
                                         "transform": {"scale": [1, 2, 1]}}]})")
                  .find("objects[0].file: transform: a non-uniform scale cannot place spheres or cones"),
              std::string::npos);
    const std::string cycle = scratchSceneName();
    EXPECT_NE(loadError(R"({"objects": [{"type": "include", "file": ")" + cycle + R"("}]})", cycle)
                  .find("includes itself"), std::string::npos);
    EXPECT_NE(loadError(R"({"objects": [{"type": "mesh", "file": "meshes/icosphere.obj",
                                         "transform": {"rotate": {"axis": [0, 0, 0], "degrees": 5}}}]})")
                  .find("objects[0].transform.rotate.axis: must not be the zero vector"), std::string::npos);
    EXPECT_NE(loadError(R"({"objects": [{"type": "triangle", "vertices": [[0,0,0], [1,1,1], [2,2,2]],
                                         "material": "m"}], "materials": {"m": {}}})")
                  .find("objects[0].vertices: degenerate triangle"), std::string::npos);
    EXPECT_NE(loadError(R"({"objects": [{"type": "cone", "base": [0,0,0], "apex": [0,1,0], "base_radius": -1,
                                         "apex_radius": 1, "material": "m"}], "materials": {"m": {}}})")
                  .find("objects[0].base_radius"), std::string::npos);
}

TEST(SceneLoader, MalformedJsonNamesLineAndColumn) {
    std::string e = errorFor("{\n  \"ambient\": [0, 0,\n}");
    EXPECT_NE(e.find("bad.json:3:1"), std::string::npos) << e;
    EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
}

TEST(SceneLoader, UnknownKeyIsNamedByItsPath) {
    EXPECT_NE(errorFor(R"({"camera": {"fvo": 40}})").find("bad.json: camera.fvo: unknown key"), std::string::npos);
    EXPECT_NE(errorFor(R"({"materials": {"m": {"kdd": 1}}})").find("materials.m.kdd: unknown key"), std::string::npos);
    EXPECT_NE(errorFor(R"({"colour": [1,1,1]})").find("colour: unknown key"), std::string::npos);
}

TEST(SceneLoader, WrongTypeIsNamedByItsPath) {
    std::string e = errorFor(R"({"image": {"width": "wide"}})");
    EXPECT_NE(e.find("image.width: expected an integer, got string"), std::string::npos) << e;
    e = errorFor(R"({"ambient": [1, 1]})");
    EXPECT_NE(e.find("ambient: expected an array of 3 numbers"), std::string::npos) << e;
    e = errorFor(R"({"lights": {}})");
    EXPECT_NE(e.find("lights: expected an array"), std::string::npos) << e;
    e = errorFor(R"({"render": {"shadows": 1}})");
    EXPECT_NE(e.find("render.shadows: expected true or false"), std::string::npos) << e;
}

TEST(SceneLoader, InvalidValuesAreNamedByTheirKey) {
    struct Case {
        const char* json;
        const char* expected;
    };
    const Case cases[] = {
        {R"({"materials": {"m": {}}, "objects": [{"type": "sphere", "center": [0,0,0], "radius": -1, "material": "m"}]})",
         "objects[0].radius: must be > 0 (got -1)"},
        {R"({"materials": {"m": {}}, "objects": [{"type": "plane", "point": [0,0,0], "normal": [0,0,0], "material": "m"}]})",
         "objects[0].normal: must not be the zero vector"},
        {R"({"materials": {"m": {"ior": 0}}})", "materials.m.ior: must be > 0"},
        {R"({"materials": {"m": {"kt": 1.5}}})", "materials.m.kt: must be in [0, 1]"},
        {R"({"materials": {"m": {"diffuse": [1, -1, 0]}}})", "materials.m.diffuse: element 1 must be >= 0"},
        {R"({"lights": [{"type": "point", "position": [0,0,0], "attenuation": [0,0,0]}]})",
         "lights[0].attenuation: attenuation [a0, a1, a2] must not be all zero"},
        {R"({"render": {"ray_attenuation": [0,0,0]}})", "render.ray_attenuation: attenuation"},
        {R"({"lights": [{"type": "area", "corner": [0,0,0], "edge_u": [1,0,0], "edge_v": [2,0,0]}]})",
         "lights[0].edge_v: must not be parallel to edge_u"},
        {R"({"lights": [{"type": "area", "corner": [0,0,0], "edge_u": [1,0,0], "edge_v": [0,1,0], "samples": [0, 2]}]})",
         "lights[0].samples: each count must be in [1, 64]"},
        {R"({"lights": [{"type": "spot", "position": [0,0,0]}]})", "lights[0].type: unknown light type \"spot\""},
        {R"({"objects": [{"type": "cube"}]})", "objects[0].type: unknown object type \"cube\""},
        {R"({"objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "glas"}]})",
         "objects[0].material: unknown material \"glas\""},
        {R"({"camera": {"from": [0,0,0], "at": [0,0,0]}})", "camera.at: must differ from camera.from"},
        {R"({"camera": {"up": [0,0,1]}})", "camera.up: must not be parallel"},
        {R"({"camera": {"fov": 180}})", "camera.fov: vertical field of view must be in (0, 180)"},
        {R"({"image": {"width": 0}})", "image.width: must be in [1, 16384]"},
        {R"({"render": {"max_depth": -1}})", "render.max_depth: must be in [0, 64]"},
        {R"({"materials": {"m": {"n": -2}}})", "materials.m.n: must be >= 0"},
        {R"({"objects": [{"type": "sphere", "center": [0,0,0], "material": "m"}]})", "objects[0].radius: missing required key"},
        {R"([1, 2])", "top level: expected an object"},
    };
    for (const Case& c : cases) {
        std::string e = errorFor(c.json);
        EXPECT_NE(e.find(c.expected), std::string::npos) << "scene " << c.json << "\n got: " << e;
        EXPECT_EQ(e.rfind("bad.json: ", 0), 0u) << e;
    }
}

TEST(SceneLoader, NanAndOverflowingNumbersAreRejected) {
    EXPECT_NE(errorFor(R"({"ambient": [NaN, 0, 0]})").find("bad.json:1:14: malformed JSON"), std::string::npos);
    std::string e = errorFor(R"({"ambient": [1e999, 0, 0]})");
    EXPECT_NE(e.find("bad.json: malformed JSON: number overflow parsing '1e999'"), std::string::npos) << e;
}

TEST(SceneLoader, MissingFileNamesThePathAndTheReason) {
    try {
        loadScene("/no/such/scene.json");
        FAIL() << "expected SceneError";
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(), "/no/such/scene.json: cannot open scene file: No such file or directory");
    }
}

TEST(SceneLoader, MinimalSceneUsesDocumentedDefaults) {
    Scene s = test::sceneFromJson(kMinimal);
    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 240);
    EXPECT_EQ(s.render.maxDepth, 5);
    EXPECT_TRUE(s.render.shadows);
    EXPECT_DOUBLE_EQ(s.camera.fov, 40.0);
    EXPECT_DOUBLE_EQ(s.materials[0].kd, 0.7);
}

TEST(SceneLoader, AntialiasingSettingsParseAndAreChecked) {
    Scene s = test::sceneFromJson(R"({"render": {"aa": {"mode": "adaptive", "base_spp": 1, "max_spp": 16,
                                                      "threshold": 0.05, "seed": 3}}})");
    EXPECT_EQ(s.render.aa.mode, AaMode::Adaptive);
    EXPECT_EQ(s.render.aa.baseSpp, 1);
    EXPECT_EQ(s.render.aa.maxSpp, 16);
    EXPECT_EQ(s.render.aa.threshold, 0.05);
    EXPECT_EQ(s.render.aa.seed, 3u);
    EXPECT_EQ(s.render.aa.sweepUps, 2) << "the default";
    EXPECT_EQ(test::sceneFromJson(R"({"render": {"aa": {"mode": "adaptive", "sweep_ups": 0}}})").render.aa.sweepUps, 0);
    EXPECT_EQ(errorFor(R"({"render": {"aa": {"mode": "adaptive", "sweep_ups": 5}}})"),
              "bad.json: render.aa.sweep_ups: must be in [0, 2]");
    EXPECT_EQ(errorFor(R"({"render": {"aa": {"mode": "fancy"}}})"),
              "bad.json: render.aa.mode: unknown mode \"fancy\" (expected none, uniform or adaptive)");
    EXPECT_EQ(errorFor(R"({"render": {"aa": {"mode": "adaptive", "max_spp": 48}}})"),
              "bad.json: render.aa.max_spp: must be a power of 2 (e.g. 16, 32, 64)");
    EXPECT_EQ(errorFor(R"({"render": {"aa": {"spp": 0}}})"), "bad.json: render.aa.spp: must be in [1, 4096]");
    EXPECT_EQ(errorFor(R"({"render": {"aa": {"sp": 4}}})"), "bad.json: render.aa.sp: unknown key");
}

}  // namespace
}  // namespace eclair
