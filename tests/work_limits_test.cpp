// work_limits_test.cpp — bounds on the total work of one load (issue 12): files that include each
// other many times stop at the file limit, polygons at the vertex limit, and integer keys are
// exact (never wrapped into range, as 2^32 + 1 area-light samples once read as 1).
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <string>

#include <gtest/gtest.h>

#include "io/nff_reader.h"
#include "io/scene_loader.h"
#include "scene/errors.h"
#include "scene/polygon_triangulation.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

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

// Issue 12's case: 8 JSON files, each including the next 10 times, would expand to 10^7 spheres
// (10^7 file reads). The load stops at the 1025th file read.
TEST(WorkLimits, FilesIncludingEachOtherStopAtTheFileLimit) {
    const fs::path folder = fs::temp_directory_path() / ("eclair-includes-" + std::to_string(::getpid()));
    fs::create_directories(folder);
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
    fs::remove_all(folder);
    EXPECT_EQ(error.rfind((folder / "level0.json").string() + ": objects[", 0), 0u) << error;
    EXPECT_NE(error.find(": the scene reads more than 1024 files (every include and mesh counts each time it is read)"),
              std::string::npos)
        << error;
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

}  // namespace
}  // namespace eclair
