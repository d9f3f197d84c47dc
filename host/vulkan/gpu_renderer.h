// gpu_renderer.h — the Vulkan backend: uploads the scene, specialises the Whitted kernel on the
// scene's feature set, dispatches it tile by tile (one short submit each, for desktop watchdogs)
// and reads the radiance back.
#pragma once

#include <cstdint>

#include "scene/render_result.h"
#include "scene/scene.h"
#include "vulkan/gpu_render_options.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

class GpuRenderer {
public:
    explicit GpuRenderer(VulkanContext& context) : context_(context) {}

    // Throws UnsupportedError where some invocations came near lavapipe's loop limit or reached
    // it (the image would be wrong). With options.coherence unset and leaf batches chosen by default
    // (defaultCoherence), such a render is first traced again with the former BVH walk, which
    // runs one loop iteration fewer per batch, and says so in RenderResult::notes.
    RenderResult render(const Scene& scene, const GpuRenderOptions& options = {});

private:
    struct Attempt {
        RenderResult result;
        std::uint32_t loopLimitSubgroups = 0;  // RayCounters::loopLimit
    };
    Attempt trace(const Scene& scene, const GpuRenderOptions& options);

    VulkanContext& context_;
};

}  // namespace eclair
