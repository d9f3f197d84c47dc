// adaptive_refinement.h — adaptive antialiasing on the device: the tiled base pass into the whole
// image's pixel samples, then detection, work-list building and refinement level by level, all
// recorded into one submit with no readback between levels (docs/antialiasing.md; with progress
// reports, one submit per level), then the image and the pixels refined at each level.
#pragma once

#include <cstdint>

#include "scene/render_progress.h"
#include "scene/render_result.h"
#include "scene/scene.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_frame.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

// Fills result.image, result.adaptiveLevelPixels and, where the device has compute timestamps,
// result.adaptiveDetectSeconds and result.adaptiveLevelSeconds. `baseSamples` is FrameUniforms::samplesPerPixel.
void traceAdaptive(CommandRunner& runner, const VulkanContext& context, const GpuFrame& frame, const Antialiasing& aa,
                   std::uint32_t baseSamples, RenderResult& result, const RenderProgressCallback* progress = nullptr);

}  // namespace eclair
