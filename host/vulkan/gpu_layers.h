// gpu_layers.h — `render --aov` on Vulkan: each layer is a render of its own by the kernel
// specialised with kSpecLayer (gpu_types.h), so a render without layers runs the unchanged kernel.
#pragma once

#include <vector>

#include "scene/render_layers.h"
#include "scene/scene.h"
#include "vulkan/gpu_render_options.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

// The layers, in the order asked. `samples` is known on the host without adaptive antialiasing
// and refused with it (UnsupportedError: the per-pixel counts stay on the device).
std::vector<LayerValues> renderGpuLayers(VulkanContext& context, const Scene& scene, const GpuRenderOptions& options,
                                         const std::vector<RenderLayer>& layers);

}  // namespace eclair
