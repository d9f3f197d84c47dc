// layering_test.cpp — the folders of host/ are layers, and every #include respects the table
// host/CMakeLists.txt links by: scene at the bottom; io, cpu, vulkan and cli (the executables'
// shared command-line parts) on it; app and lab on top.
// From shaders/, the scene model reads only the shared limits, the BVH node layout and the sample
// pattern (where a pixel's samples lie: both backends' positions, bit for bit), the CPU reference
// also the path signature format, and the Vulkan backend and the lab anything.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

struct Layer {
    std::set<std::string> folders;         // host/ folders it may include
    std::set<std::string> sharedHeaders;   // headers of shaders/ it may include; "*" = any
    bool vulkanHeaders = false;            // <vulkan/...>
};

const std::map<std::string, Layer>& layers() {
    static const std::map<std::string, Layer> table{
        {"scene", {{"scene"}, {"render_limits.h", "bvh_layout.h", "sample_pattern.h"}, false}},
        {"io", {{"scene", "io"}, {"render_limits.h"}, false}},
        {"cpu", {{"scene", "cpu"}, {"render_limits.h", "path_signature.h"}, false}},
        {"vulkan", {{"scene", "vulkan"}, {"*"}, true}},
        {"cli", {{"scene", "cli"}, {"render_limits.h"}, false}},
        {"app", {{"scene", "io", "cpu", "vulkan", "cli", "app"}, {"render_limits.h"}, true}},
        {"lab", {{"scene", "io", "cpu", "vulkan", "cli", "lab"}, {"*"}, true}},
    };
    return table;
}

// The layering problems of one source file of folder `layer`, one line each.
std::vector<std::string> problemsOf(const fs::path& file, const std::string& layer) {
    static const std::regex quoted(R"re(^\s*#\s*include\s+"([^"]+)")re");
    static const std::regex angled(R"re(^\s*#\s*include\s+<([^>]+)>)re");
    const Layer& rules = layers().at(layer);
    std::set<std::string> shared;
    for (const auto& e : fs::directory_iterator(test::sourcePath("shaders"))) shared.insert(e.path().filename().string());
    std::vector<std::string> problems;
    std::ifstream in(file);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::smatch m;
        const std::string where = file.string() + ":" + std::to_string(number) + ": ";
        if (std::regex_search(line, m, quoted)) {
            const std::string name = m[1];
            const auto slash = name.find('/');
            if (slash == std::string::npos) {
                if (!shared.count(name)) {
                    problems.push_back(where + "\"" + name + "\" is neither folder-qualified nor a shaders/ header");
                } else if (!rules.sharedHeaders.count("*") && !rules.sharedHeaders.count(name)) {
                    problems.push_back(where + layer + " may not include shaders/" + name);
                }
            } else if (const std::string folder = name.substr(0, slash); !rules.folders.count(folder)) {
                problems.push_back(where + layer + " may not include " + folder + "/ (" + name + ")");
            }
        } else if (std::regex_search(line, m, angled) && std::string(m[1]).starts_with("vulkan/") &&
                   !rules.vulkanHeaders) {
            problems.push_back(where + layer + " may not include <" + std::string(m[1]) + ">");
        }
    }
    return problems;
}

std::vector<std::string> layeringProblems(const fs::path& host) {
    std::vector<std::string> problems;
    for (const auto& folder : fs::directory_iterator(host)) {
        if (!folder.is_directory()) continue;
        const std::string layer = folder.path().filename().string();
        if (!layers().count(layer)) {
            problems.push_back(folder.path().string() + ": a folder the layering table does not know");
            continue;
        }
        for (const auto& file : fs::recursive_directory_iterator(folder.path())) {
            const std::string ext = file.path().extension().string();
            if (ext != ".h" && ext != ".cpp") continue;
            for (std::string& p : problemsOf(file.path(), layer)) problems.push_back(std::move(p));
        }
    }
    return problems;
}

TEST(Layering, EveryIncludeRespectsTheLayerTable) {
    const std::vector<std::string> problems = layeringProblems(test::sourcePath("host"));
    std::string all;
    for (const std::string& p : problems) all += p + "\n";
    EXPECT_TRUE(problems.empty()) << all;
}

// The rule can fail: a CPU-reference file that reaches into the Vulkan backend is caught.
TEST(Layering, CatchesTheCpuReferenceIncludingTheVulkanBackend) {
    const fs::path root = fs::temp_directory_path() / ("eclair_layering_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "cpu");
    std::ofstream(root / "cpu" / "leak.cpp") << "#include \"scene/scene.h\"\n#include \"vulkan/gpu_renderer.h\"\n"
                                                "#include <vulkan/vulkan.h>\n#include \"gpu_types.h\"\n";
    const std::vector<std::string> problems = layeringProblems(root);
    fs::remove_all(root);
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_NE(problems[0].find("cpu may not include vulkan/ (vulkan/gpu_renderer.h)"), std::string::npos) << problems[0];
    EXPECT_NE(problems[1].find("cpu may not include <vulkan/vulkan.h>"), std::string::npos) << problems[1];
    EXPECT_NE(problems[2].find("cpu may not include shaders/gpu_types.h"), std::string::npos) << problems[2];
}

}  // namespace
}  // namespace eclair
