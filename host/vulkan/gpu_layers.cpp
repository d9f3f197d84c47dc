#include "vulkan/gpu_layers.h"

#include "gpu_types.h"
#include "scene/errors.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {

std::vector<LayerValues> renderGpuLayers(VulkanContext& context, const Scene& scene, const GpuRenderOptions& options,
                                         const std::vector<RenderLayer>& layers) {
    static_assert(gpu::kLayerAlbedo == gpu::kLayerAmbient + gpu::uint(RenderLayer::Albedo));
    const PixelWindow window = options.window.value_or(wholeImage(scene.width, scene.height));
    const std::size_t pixels = std::size_t(window.width()) * std::size_t(window.height());
    std::vector<LayerValues> out;
    for (RenderLayer layer : layers) {
        LayerValues& values = out.emplace_back(LayerValues{layer, {}});
        if (layer == RenderLayer::Samples) {
            if (scene.render.aa.mode == AaMode::Adaptive) {
                throw UnsupportedError("--aov samples: the Vulkan backend keeps adaptive sample counts on the device; "
                                       "use --backend cpu");
            }
            values.values.assign(pixels, float(scene.render.aa.mode == AaMode::Uniform ? scene.render.aa.spp : 1));
            continue;
        }
        GpuRenderOptions o = options;
        o.layer = gpu::kLayerAmbient + gpu::uint(layer);
        o.progress = {};
        const Image image = GpuRenderer(context).render(scene, o).image;
        const bool grey = renderLayerChannels(layer) == 1;
        values.values.reserve(pixels * (grey ? 1 : 3));
        for (const glm::vec3& p : image.pixels) {
            values.values.push_back(p.x);
            if (grey) continue;
            values.values.push_back(p.y);
            values.values.push_back(p.z);
        }
    }
    return out;
}

}  // namespace eclair
