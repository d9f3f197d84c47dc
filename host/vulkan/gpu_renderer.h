// gpu_renderer.h — the Vulkan backend: uploads the scene, specialises the Whitted kernel on the
// scene's feature set, dispatches it tile by tile (one short submit each, for desktop watchdogs)
// and reads the radiance back.
#pragma once

#include "scene/render_result.h"
#include "scene/scene.h"
#include "vulkan/gpu_render_options.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

class GpuRenderer {
public:
    explicit GpuRenderer(VulkanContext& context) : context_(context) {}

    RenderResult render(const Scene& scene, const GpuRenderOptions& options = {});

private:
    VulkanContext& context_;
};

}  // namespace eclair
