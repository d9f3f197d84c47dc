#include "vulkan/gpu_renderer.h"

#include <chrono>
#include <ctime>
#include <optional>
#include <string>

#include "scene/camera_relative.h"
#include "scene/errors.h"
#include "scene/thin_features.h"
#include "vulkan/adaptive_refinement.h"
#include "vulkan/cache_file_io.h"
#include "vulkan/device_memory.h"
#include "vulkan/frame_footprint.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_frame.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/pipeline_cache_file.h"
#include "vulkan/kernel_specialization.h"
#include "vulkan/record_layout.h"
#include "vulkan/recorded_ray_tree.h"
#include "vulkan/tile_tracer.h"

namespace eclair {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

gpu::RayCounters readCounters(CommandRunner& runner, const GpuFrame& frame) {
    VkCommandBuffer cmd = runner.begin();
    readBack(cmd, frame.counters, frame.countersReadback);
    runner.submitAndWait();
    gpu::RayCounters counters{};
    frame.countersReadback.read(&counters, sizeof counters);
    return counters;
}

static_assert(gpu::kTraversalClassCount == 3 && gpu::kTraversalTestCount == 5, "RenderResult::traversal's shape");
static_assert(gpu::kTraversalClassCamera == unsigned(TraversalClass::Camera) &&
                  gpu::kTraversalClassShadow == unsigned(TraversalClass::Shadow) &&
                  gpu::kTraversalClassSecondary == unsigned(TraversalClass::Secondary),
              "TraversalClass follows the shader's ray classes");

std::array<TraversalCounts, 3> traversalOf(const gpu::RayCounters& counters) {
    std::array<TraversalCounts, 3> out{};
    for (std::uint32_t c = 0; c < gpu::kTraversalClassCount; ++c) {
        const gpu::uint* t = counters.tests + c * gpu::kTraversalTestCount;
        out[c] = TraversalCounts{.nodes = t[gpu::kTraversalTestNode],
                                 .spheres = t[gpu::kTraversalTestSphere],
                                 .triangles = t[gpu::kTraversalTestTriangle],
                                 .cones = t[gpu::kTraversalTestCone],
                                 .planes = t[gpu::kTraversalTestPlane]};
    }
    return out;
}

// Throws UnsupportedError when some invocations came near the device's loop limit or reached it
// (checked only with kSpecLoopGuard): past it the device cuts loops short and the image would be wrong.
void checkLoopLimit(std::uint32_t subgroups, const std::string& device) {
    if (subgroups == 0) return;
    throw UnsupportedError(std::to_string(subgroups) + " subgroup(s) of shader invocations came near or reached " +
                           device + "'s limit of 65,535 loop iterations, past which it cuts loops short: "
                           "the image would be wrong. Use --backend cpu, fewer area-light samples, or a smaller "
                           "max_depth");
}

}  // namespace

RenderResult GpuRenderer::render(const Scene& scene, const GpuRenderOptions& options) {
    const DeviceInfo& device = context_.info();
    Attempt attempt = trace(scene, options);
    const gpu::uint walks = gpu::kCoherenceShadowLeafBatches | gpu::kCoherenceClosestLeafBatches |
                            gpu::kCoherenceSpeculativeLeaves | gpu::kCoherenceClosestLeavesQueued |
                            gpu::kCoherenceShadowLeavesQueued;
    const gpu::uint chosen = defaultCoherence(device);
    if (attempt.loopLimitSubgroups != 0 && !options.coherence && (chosen & walks) != 0) {
        // Each batch or queued leaf adds an iteration of the walk's outer loop: where the counts
        // come near the limit, the former walk may stay under it.
        GpuRenderOptions former = options;
        former.coherence = chosen & ~walks;
        attempt = trace(scene, former);
        attempt.result.notes.push_back("the BVH walk's queued leaves came near " + device.name +
                                       "'s loop limit; traced again with the former BVH walk");
    }
    checkLoopLimit(attempt.loopLimitSubgroups, device.name);
    return std::move(attempt.result);
}

