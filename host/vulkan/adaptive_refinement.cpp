#include "vulkan/adaptive_refinement.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

#include "scene/antialiasing.h"
#include "scene/errors.h"
#include "vulkan/kernel_dispatch.h"
#include "vulkan/tile_tracer.h"
#include "vulkan/vulkan_check.h"
#include "vulkan/vulkan_handles.h"

namespace eclair {
namespace {

// A stepped pixel's cap (twice its samples, render_limits.h) fits PixelSamples::flags.
static_assert((std::uint64_t(2 * kMaxAdaptiveSpp) << gpu::kPixelStepShift) <= 0xFFFFFFFFu &&
                  (gpu::kPixelFlagBits >> gpu::kPixelStepShift) == 0u,
              "the step cap fits above PixelSamples' flag bits");

// Timestamps bracketing each detection + list-building step (the refinement's overhead) and each
// level's refinement: query 2 i at the start of detection i (0: after the base pass), 2 i + 1 at
// its end, where level i + 1's refinement starts, which ends at query 2 i + 2. Records nothing
// where the device cannot time compute.
class RefinementTimer {
public:
    RefinementTimer(const VulkanContext& context, int levels)
        : context_(context),
          timed_(context.limits().timestampComputeAndGraphics && context.limits().timestampPeriod > 0.0f),
          queries_(2u * std::uint32_t(levels) + 1u) {
        if (!timed_) return;
        VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                   .queryType = VK_QUERY_TYPE_TIMESTAMP,
                                   .queryCount = queries_};
        pool_ = VK_CREATE(QueryPoolHandle, vkCreateQueryPool, context.device(), info);
    }

    bool timed() const { return timed_; }

    void reset(VkCommandBuffer cmd) const {
        if (timed_) vkCmdResetQueryPool(cmd, pool_.get(), 0, queries_);
    }

    void stamp(VkCommandBuffer cmd, std::uint32_t query) const {
        if (timed_) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_.get(), query);
    }

