// tile_tracer.h — tracing the image tile after tile, one short submit per tile (for desktop
// watchdogs) holding one dispatch per sample index, and reading each tile's radiance or probes
// back into the image.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "gpu_types.h"
#include "scene/image.h"
#include "scene/render_progress.h"
#include "scene/render_result.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_frame.h"

namespace eclair {

// What a tile's dispatches write, and so what is copied back after each tile.
enum class TileOutput {
    Radiance,      // kPassImage: the tile's (sum, count) per pixel, read back
    Probes,        // GpuRenderOptions::probe: the tile's PixelProbes, read back
    PixelSamples,  // kPassAdaptiveBase: the whole image's pixel samples, left on the device
};

struct TileLoop {
    std::uint32_t samples = 1;  // dispatches per tile: sample indices 0 .. samples - 1
    TileOutput output = TileOutput::Radiance;
    // Reports after each tile as pass 0 of `passes` (the ray counters read back with the tile).
    const RenderProgressCallback* progress = nullptr;
    int passes = 1;
};

// Copies the ray counters back at the end of `cmd` when progress is reported, and reports the
// pass's progress once the submit is done.
void recordProgressCounters(VkCommandBuffer cmd, const GpuFrame& frame, const RenderProgressCallback* progress);
void reportProgress(const GpuFrame& frame, const RenderProgressCallback* progress, int pass, int passes, double passFraction);

// Traces every tile of frame.plan's region with frame.tracer, calling done(push) after each tile's submit.
void traceTiles(CommandRunner& runner, const GpuFrame& frame, const TileLoop& loop,
                const std::function<void(const gpu::TilePush&)>& done = {});

// Without antialiasing or with uniform antialiasing: each pixel of the plan's window (`image`, its
// size) the mean of its `samples`.
void traceRadianceTiles(CommandRunner& runner, const GpuFrame& frame, std::uint32_t samples, Image& image,
                        const RenderProgressCallback* progress = nullptr);

// GpuRenderOptions::probe: each pixel centre's PixelProbe, row-major.
void traceProbeTiles(CommandRunner& runner, const GpuFrame& frame, std::vector<PixelProbe>& probes);

}  // namespace eclair
