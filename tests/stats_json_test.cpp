// stats_json_test.cpp — `eclair render --stats-json`: on both backends and in every antialiasing
// mode the keys written are exactly those docs/stats-schema.md documents, with its types, and the
// values agree with the render (size, rays, samples, device).
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binary_runner.h"
#include "test_support.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::RunResult;
using StatsJson = test::ScratchFolderTest;

const char* kScene = R"({"image": {"width": 16, "height": 12}, "materials": {"m": {"kr": 0.5}},
  "lights": [{"type": "point", "position": [0, 4, -4]}],
  "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"},
              {"type": "plane", "point": [0,-1,0], "normal": [0,1,0], "material": "m"}]})";

// docs/stats-schema.md's table: key -> type ("integer", "string or null", ...).
std::map<std::string, std::string> documentedKeys() {
    std::ifstream in(test::sourcePath("docs/stats-schema.md"));
    const std::regex row(R"(^\| `([^`]+)` \| ([a-z ]+) \|)");
    std::map<std::string, std::string> keys;
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, row)) keys[m[1]] = m[2];
    }
    return keys;
}

std::string typeOf(const json& value) {
    if (value.is_null()) return "null";
    if (value.is_boolean()) return "boolean";
    if (value.is_number_integer()) return "integer";
    if (value.is_number()) return "number";
    if (value.is_string()) return "string";
    if (value.is_array()) return "array";
    return "object";
}

// Every key below `value`, arrays' elements as "[]", with the type found.
void flatten(const json& value, const std::string& path, std::map<std::string, std::set<std::string>>& out) {
    if (!path.empty()) out[path].insert(typeOf(value));
    if (value.is_object()) {
        for (const auto& [key, child] : value.items()) flatten(child, path.empty() ? key : path + "." + key, out);
    } else if (value.is_array()) {
        for (const json& element : value) flatten(element, path + "[]", out);
    }
}

bool typeAllowed(const std::string& found, const std::string& documented) {
    if (found == "integer" && documented.find("number") != std::string::npos) return true;  // 2 is a number
    std::istringstream alternatives(std::regex_replace(documented, std::regex(" or "), " "));
    for (std::string t; alternatives >> t;) {
        if (t == found) return true;
    }
    return false;
}

json renderStats(const std::string& scene, const std::string& flags, const std::string& name) {
    RunResult r = test::run("render " + scene + " " + flags + " --stats-json " + name);
    EXPECT_EQ(r.exitCode, 0) << flags << ": " << r.output;
    std::ifstream in(name);
    return json::parse(in);
}

TEST_F(StatsJson, KeysAndTypesAreTheDocumentedSchemaOnBothBackends) {
    const std::string scene = write("scene.json", kScene);
    std::vector<std::string> runs = {"--backend cpu --threads 2", "--backend cpu --spp 2", "--backend cpu --aa adaptive"};
    if (test::vulkanContext()) {
        runs.push_back("--device llvmpipe");
        runs.push_back("--device llvmpipe --aa adaptive --max-spp 8");
    } else if (test::vulkanRequired()) {
        FAIL() << "Vulkan required: " << test::vulkanUnavailableReason();
    }
    std::map<std::string, std::set<std::string>> found;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const json stats = renderStats(scene, "-o " + path("out.png") + " " + runs[i], path("stats" + std::to_string(i) + ".json"));
        flatten(stats, "", found);
        EXPECT_EQ(stats["schema"], "eclair-render-stats");
        EXPECT_EQ(stats["schema_version"], 1);
        EXPECT_EQ(stats["eclair"]["version"], ECLAIR_VERSION);
        EXPECT_EQ(stats["image"]["width"], 16);
        EXPECT_EQ(stats["image"]["region"]["x1"], 16);
        EXPECT_EQ(stats["image"]["region"]["y1"], 12);
        const json& rays = stats["rays"];
        EXPECT_EQ(rays["total"].get<std::uint64_t>(), rays["camera"].get<std::uint64_t>() + rays["shadow"].get<std::uint64_t>() +
                                                           rays["reflected"].get<std::uint64_t>() + rays["refracted"].get<std::uint64_t>());
        EXPECT_GT(rays["reflected"].get<std::uint64_t>(), 0u) << "the sphere and the floor are mirrors";
        EXPECT_EQ(stats["render"]["samples"], rays["camera"]);
        EXPECT_EQ(stats["scene"]["primitives"]["spheres"], 1);
        EXPECT_EQ(stats["scene"]["primitives"]["planes"], 1);
        EXPECT_EQ(stats["output"]["format"], "png");
        const json& device = stats["devices"][0];
        EXPECT_EQ(device["backend"], runs[i].find("cpu") != std::string::npos ? "cpu" : "vulkan");
        const std::string mode = stats["render"]["antialiasing"]["mode"];
        if (mode == "none") {
            EXPECT_EQ(rays["camera"], 16 * 12);
        }
        if (mode == "uniform") {
            EXPECT_EQ(rays["camera"], 16 * 12 * 2);
        }
        if (mode == "adaptive") {
            EXPECT_FALSE(stats["render"]["antialiasing"]["levels"].empty());
        }
        if (runs[i].find("--threads 2") != std::string::npos) {
            EXPECT_EQ(device["threads"], 2);
            EXPECT_TRUE(device["driver"].is_null());
        }
        if (device["backend"] == "vulkan") {
            EXPECT_TRUE(device["driver"].is_string());
            // lavapipe's workers (ctest sets LP_NUM_THREADS=2); null for any other device.
            if (device["driver"].get<std::string>().find("llvmpipe") != std::string::npos) {
                EXPECT_TRUE(device["threads"].is_number_unsigned());
            } else {
                EXPECT_TRUE(device["threads"].is_null());
            }
        }
        for (const char* time : {"load", "setup", "render", "write", "total"}) {
            EXPECT_GE(stats["times_seconds"][time].get<double>(), 0.0) << time;
        }
    }
    const std::map<std::string, std::string> documented = documentedKeys();
    ASSERT_GT(documented.size(), 50u) << "the table of docs/stats-schema.md";
    for (const auto& [key, types] : found) {
        auto doc = documented.find(key);
        if (doc == documented.end()) {
            ADD_FAILURE() << key << " is written but not documented in docs/stats-schema.md";
            continue;
        }
        for (const std::string& t : types) EXPECT_TRUE(typeAllowed(t, doc->second)) << key << ": " << t << ", documented " << doc->second;
    }
    for (const auto& [key, type] : documented) EXPECT_TRUE(found.count(key)) << key << " is documented but never written";
    // Written atomically: nothing but the files asked for is left in the folder.
    EXPECT_TRUE(folderHoldsOnly(2 + runs.size())) << "scene, image and one statistics file per run";
}

TEST_F(StatsJson, DashWritesOnlyJsonToStdout) {
    const std::string scene = write("scene.json", kScene);
    RunResult r = test::runBinarySplit(ECLAIR_BINARY, "render " + scene + " -o " + path("out.pfm") + " --backend cpu --stats-json -");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const json stats = json::parse(r.out);  // throws, failing the test, on anything but JSON
    EXPECT_EQ(stats["output"]["format"], "pfm");
    EXPECT_NE(r.err.find("  resolution  16x12"), std::string::npos) << "the summary goes to stderr: " << r.err;
}

TEST_F(StatsJson, UnwritableFileIsAnErrorNamingIt) {
    const std::string scene = write("scene.json", kScene);
    RunResult r = test::run("render " + scene + " -o " + path("out.png") + " --backend cpu --stats-json " + path("no/such/folder/s.json"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("s.json: cannot create output file"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace eclair
