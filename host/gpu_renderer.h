// gpu_renderer.h — the Vulkan backend: uploads the scene, specialises the Whitted kernel on the
// scene's feature set, dispatches it tile by tile (one short submit each, for desktop watchdogs)
// and reads the radiance back.
#pragma once

#include <cstdint>

#include "render_result.h"
#include "scene.h"
#include "vulkan_context.h"

namespace eclair {

struct GpuRenderOptions {
    std::uint32_t tileSize = 256;  // pixels per tile side; one submit per tile
    bool specialise = true;        // false: compile every feature in (to measure what that costs)
};

class GpuRenderer {
public:
    explicit GpuRenderer(VulkanContext& context) : context_(context) {}

    RenderResult render(const Scene& scene, const GpuRenderOptions& options = {});

private:
    VulkanContext& context_;
};

}  // namespace eclair
