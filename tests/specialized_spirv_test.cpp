// specialized_spirv_test.cpp — specialization frozen into the SPIR-V before the driver sees it
// (vulkan/specialized_spirv.h): the frozen kernel has no specialization constant left, renders
// every feature scene, the showcase and an SPD scene, in every antialiasing mode, bit for bit as
// the driver's own specialization of the module as built does, and its file under the pipeline
// cache folder, when damaged, is noted, ignored and replaced.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/scene_loader.h"
#include "shader_sources.h"
#include "test_support.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/kernel_specialization.h"
#include "vulkan/specialized_spirv.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

// SPIR-V's instructions that declare or decorate a specialization constant (the SPIR-V
// specification: OpSpecConstantTrue 48 to OpSpecConstantOp 52; OpDecorate 71 with SpecId 1).
int specializationInstructions(std::span<const std::uint32_t> words) {
    int found = 0;
    for (std::size_t i = 5; i < words.size();) {
        const std::uint32_t opcode = words[i] & 0xffffu, count = words[i] >> 16;
        if (count == 0) return -1;  // not SPIR-V
        if ((opcode >= 48 && opcode <= 52) || (opcode == 71 && count >= 3 && words[i + 2] == 1)) ++found;
        i += count;
    }
    return found;
}

SpecializationValues tetraValues() {
    const Scene s = loadScene(test::sourcePath("scenes/spd/tetra-sf3.nff"));
    return pipelineSpecializations(s, {}, DeviceInfo{.type = VK_PHYSICAL_DEVICE_TYPE_CPU, .subgroupAdd = true}).tracer;
}

TEST(SpecializedSpirv, FrozenKernelHasNoSpecializationConstantLeft) {
    const std::span<const std::uint32_t> built = whittedShaderSpirv();
    EXPECT_GT(specializationInstructions(built), 40) << "every constant_id and its SpecId";
    std::string problem;
    const auto frozen = specializeSpirv(built, tetraValues(), problem);
    ASSERT_TRUE(frozen) << problem;
    EXPECT_EQ(specializationInstructions(*frozen), 0);
}

// The scene at 40 x 30 in the given antialiasing mode ("" : its own).
Scene small(const std::string& file, const std::string& aa = "") {
    Scene s = loadScene(test::sourcePath(file));
    s.width = 40;
    s.height = 30;
    if (aa == "uniform") {
        s.render.aa.mode = AaMode::Uniform;
        s.render.aa.spp = 4;
    } else if (aa == "adaptive") {
        s.render.aa.mode = AaMode::Adaptive;
    }
    return s;
}

TEST(SpecializedSpirv, FrozenKernelRendersTheDriversImageBitForBit) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    GpuRenderer gpu(*test::vulkanContext());
    std::vector<std::pair<std::string, std::string>> cases;
    for (const auto& e : fs::directory_iterator(test::sourcePath("scenes/features"))) {
        cases.push_back({"scenes/features/" + e.path().filename().string(), ""});
    }
    for (const char* aa : {"", "uniform", "adaptive"}) cases.push_back({"scenes/showcase.json", aa});
    cases.push_back({"scenes/spd/rings-sf2.nff", "adaptive"});
    cases.push_back({"scenes/meshes.json", ""});
    for (const auto& [file, aa] : cases) {
        SCOPED_TRACE(file + " " + aa);
        const Scene s = small(file, aa);
        // No cache files: the frozen module is this build's, not one an earlier build left.
        const RenderResult frozen = gpu.render(s, {.pipelineCache = false});
        ASSERT_TRUE(frozen.notes.empty()) << frozen.notes[0];
        const RenderResult driver = gpu.render(s, {.freezeSpirv = false, .pipelineCache = false});
        EXPECT_EQ(frozen.rays.total(), driver.rays.total());
        ASSERT_EQ(frozen.image.pixels.size(), driver.image.pixels.size());
        long differing = 0;
        for (std::size_t i = 0; i < frozen.image.pixels.size(); ++i) differing += frozen.image.pixels[i] != driver.image.pixels[i];
        EXPECT_EQ(differing, 0);
    }
}

TEST(SpecializedSpirv, DamagedFileIsNotedIgnoredAndReplaced) {
    const fs::path dir = fs::temp_directory_path() / ("eclair-spirv-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::span<const std::uint32_t> built = whittedShaderSpirv();
    const SpecializationValues values = tetraValues();
    const SpecializedSpirv first = specializedSpirv(built, values, dir.string());
    ASSERT_TRUE(first.specialized) << (first.notes.empty() ? "" : first.notes[0]);
    EXPECT_FALSE(first.fromFile);
    const std::string file = specializedSpirvFileName(dir.string(), built, values);
    ASSERT_TRUE(fs::is_regular_file(file));
    const SpecializedSpirv second = specializedSpirv(built, values, dir.string());
    EXPECT_TRUE(second.fromFile);
    EXPECT_EQ(second.words, first.words);

    {  // one byte of the SPIR-V changed: the checksum no longer matches
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(1000);
        f.put('\x5a');
    }
    const SpecializedSpirv damaged = specializedSpirv(built, values, dir.string());
    EXPECT_FALSE(damaged.fromFile);
    EXPECT_TRUE(damaged.specialized);
    EXPECT_EQ(damaged.words, first.words);
    ASSERT_EQ(damaged.notes.size(), 1u);
    EXPECT_NE(damaged.notes[0].find(file), std::string::npos) << damaged.notes[0];
    EXPECT_NE(damaged.notes[0].find("ignored and rebuilt"), std::string::npos) << damaged.notes[0];
    EXPECT_TRUE(specializedSpirv(built, values, dir.string()).fromFile) << "replaced by a good file";

    fs::remove(file);  // a folder where the file should be: noted twice, still specialized
    fs::create_directory(file);
    const SpecializedSpirv folder = specializedSpirv(built, values, dir.string());
    EXPECT_TRUE(folder.specialized);
    ASSERT_EQ(folder.notes.size(), 2u);
    EXPECT_NE(folder.notes[0].find("not a regular file"), std::string::npos) << folder.notes[0];
    EXPECT_NE(folder.notes[1].find("not kept"), std::string::npos) << folder.notes[1];
    fs::remove_all(dir);
}

}  // namespace
}  // namespace eclair
