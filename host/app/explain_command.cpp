#include "app/explain_command.h"

#include <iostream>

#include <nlohmann/json.hpp>

#include "app/ray_tree_text.h"
#include "cpu/cpu_renderer.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "scene/antialiasing.h"
#include "scene/errors.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/vulkan_context.h"

namespace eclair {
namespace {

// How many sample positions a pixel can have under the scene's antialiasing (0: only its centre).
int samplesPerPixel(const Antialiasing& aa) {
    switch (aa.mode) {
    case AaMode::None: return 0;
    case AaMode::Uniform: return aa.spp;
    case AaMode::Adaptive: return aa.maxSpp;
    }
    return 0;
}

// The GPU's side of an explained sample: its device and recorded tree, or why there is none.
struct GpuTree {
    std::string device;
    std::optional<RayNode> tree;
    std::string unavailable;
};

}  // namespace

RayNode recordGpuRayTree(VulkanContext& context, const Scene& scene, const ExplainOptions& o) {
    Scene traced = scene;
    const int sample = o.sample.value_or(-1);
    if (sample < 0) {
        traced.render.aa.mode = AaMode::None;  // the pixel centre, as the CPU explains it
    } else if (traced.render.aa.mode == AaMode::Adaptive) {
        // Sample K at the position adaptive sampling gives it, traced whether or not the pixel is refined.
        traced.render.aa.spp = traced.render.aa.maxSpp;
        traced.render.aa.mode = AaMode::Uniform;
    }
    GpuRenderOptions options{.window = PixelWindow{o.x, o.y, o.x + 1, o.y + 1}};
    options.recordTree = GpuRenderOptions::TreeSample{.x = o.x, .y = o.y, .sample = sample};
    RenderResult result = GpuRenderer(context).render(traced, options);
    return std::move(*result.rayTree);
}

ExplainedSample explainPixel(const Scene& scene, const ExplainOptions& o) {
    if (o.x < 0 || o.y < 0 || o.x >= scene.width || o.y >= scene.height) {
        throw SceneError("--pixel: (" + std::to_string(o.x) + ", " + std::to_string(o.y) + ") is outside the " +
                         std::to_string(scene.width) + "x" + std::to_string(scene.height) + " image of " +
                         scene.sourcePath);
    }
    const int samples = samplesPerPixel(scene.render.aa);
    if (o.sample && samples == 0) {
        throw SceneError("--sample: " + scene.sourcePath +
                         " traces one ray through each pixel centre (render.aa.mode none); add --aa uniform or adaptive");
    }
    if (o.sample && (*o.sample < 0 || *o.sample >= samples)) {
        throw SceneError("--sample: must be in [0, " + std::to_string(samples - 1) + "] for " + scene.sourcePath +
                         "'s antialiasing (got " + std::to_string(*o.sample) + ")");
    }
    const CpuRenderer reference(scene, 1);
    return reference.explainSample(o.x, o.y, o.sample.value_or(-1));
}

int runExplain(const ExplainOptions& o) {
    Scene scene = loadScene(o.scenePath);
    applyOverrides(scene, o.overrides);
    const ExplainedSample sample = explainPixel(scene, o);
    GpuTree gpu;
    if (o.backend != Backend::Cpu) {
        try {
            VulkanContext context(ContextOptions{});
            gpu.device = context.info().name;
            gpu.tree = recordGpuRayTree(context, scene, o);
        } catch (const UnsupportedError& e) {
            if (o.backend == Backend::Vulkan) throw;
            gpu.unavailable = e.what();
        } catch (const DeviceError& e) {
            if (o.backend == Backend::Vulkan) throw;
            gpu.unavailable = e.what();
        }
    }
    const std::optional<RayTreeComparison> comparison =
        gpu.tree ? std::optional(compareRayTrees(sample.root, *gpu.tree)) : std::nullopt;
    if (!o.svgPath.empty()) {
        const std::string svg = rayTreeSvg(sample);
        writeFileAtomically(o.svgPath, std::vector<std::uint8_t>(svg.begin(), svg.end()));
    }
    if (o.json) {
        nlohmann::json j = rayTreeJson(sample);
        if (comparison) j["gpu"] = rayTreeComparisonJson(*comparison, gpu.device);
        else if (!gpu.unavailable.empty()) j["gpu_unavailable"] = gpu.unavailable;
        std::cout << j.dump(2) << "\n";
    } else {
        std::cout << "eclair explain: " << o.scenePath << ", CPU reference (double)\n";
        if (!o.sample && scene.render.aa.mode != AaMode::None) {
            std::cout << "note: the scene antialiases (render.aa.mode " << aaModeName(scene.render.aa.mode)
                      << "): its pixel averages several samples; this is the ray through the centre, --sample K shows "
                         "sample K\n";
        }
        std::cout << rayTreeText(sample);
        if (comparison) std::cout << rayTreeComparisonText(*comparison, gpu.device);
        else if (!gpu.unavailable.empty()) std::cout << "\nno GPU values: " << gpu.unavailable << "\n";
    }
    return 0;
}

}  // namespace eclair