GpuRenderer::Attempt GpuRenderer::trace(const Scene& scene, const GpuRenderOptions& options) {
    const DeviceInfo& device = context_.info();
    const DeviceMemory memory = deviceMemoryOf(context_, options);
    FramePlan plan = planFrame(scene, options, device, memory.limits.bindingRange);
    const std::string size = sceneSizeOf(scene);
    // From the counts alone, before the BVH is built: refuse what the device cannot hold.
    const bool surfaceIds = plan.probe || plan.recordTree;  // the probes and the recorded tree name surfaces
    checkFootprint(frameFootprint(recordArraysOf(scene, surfaceIds), plan, memory.limits), memory, size);
    const auto setupStart = Clock::now();
    if (plan.adaptive && scene.render.aa.thinFeatures) {
        plan.thinPixels = thinFeaturePixels(scene, plan.region, scene.render.aa.baseSpp);
    }
    PipelineSpecializations specializations = pipelineSpecializations(scene, options, device);
    const std::string cacheDirectory = options.pipelineCache ? pipelineCacheDirectory() : std::string();
    if (!cacheDirectory.empty()) cacheFolderLimit();  // a malformed limit is refused before any work
    const std::uint64_t maxTexels = context_.limits().maxTexelBufferElements;
    // The pipelines depend on the record layout and on whether records are texels, not on the
    // records: where the scene's counts settle both (the longest arrays packing can make are not
    // chunked), they compile while the BVH is built (frame_pipelines.h).
    std::optional<FramePipelines> pipelines;
    const std::vector<RecordArray> atMost = recordArraysAtMost(scene, surfaceIds, options.maxConePieces);
    if (!layoutRecords(atMost, memory.limits).chunked) {
        setRecordTexels(specializations, recordTexelsFor(options, device, false, largestRecordTexels(atMost), maxTexels));
        pipelines.emplace(context_, specializations, cacheDirectory, plan, false);
    }
    const GpuSceneData data = packScene(scene, (options.naive & gpu::kNaiveWorldCoordinates) == 0, options.maxConePieces, options.bvh);
    const FrameFootprint footprint = frameFootprint(recordArraysOf(data, surfaceIds), plan, memory.limits);
    checkFootprint(footprint, memory, size);  // exact, now that the BVH's nodes are known
    const bool texels = recordTexelsFor(options, device, footprint.layout.chunked, largestRecordTexels(data), maxTexels);
    if (!pipelines || pipelines->chunked() != footprint.layout.chunked || pipelines->recordTexels() != texels) {
        pipelines.reset();  // (the bound was not tight enough: made again for the packed records)
        setRecordTexels(specializations, texels);
        pipelines.emplace(context_, specializations, cacheDirectory, plan, footprint.layout.chunked);
    }
    CommandRunner runner(context_);
    const GpuFrame frame(context_, runner, data, plan, footprint.layout, std::move(*pipelines));
    clearOutputs(runner, frame);
    warmUpPipelines(runner, frame);

    RenderResult result;
    result.device = device.name;
    result.bvh = data.bvhStats;
    for (const auto& p : frame.pipelines) {
        result.notes.insert(result.notes.end(), p->notes().begin(), p->notes().end());
        result.warmPipelines += p->warmCache() ? 1 : 0;
    }
    result.window = plan.window;
    result.image = Image(plan.window.width(), plan.window.height());
    result.setupSeconds = secondsSince(setupStart);
    const auto renderStart = Clock::now();
    const std::clock_t cpuStart = std::clock();
    if (plan.probe) {
        traceProbeTiles(runner, frame, result.probes);
    } else if (plan.adaptive) {
        traceAdaptive(runner, context_, frame, scene.render.aa, data.frame.samplesPerPixel, result, &options.progress);
    } else {
        traceRadianceTiles(runner, frame, data.frame.samplesPerPixel, result.image, &options.progress);
    }
    if (plan.recordTree) {
        const Vec3 origin = (options.naive & gpu::kNaiveWorldCoordinates) == 0 ? cameraRelativeOrigin(scene) : Vec3(0.0);
        result.rayTree = recordedRayTree(readRecordedTree(runner, frame), scene, origin);
    }
    const gpu::RayCounters counters = readCounters(runner, frame);
    result.rays = RayCounts{counters.camera, counters.shadow, counters.reflected, counters.refracted};
    result.bvhNodeVisits = counters.nodes;
    result.spawnsWithin8Ulps = counters.spawnsWithin8Ulps;
    result.spawnsWithin64Ulps = counters.spawnsWithin64Ulps;
    result.traversal = traversalOf(counters);
    result.occluderCacheHits = counters.occluderCacheHits;
    result.renderSeconds = secondsSince(renderStart);
    result.renderCpuSeconds = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    return {std::move(result), counters.loopLimit};
}

}  // namespace eclair
