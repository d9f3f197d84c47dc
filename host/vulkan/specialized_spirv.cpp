#include "vulkan/specialized_spirv.h"

#include <cstdio>
#include <cstring>
#include <unordered_map>

#include <spirv-tools/optimizer.hpp>

#include "vulkan/cache_file_io.h"
#include "vulkan/pipeline_cache_file.h"

namespace eclair {
namespace {

// Changes whenever the pass list below does, so older files are not taken for this one's output.
constexpr std::uint32_t kPassListVersion = 2;
// Marks a specialized-SPIR-V file's identity (the pipeline cache file format holds it).
constexpr std::uint32_t kSpirvFileTag = 0x53505631;  // "SPV1"
constexpr std::uint32_t kSpirvMagic = 0x07230203;

PipelineCacheIdentity fileIdentity(std::span<const std::uint32_t> spirv, std::span<const std::uint32_t> values) {
    return {.vendorId = kSpirvFileTag, .driverVersion = kPassListVersion,
            .pipelineKey = pipelineKeyOf(spirv, values, kSpirvFileTag, kPassListVersion)};
}

std::span<const std::uint8_t> bytesOf(std::span<const std::uint32_t> words) {
    return {reinterpret_cast<const std::uint8_t*>(words.data()), words.size_bytes()};
}

}  // namespace

std::optional<std::vector<std::uint32_t>> specializeSpirv(std::span<const std::uint32_t> spirv,
                                                           std::span<const std::uint32_t> values, std::string& problem) {
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> defaults;
    for (std::uint32_t id = 0; id < values.size(); ++id) defaults[id] = {values[id]};
    spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_1);
    std::string messages;
    optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* message) {
        if (level <= SPV_MSG_ERROR && messages.size() < 1000) messages += std::string(messages.empty() ? "" : "; ") + message;
    });
    // Every constant_id its value, then plain constants; what is computed from them folded; the
    // calls inlined so that a branch on a feature is a branch on a constant; the code behind
    // false ones dropped; then what the constants make constant propagated and simplified, and
    // what that leaves dead dropped (version 2: the kernels 20-25 % smaller, lavapipe's NIR passes
    // on a warm start that much shorter; their instructions within 0.3 %). Not to SSA form
    // (mem2reg): 5-6x smaller still and half the warm setup, but lavapipe then carries whole
    // records through phis: the kernels executed 4-15 % more instructions (docs/performance.md,
    // "Session 18").
    optimizer.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(defaults))
        .RegisterPass(spvtools::CreateFreezeSpecConstantValuePass())
        .RegisterPass(spvtools::CreateFoldSpecConstantOpAndCompositePass())
        .RegisterPass(spvtools::CreateDeadBranchElimPass())
        .RegisterPass(spvtools::CreateMergeReturnPass())
        .RegisterPass(spvtools::CreateInlineExhaustivePass())
        .RegisterPass(spvtools::CreateEliminateDeadFunctionsPass())
        .RegisterPass(spvtools::CreateDeadBranchElimPass())
        .RegisterPass(spvtools::CreateAggressiveDCEPass())
        .RegisterPass(spvtools::CreateBlockMergePass())
        .RegisterPass(spvtools::CreateCCPPass())
        .RegisterPass(spvtools::CreateSimplificationPass())
        .RegisterPass(spvtools::CreateAggressiveDCEPass())
        .RegisterPass(spvtools::CreateDeadBranchElimPass())
        .RegisterPass(spvtools::CreateBlockMergePass())
        .RegisterPass(spvtools::CreateAggressiveDCEPass());
    std::vector<std::uint32_t> out;
    spvtools::OptimizerOptions options;
    options.set_run_validator(false);  // glslang's output, validated by the tests' layer runs
    if (!optimizer.Run(spirv.data(), spirv.size(), &out, options) || out.empty() || out[0] != kSpirvMagic) {
        problem = "SPIRV-Tools could not specialize it" + (messages.empty() ? std::string() : ": " + messages);
        return std::nullopt;
    }
    return out;
}

std::string specializedSpirvFileName(const std::string& directory, std::span<const std::uint32_t> spirv,
                                     std::span<const std::uint32_t> values) {
    char name[40];
    std::snprintf(name, sizeof name, "spirv-%016llx.bin",
                  static_cast<unsigned long long>(fileIdentity(spirv, values).pipelineKey));
    return directory + "/" + name;
}

SpecializedSpirv specializedSpirv(std::span<const std::uint32_t> spirv, std::span<const std::uint32_t> values,
                                  const std::string& directory) {
    SpecializedSpirv result;
    const PipelineCacheIdentity identity = fileIdentity(spirv, values);
    const std::string path = directory.empty() ? std::string() : specializedSpirvFileName(directory, spirv, values);
    if (!path.empty()) {
        std::vector<std::uint8_t> file;
        std::string problem;
        if (readCacheFile(path, file, problem)) {
            PipelineCacheFileContents contents;
            if (problem.empty()) contents = decodePipelineCacheFile(file, identity);
            if (problem.empty()) problem = contents.problem;
            const std::vector<std::uint8_t>& data = contents.data;
            if (problem.empty() && (data.size() % 4 != 0 || data.size() < 20)) problem = "not whole SPIR-V words";
            if (problem.empty()) {
                result.words.resize(data.size() / 4);
                std::memcpy(result.words.data(), data.data(), data.size());
                if (result.words[0] == kSpirvMagic) {
                    result.specialized = result.fromFile = true;
                    return result;
                }
                problem = "not SPIR-V";
            }
            result.notes.push_back("specialized SPIR-V " + path + ": " + problem + "; ignored and rebuilt");
        }
    }
    std::string problem;
    std::optional<std::vector<std::uint32_t>> words = specializeSpirv(spirv, values, problem);
    if (!words) {
        result.words.assign(spirv.begin(), spirv.end());
        result.notes.push_back(problem + "; the driver specializes the module as built");
        return result;
    }
    result.words = std::move(*words);
    result.specialized = true;
    if (!path.empty()) {
        const std::vector<std::uint8_t> file = encodePipelineCacheFile(identity, bytesOf(result.words));
        if (const std::string why = replaceCacheFile(path, file); !why.empty()) {
            result.notes.push_back("specialized SPIR-V " + path + ": " + why + "; not kept");
        }
    }
    return result;
}

}  // namespace eclair
