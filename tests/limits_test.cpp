// limits_test.cpp — the limits of docs/scene-format.md ("Limits"), issue 12: finite but huge
// values (`s 0 0 0 1e19` around the camera, `ks 1e308`, colours of 1e300) are refused by every
// reader naming the key or line, and scenes with every value at its bound render finite pixels on
// both backends; files that include each other many times stop at the file limit, polygons at
// the vertex limit; integer keys are exact (never wrapped into range, as 2^32 + 1 area-light
// samples once read as 1), and the bytes of one load's files together stop at the byte limit.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/nff_reader.h"
#include "io/obj_reader.h"
#include "io/scene_loader.h"
#include "scene/errors.h"
#include "scene/polygon_triangulation.h"
#include "scene/scene_validation.h"
#include "test_support.h"

namespace eclair {
namespace {

using test::renderWith;

template <typename Load>
std::string errorOf(Load&& load) {
    try {
        load();
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

std::string jsonError(const std::string& text) {
    return errorOf([&] { parseSceneJson(text, "bad.json"); });
}

std::string nffError(const std::string& text) {
    return errorOf([&] { parseNff(text, "bad.nff"); });
}

std::string objError(const std::string& obj, const std::string& mtl) {
    return errorOf([&] { parseObj(obj, "bad.obj", [&](const std::string&) { return MtlLibrary{"bad.mtl", mtl}; }); });
}

// A JSON scene of one sphere of material "m" with `material` as its keys, plus `extra` top-level
// members (each ending with a comma).
std::string sceneWith(const std::string& material, const std::string& extra = "", const std::string& sphere = R"("center": [0, 0, 0], "radius": 1)") {
    return "{" + extra + R"("materials": {"m": {)" + material + R"(}}, "objects": [{"type": "sphere", )" + sphere +
           R"(, "material": "m"}]})";
}

TEST(NumericLimits, HugeJsonValuesAreRefusedNamingTheKey) {
    EXPECT_EQ(jsonError(sceneWith("", "", R"("center": [0, 0, 0], "radius": 1e19)")),
              "bad.json: objects[0].radius: must be in [1e-06, 1e+06] (got 1e+19)");
    EXPECT_EQ(jsonError(sceneWith("", "", R"("center": [0, 1e19, 0], "radius": 1)")),
              "bad.json: objects[0].center: element 1 must be in [-1e+06, 1e+06] (got 1e+19)");
    EXPECT_EQ(jsonError(sceneWith(R"("ks": 1e308)")), "bad.json: materials.m.ks: must be <= 1e+06 (got 1e+308)");
    EXPECT_EQ(jsonError(sceneWith(R"("n": 1e300)")), "bad.json: materials.m.n: must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(jsonError(sceneWith(R"("diffuse": [1, 1e300, 1])")),
              "bad.json: materials.m.diffuse: element 1 must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(jsonError(sceneWith(R"("ior": 1e-9, "kt": 0.5)")), "bad.json: materials.m.ior: must be in [0.001, 1000] (got 1e-09)");
    EXPECT_EQ(jsonError(sceneWith(R"("kt": 1, "diffuse": [1, 2, 1])")),
              "bad.json: materials.m.diffuse: element 1 times kt must be <= 1 (a shadow ray through the surface would gain "
              "light) (got 2)");
    EXPECT_EQ(jsonError(sceneWith("", R"("background": [1e300, 0, 0],)")), "bad.json: background: element 0 must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(jsonError(sceneWith("", R"("ambient": [0, 0, 1e300],)")), "bad.json: ambient: element 2 must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(jsonError(sceneWith("", R"("lights": [{"type": "point", "position": [0, 5, 0], "intensity": [1e300, 1, 1]}],)")),
              "bad.json: lights[0].intensity: element 0 must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(jsonError(sceneWith("", R"("lights": [{"type": "point", "position": [0, 5, 0], "attenuation": [1, 0, 1e300]}],)")),
              "bad.json: lights[0].attenuation: element 2 must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(jsonError(sceneWith("", R"("camera": {"from": [0, 0, -1e7]},)")),
              "bad.json: camera.from: element 2 must be in [-1e+06, 1e+06] (got -1e+07)");
    EXPECT_EQ(jsonError(sceneWith("", R"("render": {"ray_attenuation": [1e300, 0, 0]},)")),
              "bad.json: render.ray_attenuation: element 0 must be <= 1e+06 (got 1e+300)");
}

const std::string kView = "v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 4 4\n";

TEST(NumericLimits, HugeNffValuesAreRefusedNamingTheLine) {
    const std::string material = "f 1 1 1 0.5 0.5 10 0 1\n";
    EXPECT_EQ(nffError(kView + material + "s 0 0 0 1e19\n"), "bad.nff:9: s: radius: must be in [1e-06, 1e+06] (got 1e+19)");
    EXPECT_EQ(nffError(kView + "f 1 1 1 1e300 0 1 0 1\n"), "bad.nff:8: f: kd: must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(nffError(kView + "f 1e300 1 1 1 0 1 0 1\n"), "bad.nff:8: f: diffuse: element 0 must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(nffError("b 1e300 0 0\n" + kView), "bad.nff:1: b: element 0 must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(nffError(kView + "l 0 5 0 1 1e300 1\n"), "bad.nff:8: l: intensity: element 1 must be <= 1e+06 (got 1e+300)");
    EXPECT_EQ(nffError(kView + material + "p 3\n0 0 0\n1 0 0\n0 1e19 0\n"),
              "bad.nff:12: p: element 1 must be in [-1e+06, 1e+06] (got 1e+19)");
    EXPECT_EQ(nffError(kView + material + "c 0 0 0 1 0 1 0 1e19\n"),
              "bad.nff:9: c: apex_radius: must be <= 1e+06 (got 1e+19)");
    EXPECT_EQ(nffError("v\nfrom 0 0 -5e6\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 4 4\n"),
              "bad.nff:1: view: from: element 2 must be in [-1e+06, 1e+06] (got -5e+06)");
}

TEST(NumericLimits, HugeObjAndMtlValuesAreRefusedNamingTheLine) {
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    EXPECT_EQ(objError("v 0 0 0\nv 1e300 0 0\n", ""),
              "bad.obj:2: \"1e300\" is out of range (coordinates must be within +-1e+06)");
    const std::string withMtl = "mtllib a.mtl\nusemtl a\n" + triangle;
    EXPECT_EQ(objError(withMtl, "newmtl a\nillum 2\nKd 1e300 1 1\n"),
              "bad.obj:1: mtllib: bad.mtl:3: Kd: \"1e300\" is out of range (at most 1e+06)");
    EXPECT_EQ(objError(withMtl, "newmtl a\nNi 1e-9\n"), "bad.obj:1: mtllib: bad.mtl:2: Ni must be in [0.001, 1000] (got 1e-09)");
    // Valid numbers one by one, a shadow-ray amplifier together (kt = 1 - d = 1, Kd = 3).
    EXPECT_EQ(objError(withMtl, "newmtl a\nillum 4\nKd 3 1 1\nd 0\n"),
              "bad.obj:1: mtllib: bad.mtl:1: material \"a\": diffuse: element 0 times kt must be <= 1 (a shadow ray through "
              "the surface would gain light) (got 3)");
}

// `v` exactly, as JSON.
std::string num(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

// Every value at or near its bound at once (the bounds of scene/scene_validation.h, so that a
// wider bound is tested by this scene too): the farthest coordinates, the largest colours,
// coefficients, exponent and attenuation, the smallest and largest radius and ior, a shadow ray
// through 12 clear spheres (kt * diffuse = 1), mirrors facing each other (a ray tree of depth
// 10: deeper ones come near lavapipe's loop limit).
std::string sceneAtTheBounds(bool farFromOrigin) {
    const std::string x = num(kMaxCoordinate), c = num(kMaxColour), k = num(kMaxCoefficient), a = num(kMaxAttenuation);
    const std::string colour = "[" + c + ", " + c + ", " + c + "]";
    const std::string from = farFromOrigin ? "[" + x + ", " + x + ", -" + x + "]" : "[0, 0, 0]";
    const std::string at = farFromOrigin ? "[-" + x + ", -" + x + ", " + x + "]" : "[0, 0, 1]";
    std::string clear;
    for (int i = 0; i < 12; ++i) {
        clear += R"(, {"type": "sphere", "center": [)" + std::to_string(-3 + i) + R"(, 2, 6], "radius": 0.45, "material": "clear"})";
    }
    return R"({
      "camera": {"from": )" + from + R"(, "at": )" + at + R"(, "up": [0, 1, 0], "fov": 170},
      "image": {"width": 12, "height": 9},
      "background": )" + colour + R"(, "ambient": )" + colour + R"(,
      "render": {"max_depth": 10, "ray_attenuation": [1e-300, )" + a + ", " + a + R"(], "aa": {"mode": "none"}},
      "materials": {
        "hot": {"ka": )" + k + R"(, "kd": )" + k + R"(, "ks": )" + k + R"(, "n": )" + num(kMaxExponent) + R"(, "diffuse": )" + colour +
           R"(, "specular": )" + colour + R"(},
        "mirror": {"ka": )" + k + R"(, "kd": )" + k + R"(, "n": 0, "kr": 1, "diffuse": [)" + c + R"(, 0, 1], "fresnel": true, "ior": )" +
           num(kMaxIor) + R"(},
        "clear": {"kt": 1, "diffuse": [1, 1, 1], "ior": )" + num(kMinIor) + R"(, "kd": )" + k + R"(, "ks": )" + k + R"(},
        "dense": {"kt": 0.5, "kr": 0.5, "diffuse": [2, 2, 2], "ior": )" + num(kMaxIor) + R"(}
      },
      "lights": [
        {"type": "point", "position": [0, 5, 6], "intensity": )" + colour + R"(, "attenuation": [1e-300, 0, 0]},
        {"type": "point", "position": [)" + x + ", -" + x + ", " + x + R"(], "intensity": )" + colour + R"(, "attenuation": [0, 0, )" + a + R"(]},
        {"type": "area", "corner": [-)" + x + ", " + x + ", -" + x + R"(], "edge_u": [)" + x + R"(, 0, 0], "edge_v": [0, 0, )" + x +
           R"(], "samples": [8, 8], "intensity": )" + colour + R"(, "attenuation": [0, 1e-300, 0]}
      ],
      "objects": [
        {"type": "sphere", "center": [0, 0, 0], "radius": )" + x + R"(, "material": "hot"},
        {"type": "sphere", "center": [-)" + x + ", -" + x + ", " + x + R"(], "radius": )" + x + R"(, "material": "mirror"},
        {"type": "sphere", "center": [0.5, 0, 3], "radius": )" + num(kMinRadius) + R"(, "material": "hot"},
        {"type": "sphere", "center": [1, -1, 4], "radius": 0.8, "material": "dense"},
        {"type": "plane", "point": [0, 0, )" + x + R"(], "normal": [0, 0, -1], "material": "mirror"},
        {"type": "plane", "point": [0, 0, -)" + x + R"(], "normal": [0, 0, 1], "material": "mirror"},
        {"type": "triangle", "vertices": [[-)" + x + ", -" + x + ", " + x + "], [" + x + ", -" + x + ", " + x + "], [0, " + x + ", -" + x +
           R"(]], "material": "hot"},
        {"type": "cone", "base": [-2, -2, 5], "apex": [-2, -1, 5], "base_radius": )" + num(kMinRadius) +
           R"(, "apex_radius": 0, "material": "hot"},
        {"type": "cylinder", "base": [)" + x + ", " + x + ", " + x + "], \"apex\": [-" + x + ", -" + x + ", -" + x + R"(], "radius": )" + x +
           R"(, "material": "dense"},
        {"type": "sphere", "center": [-2, 0, 5], "radius": 1, "material": "mirror"},
        {"type": "sphere", "center": [2, 0, 5], "radius": 1, "material": "mirror"})" +
           clear + R"(
      ]})";
}

// Issue 12's case: 8 JSON files, each including the next 10 times, would expand to 10^7 spheres
// (10^7 file reads). The load stops at the 1025th file read.
TEST(WorkLimits, FilesIncludingEachOtherStopAtTheFileLimit) {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("eclair-includes-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    for (int level = 0; level < 8; ++level) {
        std::ofstream file(folder / ("level" + std::to_string(level) + ".json"));
        file << R"({"materials": {"m": {}}, "objects": [)";
        if (level == 7) {
            file << R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})";
        } else {
            for (int k = 0; k < 10; ++k) file << (k ? ", " : "") << R"({"type": "include", "file": "level)" << level + 1 << R"(.json"})";
        }
        file << "]}";
    }
    const std::string error = errorOf([&] { loadScene((folder / "level0.json").string()); });
    std::filesystem::remove_all(folder);
    EXPECT_EQ(error.rfind((folder / "level0.json").string() + ": objects[", 0), 0u) << error;
    EXPECT_NE(error.find(": the scene reads more than 1024 files (every include and mesh counts each time it is read)"),
              std::string::npos)
        << error;
}

// The bytes of every file of one load together are capped (kMaxLoadBytes), checked before each
// file is read: a load whose limit is its exact total reads; one byte less refuses the mesh
// that would pass it, naming it and the limit. The mesh's material file counts too, and the
// last include is a sparse file of kMaxInputFileBytes that is never read (were it read, the
// error would be about its NUL bytes).
TEST(WorkLimits, BytesOfAllFilesTogetherStopAtTheLoadLimitBeforeTheFileIsRead) {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("eclair-bytes-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(folder / name) << text;
        return std::uint64_t(text.size());
    };
    const std::uint64_t mtlBytes = write("tri.mtl", "newmtl red\nKd 1 0 0\n");
    const std::uint64_t total =
        mtlBytes +
        write("main.json", R"({"materials": {"m": {}}, "objects": [{"type": "mesh", "file": "tri.obj"}, {"type": "include", "file": "big.json"}]})") +
        write("tri.obj", "mtllib tri.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write("big.json", "");
    const std::string main = (folder / "main.json").string();
    const std::string withoutBig = errorOf([&] { loadScene(main, total); });
    std::filesystem::resize_file(folder / "big.json", kMaxInputFileBytes);
    const std::string big = errorOf([&] { loadScene(main, total + kMaxInputFileBytes - 1); });
    const std::string mtl = errorOf([&] { loadScene(main, total - 1); });
    std::filesystem::remove_all(folder);
    // An empty big.json is itself an error (not JSON): the bytes before it were all read.
    EXPECT_NE(withoutBig.find("objects[1].file: in \"big.json\""), std::string::npos) << withoutBig;
    EXPECT_EQ(withoutBig.find("limit"), std::string::npos) << withoutBig;
    EXPECT_NE(big.find((folder / "big.json").string() + ": scene file of 1073741824 bytes takes the load past its limit of " +
                       std::to_string(total + kMaxInputFileBytes - 1) + " bytes read in all (" + std::to_string(total) +
                       " read before it"),
              std::string::npos)
        << big;
    EXPECT_NE(mtl.find("tri.mtl: material file of " + std::to_string(mtlBytes) + " bytes takes the load past its limit of " +
                       std::to_string(total - 1)),
              std::string::npos)
        << mtl;
    EXPECT_EQ(kMaxLoadBytes, std::uint64_t(4) << 30);
}

TEST(WorkLimits, NffPolygonOverTheVertexLimitIsRefusedBeforeItsVertices) {
    const std::string view = "v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 4 4\nf 1 1 1 1 0 0 0 1\n";
    const std::string error = errorOf([&] { parseNff(view + "p " + std::to_string(kMaxPolygonVertices + 1) + "\n", "big.nff"); });
    EXPECT_EQ(error, "big.nff:9: p: a polygon of 65537 vertices is more than the limit of 65536");
}

// 2^32 + 1 read through an int was 1: a valid-looking count from a hostile one.
TEST(IntegerKeys, AreaLightSamplesMustBeExactIntegersInRange) {
    auto withSamples = [](const std::string& samples) {
        return R"({"lights": [{"type": "area", "corner": [0, 5, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "samples": )" +
               samples + "}]}";
    };
    EXPECT_EQ(jsonError(withSamples("[4294967297, 1]")), "bad.json: lights[0].samples: each count must be in [1, 64] (got 4294967297 x 1)");
    EXPECT_EQ(jsonError(withSamples("[2, 18446744073709551615]")),
              "bad.json: lights[0].samples: each count must be in [1, 64] (got 2 x 18446744073709551615)");
    EXPECT_EQ(jsonError(withSamples("[2, -4294967295]")), "bad.json: lights[0].samples: each count must be in [1, 64] (got 2 x -4294967295)");
    EXPECT_EQ(jsonError(withSamples("[2, 2.5]")), "bad.json: lights[0].samples: expected an array of 2 integers");
    EXPECT_EQ(jsonError(withSamples("[64, 1]")), "");
}

// Every other integer key goes through one reader: beyond 64 bits (as unsigned JSON numbers) it
// used to wrap to a small negative number.
TEST(IntegerKeys, IntegersOutOfRangeAreRefusedNotWrapped) {
    EXPECT_EQ(jsonError(R"({"image": {"width": 4294967297}})"),
              "bad.json: image.width: integer out of range (4294967297 is outside [-1000000000, 1000000000])");
    EXPECT_EQ(jsonError(R"({"render": {"max_depth": 18446744073709551611}})"),
              "bad.json: render.max_depth: integer out of range (18446744073709551611 is outside [-1000000000, 1000000000])");
    EXPECT_EQ(jsonError(R"({"render": {"aa": {"mode": "uniform", "spp": 4294967300}}})"),
              "bad.json: render.aa.spp: integer out of range (4294967300 is outside [-1000000000, 1000000000])");
    EXPECT_EQ(jsonError(R"({"render": {"aa": {"seed": 18446744073709551615}}})"),
              "bad.json: render.aa.seed: integer out of range (18446744073709551615 is outside [-1000000000, 1000000000])");
    const std::string nff = "v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 4294967297 4\n";
    EXPECT_EQ(errorOf([&] { parseNff(nff, "big.nff"); }), "big.nff:7: x resolution must be an integer in [-1000000000, 1000000000]");
}

class SceneAtTheBounds : public ::testing::TestWithParam<Backend> {
protected:
    void SetUp() override {
        if (GetParam() == Backend::Vulkan) ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    }
};

TEST_P(SceneAtTheBounds, RendersOnlyFinitePixels) {
    for (bool far : {false, true}) {
        const Scene scene = test::sceneFromJson(sceneAtTheBounds(far));
        const RenderResult result = renderWith(GetParam(), scene);
        std::size_t nonFinite = 0;
        for (const glm::vec3& p : result.image.pixels) nonFinite += !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        EXPECT_EQ(nonFinite, 0u) << (far ? "far from the origin" : "inside the largest sphere");
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, SceneAtTheBounds, ::testing::Values(Backend::Cpu, Backend::Vulkan),
                         [](const auto& p) { return std::string(test::backendName(p.param)); });

}  // namespace
}  // namespace eclair