    // Once the submits that recorded them are done: the detection steps' total into
    // adaptiveDetectSeconds, each level's refinement into adaptiveLevelSeconds.
    void read(RenderResult& result) const {
        std::vector<std::uint64_t> ticks(queries_);
        VK_CHECK(vkGetQueryPoolResults(context_.device(), pool_.get(), 0, queries_, ticks.size() * sizeof(std::uint64_t),
                                       ticks.data(), sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        const double toSeconds = double(context_.limits().timestampPeriod) * 1e-9;
        double detection = 0.0;
        for (std::uint32_t q = 0; q + 1 < queries_; q += 2) {
            detection += double(ticks[q + 1] - ticks[q]);
            result.adaptiveLevelSeconds.push_back(double(ticks[q + 2] - ticks[q + 1]) * toSeconds);
        }
        result.adaptiveDetectSeconds = detection * toSeconds;
    }

private:
    const VulkanContext& context_;
    bool timed_;
    std::uint32_t queries_;
    QueryPoolHandle pool_;
};

// Detection after the base pass, then per level k: the indirect arguments over the list the
// previous detection built, one refinement dispatch per sample index up to the level's target,
// and (but for the last level) detection over the refined pixels building the next list, then
// levelDone(k) (which may submit `cmd` and begin another).
void recordRefinement(VkCommandBuffer& cmd, const GpuFrame& f, const Antialiasing& aa, int levels,
                      const RefinementTimer& timer, const std::function<void(int)>& levelDone) {
    timer.reset(cmd);
    timer.stamp(cmd, 0);
    for (const GpuBuffer* b : {&f.pixelSamples, &f.pixelLevels, &f.workLists, &f.adaptive}) computeBarrier(cmd, b->handle());
    // Detection sees the region only: pixels outside it count as outside the image.
    const PixelWindow& r = f.plan.region;
    const gpu::uvec2 origin{gpu::uint(r.x0), gpu::uint(r.y0)}, extent{gpu::uint(r.width()), gpu::uint(r.height())};
    // One workgroup per block of the image grid (dense blocks), the blocks covering the region.
    static_assert(gpu::kDenseBlock == int(gpu::kWorkgroupSize), "a detection workgroup is one dense block");
    const gpu::uint denseSpp = gpu::uint(adaptiveDenseSpp(aa)), block = gpu::uint(gpu::kDenseBlock);
    const gpu::uvec2 blocksFrom = (origin / block) * block;
    dispatch(cmd, *f.detector,
             gpu::TilePush{.origin = origin, .extent = extent, .level = 0, .denseSpp = denseSpp},
             groupsFor(origin.x + extent.x - blocksFrom.x), groupsFor(origin.y + extent.y - blocksFrom.y));
    for (int k = 1; k <= levels; ++k) {
        const gpu::uint built = gpu::uint((k - 1) % 2);  // detection after level k-1 built it
        // Barrier to ensure the list and its count are written before the arguments are made,
        // and the pixels' dense flags (detection sets them) before the refinement reads them.
        computeBarrier(cmd, f.workLists.handle());
        computeBarrier(cmd, f.adaptive.handle());
        computeBarrier(cmd, f.pixelLevels.handle());
        computeBarrier(cmd, f.pixelSamples.handle());
        dispatch(cmd, *f.arguments, gpu::TilePush{.origin = origin, .extent = extent, .listIn = built, .level = gpu::uint(k)}, 1, 1);
        // Barrier to ensure the indirect arguments are written before the dispatches read them.
        bufferBarrier(cmd, f.adaptive.handle(), VK_ACCESS_SHADER_WRITE_BIT,
                      VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                      VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
        timer.stamp(cmd, 2u * std::uint32_t(k - 1) + 1u);
        // Dispatches over the list's pixels, dense blocks' among them (to denseSpp at most): a
        // listed pixel traces index s when it has s samples.
        const int target = adaptiveTarget(aa, k);
        gpu::TilePush refine{.origin = origin, .extent = extent, .listIn = built, .level = gpu::uint(k), .denseSpp = denseSpp,
                             .levelTarget = gpu::uint(target)};
        // Each dispatch traces sample indices [s, s + lanes) of the pixels due for them, a lane
        // each (laneWindows): a pixel's lanes idle only where it already has those samples or the
        // level wants no more.
        const int lanes = int(f.sampleLanes);
        for (const LaneWindow& w : laneWindows(aa.baseSpp, target, lanes)) {
            // Barrier to ensure the previous samples' sums are written before these add.
            if (w.first != aa.baseSpp) computeBarrier(cmd, f.pixelSamples.handle());
            refine.sampleIndex = gpu::uint(w.first);
            refine.sampleLanes = gpu::uint(w.lanes);
            dispatchIndirect(cmd, *f.refiner, refine, f.adaptive.handle(), ListDispatch::SampleLanes);
        }
        timer.stamp(cmd, 2u * std::uint32_t(k));
        if (k == levels) break;
        // Barrier to ensure the refined samples are written before detection reads them.
        computeBarrier(cmd, f.pixelSamples.handle());
        gpu::TilePush detect = refine;
        detect.nextTarget = gpu::uint(adaptiveTarget(aa, k + 1));
        dispatchIndirect(cmd, *f.propagator, detect, f.adaptive.handle(), ListDispatch::Items);
        levelDone(k);
    }
}

// Each pixel of the plan's window the mean of its samples, from the read-back pixel samples.
void readImage(const GpuFrame& f, Image& image) {
    const std::uint32_t width = f.plan.width, height = f.plan.height;
    const PixelWindow& w = f.plan.window;
    std::vector<gpu::PixelSamples> samples(std::size_t(width) * height);
    f.pixelsReadback.read(samples.data(), samples.size() * sizeof(gpu::PixelSamples));
    for (int y = w.y0; y < w.y1; ++y) {
        for (int x = w.x0; x < w.x1; ++x) {
            const gpu::PixelSamples& p = samples[std::size_t(y) * width + std::size_t(x)];
            image.at(x - w.x0, y - w.y0) = p.sum / float(std::max(p.count, 1u));
        }
    }
}

}  // namespace

std::vector<LaneWindow> laneWindows(int from, int to, int maxLanes) {
    std::vector<LaneWindow> windows;
    for (int s = from; s < to;) {
        const int lanes = s == 0 ? maxLanes : std::min(maxLanes, s & -s);
        windows.push_back({s, lanes});
        s += lanes;
    }
    return windows;
}

void traceAdaptive(CommandRunner& runner, const VulkanContext& context, const GpuFrame& frame, const Antialiasing& aa,
                   std::uint32_t baseSamples, RenderResult& result, const RenderProgressCallback* progress) {
    const int levels = adaptiveLevels(aa);
    ensure(levels <= kMaxAdaptiveLevels, "adaptive levels fit AdaptiveControl::levelPixels");
    traceTiles(runner, frame,
               {.samples = baseSamples, .output = TileOutput::PixelSamples, .progress = progress, .passes = levels + 1});
    const RefinementTimer timer(context, levels);
    VkCommandBuffer cmd = runner.begin();
    // Without progress reports every level goes into one submit; with them, each into its own.
    recordRefinement(cmd, frame, aa, levels, timer, [&](int k) {
        if (!progress || !*progress) return;
        recordProgressCounters(cmd, frame, progress);
        runner.submitAndWait();
        reportProgress(frame, progress, k, levels + 1, 1.0);
        cmd = runner.begin();
    });
    readBack(cmd, frame.pixelSamples, frame.pixelsReadback);
    readBack(cmd, frame.adaptive, frame.adaptiveReadback);
    recordProgressCounters(cmd, frame, progress);
    runner.submitAndWait();
    reportProgress(frame, progress, levels, levels + 1, 1.0);

    readImage(frame, result.image);
    gpu::AdaptiveControl control{};
    frame.adaptiveReadback.read(&control, sizeof control);
    for (int k = 0; k < levels; ++k) result.adaptiveLevelPixels.push_back(control.levelPixels[k]);
    result.adaptiveDenseBlocks = control.denseBlocks;
    for (const PixelSpan& s : frame.plan.thinPixels) result.adaptiveThinFeaturePixels += std::uint64_t(s.x1 - s.x0);
    if (timer.timed()) timer.read(result);
}

}  // namespace eclair
