// multi_device_renderer.h — one render on several Vulkan devices at once (--devices): the window
// split into row bands, one thread per device, each pulling the next band from a shared counter
// and rendering it as a window render (bit-identical to the same pixels of one render, so the
// image does not depend on which device took which band, as long as the devices compute alike).
#pragma once

#include <vector>

#include "scene/render_result.h"
#include "scene/scene.h"
#include "vulkan/gpu_render_options.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

// Rows per band: each band pays one render's setup (BVH, upload, pipelines) on its device.
inline constexpr int kDeviceBandRows = 64;

// Renders options.window (else the whole image) of `scene` on `contexts` (one thread each).
// options.progress is called after each band, from the thread that finished it, one call at a
// time. The first error of any device is rethrown here once every thread has stopped; the
// others stop taking bands. RenderResult::device names every device, rays and times are summed.
RenderResult renderOnDevices(const std::vector<VulkanContext*>& contexts, const Scene& scene,
                             const GpuRenderOptions& options);

}  // namespace eclair
