#include "vulkan/tile_tracer.h"

#include <algorithm>
#include <cstddef>

#include "vulkan/kernel_dispatch.h"

namespace eclair {
namespace {

// The buffer a tile's sample indices add into, and the output copied back after it (none for
// pixel samples) with the size of its records.
struct TileTarget {
    VkBuffer accumulated = VK_NULL_HANDLE;
    const GpuBuffer* output = nullptr;
    const GpuBuffer* readback = nullptr;
    VkDeviceSize recordBytes = 0;
};

TileTarget targetOf(const GpuFrame& f, TileOutput output) {
    switch (output) {
    case TileOutput::Radiance: return {f.radiance.handle(), &f.radiance, &f.radianceReadback, sizeof(gpu::vec4)};
    case TileOutput::Probes: return {f.probes.handle(), &f.probes, &f.probesReadback, sizeof(gpu::PixelProbe)};
    case TileOutput::PixelSamples: break;
    }
    return {f.pixelSamples.handle(), nullptr, nullptr, 0};
}

// Reads the tile's records from `readback` into `records` (a whole tile's room) and hands each
// one with its image position to store(x, y, record).
template <typename Record, typename Store>
void scatterTile(const GpuBuffer& readback, const gpu::TilePush& push, std::vector<Record>& records, Store&& store) {
    readback.read(records.data(), std::size_t(push.extent.x) * push.extent.y * sizeof(Record));
    for (std::uint32_t y = 0; y < push.extent.y; ++y) {
        for (std::uint32_t x = 0; x < push.extent.x; ++x) {
            store(push.origin.x + x, push.origin.y + y, records[std::size_t(y) * push.extent.x + x]);
        }
    }
}

// One sample index of a tile in the split image pass: the camera rays (misses stored, hits
// listed), the indirect dispatch's arguments from the list, and the rest of the listed pixels'
// ray trees.
void traceSplitSample(VkCommandBuffer cmd, const GpuFrame& f, const gpu::TilePush& push) {
    const VkBuffer hits = f.cameraHits.handle();
    dispatch(cmd, *f.cameraTracer, push, groupsFor(push.extent.x), groupsFor(push.extent.y));
    // Barriers to ensure the list and its count are complete before the arguments are made from
    // them, and the arguments before the indirect dispatch reads them.
    computeBarrier(cmd, hits);
    dispatch(cmd, *f.hitArguments, push, 1, 1);
    bufferBarrier(cmd, hits, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_SHADER_READ_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                  VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    // Barrier to ensure the camera pass's misses are written before the shading pass writes the
    // same tile (other pixels; ordered for the validation layer's hazard tracking).
    computeBarrier(cmd, f.radiance.handle());
    dispatchIndirectAt(cmd, *f.hitShader, push, hits, 0);
}

}  // namespace

void recordProgressCounters(VkCommandBuffer cmd, const GpuFrame& frame, const RenderProgressCallback* progress) {
    if (progress && *progress) readBack(cmd, frame.counters, frame.countersReadback);
}

void reportProgress(const GpuFrame& frame, const RenderProgressCallback* progress, int pass, int passes, double passFraction) {
    if (!progress || !*progress) return;
    gpu::RayCounters counters{};
    frame.countersReadback.read(&counters, sizeof counters);
    (*progress)(RenderProgress{.pass = pass,
                               .passes = passes,
                               .passFraction = passFraction,
                               .samples = counters.camera,
                               .rays = std::uint64_t(counters.camera) + counters.shadow + counters.reflected + counters.refracted});
}

void traceTiles(CommandRunner& runner, const GpuFrame& frame, const TileLoop& loop,
                const std::function<void(const gpu::TilePush&)>& done) {
    const TileTarget target = targetOf(frame, loop.output);
    const PixelWindow& region = frame.plan.region;
    std::uint64_t pixelsDone = 0;
    for (const PixelWindow& t : tilesOf(frame.plan)) {
        gpu::TilePush push{.origin = {std::uint32_t(t.x0), std::uint32_t(t.y0)},
                           .extent = {std::uint32_t(t.width()), std::uint32_t(t.height())}};
        push.groupRowStride = groupRowStrideFor(frame.plan, push.extent.y);
        VkCommandBuffer cmd = runner.begin();
        const bool split = loop.output == TileOutput::Radiance && splitsTile(frame.plan, t);
        for (std::uint32_t s = 0; s < loop.samples; ++s) {
            // Barrier to ensure the previous sample's sums are written before this one adds
            // (and, split, its hit list read before this sample's camera pass lists anew).
            if (s > 0) computeBarrier(cmd, target.accumulated);
            if (s > 0 && split) computeBarrier(cmd, frame.cameraHits.handle());
            push.sampleIndex = s;
            if (split) {
                traceSplitSample(cmd, frame, push);
            } else {
                dispatch(cmd, *frame.tracer, push, groupsFor(push.extent.x), groupsFor(push.extent.y));
            }
        }
        if (target.output) {
            readBack(cmd, *target.output, *target.readback,
                     VkDeviceSize(push.extent.x) * push.extent.y * target.recordBytes);
        }
        recordProgressCounters(cmd, frame, loop.progress);
        runner.submitAndWait();
        if (done) done(push);
        pixelsDone += std::uint64_t(push.extent.x) * push.extent.y;
        reportProgress(frame, loop.progress, 0, loop.passes,
                       double(pixelsDone) / (double(region.width()) * region.height()));
    }
}

void traceRadianceTiles(CommandRunner& runner, const GpuFrame& frame, std::uint32_t samples, Image& image,
                        const RenderProgressCallback* progress) {
    std::vector<gpu::vec4> tilePixels(std::size_t(frame.plan.tile) * frame.plan.tile);
    const PixelWindow& window = frame.plan.window;  // the region, without antialiasing's halo
    traceTiles(runner, frame, {.samples = samples, .output = TileOutput::Radiance, .progress = progress},
               [&](const gpu::TilePush& push) {
        scatterTile(frame.radianceReadback, push, tilePixels, [&](std::uint32_t x, std::uint32_t y, const gpu::vec4& p) {
            image.at(int(x) - window.x0, int(y) - window.y0) = glm::vec3(p) / p.w;  // (sum, count)
        });
    });
}

void traceProbeTiles(CommandRunner& runner, const GpuFrame& frame, std::vector<PixelProbe>& probes) {
    probes.resize(std::size_t(frame.plan.width) * frame.plan.height);
    std::vector<gpu::PixelProbe> tileProbes(std::size_t(frame.plan.tile) * frame.plan.tile);
    traceTiles(runner, frame, {.samples = 1, .output = TileOutput::Probes}, [&](const gpu::TilePush& push) {
        scatterTile(frame.probesReadback, push, tileProbes, [&](std::uint32_t x, std::uint32_t y, const gpu::PixelProbe& p) {
            probes[std::size_t(y) * frame.plan.width + x] = PixelProbe{p.direction, p.t, p.point, p.signature};
        });
    });
}

}  // namespace eclair
