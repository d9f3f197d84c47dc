#include "app/render_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "app/output_encoding.h"
#include "app/progress_bar.h"
#include "app/render_metadata.h"
#include "app/render_stats_json.h"
#include "app/render_summary.h"
#include "cpu/cpu_renderer.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "scene/errors.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/vulkan_context.h"

namespace eclair {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The command line's overrides for this scene: --scale applied to the size it would have.
SceneOverrides overridesFor(const RenderOptions& o, const Scene& scene) {
    SceneOverrides overrides = o.overrides;
    if (o.scale) {
        overrides.width = scaledSize(overrides.width.value_or(scene.width), *o.scale);
        overrides.height = scaledSize(overrides.height.value_or(scene.height), *o.scale);
    }
    return overrides;
}

// A render with its device, told before it starts (for the header) and reporting progress.
class Renderer {
public:
    Renderer(const RenderOptions& o, const Scene& scene) : options_(o), scene_(scene) {
        device_.backend = o.backend;
        if (o.backend == Backend::Cpu) {
            cpu_.emplace(scene, o.threads);
            device_.name = cpu_->deviceName();
            device_.type = "CPU reference";
            device_.threads = cpu_->threads();
        } else {
            vulkan_.emplace(ContextOptions{.device = o.device, .validation = o.validation});
            const DeviceInfo& info = vulkan_->info();
            device_.name = info.name;
            device_.type = info.typeName();
            device_.apiVersion = info.apiVersionString();
            device_.driver = info.driver;
        }
    }

    const RenderDevice& device() const { return device_; }

    RenderResult render(const RenderProgressCallback& progress) {
        if (cpu_) return cpu_->render(progress);
        RenderResult result =
            GpuRenderer(*vulkan_).render(scene_, {.tileSize = options_.tileSize, .progress = progress});
        auto messages = vulkan_->takeValidationMessages();
        if (!messages.empty()) {
            for (const auto& m : messages) std::cerr << m << "\n";
            throw UnsupportedError(std::to_string(messages.size()) + " Vulkan validation message(s); no image written");
        }
        return result;
    }

private:
    const RenderOptions& options_;
    const Scene& scene_;
    RenderDevice device_;
    std::optional<CpuRenderer> cpu_;
    std::optional<VulkanContext> vulkan_;
};

}  // namespace

int runRender(const RenderOptions& o) {
    const auto start = Clock::now();
    imageFormatFor(o.outputPath);  // reject an unsupported extension before any work
    Scene scene = loadScene(o.scenePath);
    const double loadSeconds = secondsSince(start);
    if (!o.quiet) {
        for (const std::string& note : scene.notes) std::cerr << "eclair: note: " << note << "\n";
    }
    applyOverrides(scene, overridesFor(o, scene));  // the command line's values, checked with the scene
    if (o.overrides.seed && scene.render.aa.mode == AaMode::None) {
        throw SceneError("--seed: " + scene.sourcePath +
                         " renders one ray through each pixel centre (render.aa.mode none), so it has no samples to "
                         "seed; add --aa uniform or --aa adaptive");
    }

    const ImageEncoding encoding = outputEncoding(o, scene);  // refuse a bad --bit-depth before rendering

    // The summary goes to stdout, unless the statistics do.
    std::FILE* summary = o.statsJsonPath == "-" ? stderr : stdout;
    Renderer renderer(o, scene);
    if (!o.quiet) printHeader(summary, o, scene, renderer.device());
    std::optional<ProgressBar> bar;
    if (!o.quiet) bar.emplace(ProgressBar::forStderr());
    RenderResult result = renderer.render(bar ? bar->callback() : RenderProgressCallback{});
    if (bar) bar->finish();

    const auto writeStart = Clock::now();
    const bool png = imageFormatFor(o.outputPath) == ImageFormat::Png;
    writeImageFile(o.outputPath, {.beauty = result.image, .metadata = renderMetadata(scene, result, renderer.device(), encoding, png)},
                   encoding);
    const RenderReport report{o, scene, result, renderer.device(),
                              {.load = loadSeconds,
                               .setup = result.setupSeconds,
                               .render = result.renderSeconds,
                               .write = secondsSince(writeStart),
                               .total = secondsSince(start)}};
    if (!o.quiet) printSummary(summary, report);
    if (o.stats) printStats(summary, result);
    if (!o.statsJsonPath.empty()) writeRenderStats(o.statsJsonPath, renderStatsJson(report));
    return 0;
}

}  // namespace eclair
