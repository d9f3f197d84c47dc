#include "vulkan/frame_pipelines.h"

#include <algorithm>
#include <span>

#include "scene/errors.h"
#include "shader_sources.h"

namespace eclair {

struct FramePipelines::State {
    struct Request {
        PipelineRole role;
        std::span<const std::uint32_t> spirv;
        SpecializationValues specialization;
    };
    bool chunked = false;
    bool recordTexels = false;
    gpu::uint sampleLanes = 1;
    bool frozen = true;
    std::string cacheDirectory;
    std::vector<VkDescriptorType> bindings;
    std::vector<Request> requests;  // filled before any thread starts, then read only
    // Last, so that they are destroyed (each waiting for its thread) before what the threads read.
    std::vector<std::future<std::unique_ptr<ComputePipeline>>> created;
};

FramePipelines::FramePipelines(const VulkanContext& context, const PipelineSpecializations& values,
                               const std::string& cacheDirectory, const FramePlan& plan, bool chunked)
    : state_(std::make_unique<State>()) {
    State& s = *state_;
    s.chunked = chunked;
    s.recordTexels = values.tracer[gpu::kSpecRecordTexels] != 0;
    s.sampleLanes = std::max<gpu::uint>(1u, values.refiner[gpu::kSpecSampleLanes]);
    s.frozen = values.frozen;
    s.cacheDirectory = cacheDirectory;
    s.bindings = kernelBindings(!chunked);
    const std::span<const std::uint32_t> whitted = chunked ? whittedChunkedShaderSpirv() : whittedShaderSpirv();
    // Only the pipelines some tile needs (each costs the driver a compile).
    const std::vector<PixelWindow> tiles = tilesOf(plan);
    const auto split = [&](const PixelWindow& t) { return splitsTile(plan, t); };
    if (!std::all_of(tiles.begin(), tiles.end(), split)) s.requests.push_back({PipelineRole::Tracer, whitted, values.tracer});
    if (std::any_of(tiles.begin(), tiles.end(), split)) {
        s.requests.push_back({PipelineRole::CameraTracer, whitted, values.cameraHits});
        s.requests.push_back({PipelineRole::HitShader, whitted, values.shadeHits});
        s.requests.push_back({PipelineRole::HitArguments, cameraHitArgsShaderSpirv(), values.lists});
    }
    if (plan.adaptive) {
        s.requests.push_back({PipelineRole::Refiner, whitted, values.refiner});
        s.requests.push_back({PipelineRole::Detector, adaptiveDetectShaderSpirv(), detectionSpecialization(values.lists, gpu::kDetectBase)});
        s.requests.push_back({PipelineRole::Propagator, adaptiveDetectShaderSpirv(), detectionSpecialization(values.lists, gpu::kDetectPropagate)});
        s.requests.push_back({PipelineRole::Arguments, adaptiveArgsShaderSpirv(), values.lists});
    }
    for (const State::Request& r : s.requests) {
        s.created.push_back(std::async(std::launch::async, [&context, &s, &r] {
            return std::make_unique<ComputePipeline>(
                context, ComputePipelineDesc{.spirv = r.spirv,
                                             .bindings = s.bindings,
                                             .pushConstantBytes = sizeof(gpu::TilePush),
                                             .specialization = r.specialization,
                                             .pipelineCacheDirectory = s.cacheDirectory,
                                             .freezeSpecialization = s.frozen});
        }));
    }
}

FramePipelines::~FramePipelines() = default;
FramePipelines::FramePipelines(FramePipelines&&) noexcept = default;
FramePipelines& FramePipelines::operator=(FramePipelines&&) noexcept = default;

bool FramePipelines::chunked() const { return state_->chunked; }
bool FramePipelines::recordTexels() const { return state_->recordTexels; }
gpu::uint FramePipelines::sampleLanes() const { return state_->sampleLanes; }

std::vector<std::pair<PipelineRole, std::unique_ptr<ComputePipeline>>> FramePipelines::take() {
    State& s = *state_;
    ensure(s.created.size() == s.requests.size(), "a frame's pipelines are taken once");
    for (auto& c : s.created) c.wait();  // every thread done before any result or error is taken
    std::vector<std::pair<PipelineRole, std::unique_ptr<ComputePipeline>>> out;
    for (std::size_t i = 0; i < s.requests.size(); ++i) out.emplace_back(s.requests[i].role, s.created[i].get());
    s.created.clear();
    return out;
}

}  // namespace eclair
