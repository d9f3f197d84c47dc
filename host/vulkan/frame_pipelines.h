// frame_pipelines.h — the pipelines one frame needs, created on threads of their own.
//
// Which pipelines a frame needs and how they are specialised follow from its plan (which tiles
// split, adaptive or not), the scene's specializations and the record layout (the chunked kernel,
// texel records), not from the records themselves, so they can compile while the BVH is built:
// on lavapipe a warm start still runs the driver's NIR passes over each kernel (its
// VkPipelineCache keeps no code), tens of milliseconds apiece. vkCreateComputePipelines may be
// called from several threads (Vulkan's threading rules; each ComputePipeline has its own
// VkPipelineCache and cache files).
#pragma once

#include <future>
#include <memory>
#include <string>
#include <vector>

#include "vulkan/compute_pipeline.h"
#include "vulkan/frame_plan.h"
#include "vulkan/kernel_specialization.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

// What a frame's pipeline is for (GpuFrame's members of these names).
enum class PipelineRole { Tracer, CameraTracer, HitShader, HitArguments, Refiner, Detector, Propagator, Arguments };

class FramePipelines {
public:
    // Starts creating every pipeline `plan` needs, each on a thread of its own, with
    // `specializations` (whose kSpecRecordTexels says whether records are texels) for a record
    // layout that is `chunked` or not. Pipelines go through cache files in `cacheDirectory`
    // ("": none). `context` must outlive this object.
    FramePipelines(const VulkanContext& context, const PipelineSpecializations& specializations,
                   const std::string& cacheDirectory, const FramePlan& plan, bool chunked);
    ~FramePipelines();  // waits for every creation still running
    FramePipelines(FramePipelines&&) noexcept;
    FramePipelines& operator=(FramePipelines&&) noexcept;

    bool chunked() const;       // the layout they are made for
    bool recordTexels() const;  // whether they read records as texels
    gpu::uint sampleLanes() const;  // the refiner's kSpecSampleLanes (at least 1)

    // Waits for every creation, then hands over the pipelines in the order started, each with its
    // role; rethrows the first failure. Once only.
    std::vector<std::pair<PipelineRole, std::unique_ptr<ComputePipeline>>> take();

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace eclair
