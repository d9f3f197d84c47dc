// adaptive_refinement.h — adaptive antialiasing on the device: the tiled base pass into the whole
// image's pixel samples, then detection, work-list building and refinement level by level, all
// recorded into one submit with no readback between levels (docs/antialiasing.md; with progress
// reports, one submit per level), then the image and the pixels refined at each level.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/render_progress.h"
#include "scene/render_result.h"
#include "scene/scene.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_frame.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

// The dispatches that bring a pixel from `from` samples towards `to`: windows [first, first +
// lanes) of consecutive sample indices, a lane each, from first = `from` on, each as wide as the
// largest power of 2 that divides first, up to maxLanes (from 2 with 8: [2, 4), [4, 8), [8, 16),
// [16, 24), ...). A pixel listed at a power-of-2 count (the base's 2, level 1's 8) so starts a
// window and fills its lanes, where windows aligned to maxLanes left its lanes below 2 idle.
struct LaneWindow {
    int first = 0, lanes = 1;
    bool operator==(const LaneWindow&) const = default;
};
std::vector<LaneWindow> laneWindows(int from, int to, int maxLanes);

// Fills result.image, result.adaptiveLevelPixels and, where the device has compute timestamps,
// result.adaptiveDetectSeconds and result.adaptiveLevelSeconds. `baseSamples` is FrameUniforms::samplesPerPixel.
void traceAdaptive(CommandRunner& runner, const VulkanContext& context, const GpuFrame& frame, const Antialiasing& aa,
                   std::uint32_t baseSamples, RenderResult& result, const RenderProgressCallback* progress = nullptr);

}  // namespace eclair
