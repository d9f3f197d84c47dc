#include "app/render_command.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "app/output_encoding.h"
#include "app/progress_bar.h"
#include "app/render_layer_files.h"
#include "app/render_metadata.h"
#include "app/render_stats_json.h"
#include "app/resumable_render.h"
#include "app/render_summary.h"
#include "cpu/cpu_renderer.h"
#include "io/image_io.h"
#include "io/piece_file.h"
#include "io/text_file.h"
#include "io/scene_loader.h"
#include "scene/errors.h"
#include "scene/piece_position.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_layers.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/multi_device_renderer.h"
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
        } else if (o.devices.size() > 1) {
            for (const std::string& d : o.devices) {
                farm_.push_back(std::make_unique<VulkanContext>(ContextOptions{.device = d, .validation = o.validation}));
                device_.name += (device_.name.empty() ? "" : " + ") + farm_.back()->info().name;
            }
            const DeviceInfo& info = farm_.front()->info();
            device_.type = info.typeName();
            device_.apiVersion = info.apiVersionString();
            device_.driver = info.driver;
        } else {
            vulkan_.emplace(ContextOptions{.device = o.devices.empty() ? o.device : o.devices.front(), .validation = o.validation});
            const DeviceInfo& info = vulkan_->info();
            device_.name = info.name;
            device_.type = info.typeName();
            device_.apiVersion = info.apiVersionString();
            device_.driver = info.driver;
            device_.threads = info.workerThreads;
        }
    }

    const RenderDevice& device() const { return device_; }

    RenderResult render(const PixelWindow& window, const RenderProgressCallback& progress) {
        if (cpu_) return cpu_->render(window, progress, options_.layers);
        const GpuRenderOptions options{.tileSize = options_.tileSize, .window = window, .progress = progress};
        RenderResult result;
        std::vector<std::string> messages;
        if (!farm_.empty()) {
            std::vector<VulkanContext*> contexts;
            for (const auto& c : farm_) contexts.push_back(c.get());
            result = renderOnDevices(contexts, scene_, options);
            for (const auto& c : farm_) {
                for (std::string& m : c->takeValidationMessages()) messages.push_back(std::move(m));
            }
        } else {
            result = GpuRenderer(*vulkan_).render(scene_, options);
            result.layers = renderGpuLayers(*vulkan_, scene_, {.tileSize = options_.tileSize, .window = window},
                                            options_.layers);
            messages = vulkan_->takeValidationMessages();
        }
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
    std::vector<std::unique_ptr<VulkanContext>> farm_;  // --devices with more than one entry
};

// The pixels asked for: --crop, --tile K/N, else the whole image.
PixelWindow windowFor(const RenderOptions& o, const Scene& scene) {
    if (!o.crop.empty()) return parseCropWindow(o.crop, scene.width, scene.height);
    if (o.pieceCount != 0) return tilePieceWindow(o.pieceIndex, o.pieceCount, scene.width, scene.height);
    return wholeImage(scene.width, scene.height);
}

// What changes a render's pixels besides the scene file: the backend and the sampling settings.
std::string settingsOf(const Scene& scene, Backend backend) {
    const RenderSettings& r = scene.render;
    const Antialiasing& aa = r.aa;
    std::string s = std::string("backend=") + (backend == Backend::Cpu ? "cpu" : "vulkan") +
                    " size=" + std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                    " max_depth=" + std::to_string(r.maxDepth) + " shadows=" + (r.shadows ? "on" : "off") +
                    " aa=" + aaModeName(aa.mode);
    if (aa.mode == AaMode::Uniform) s += " spp=" + std::to_string(aa.spp);
    if (aa.mode == AaMode::Adaptive) {
        char threshold[32];
        std::snprintf(threshold, sizeof threshold, "%.17g", aa.threshold);  // exact: any bit changes the pixels
        s += std::string(" threshold=") + threshold + " base_spp=" + std::to_string(aa.baseSpp) +
             " max_spp=" + std::to_string(aa.maxSpp) + " sweep_ups=" + std::to_string(aa.sweepUps);
    }
    if (aa.mode != AaMode::None) s += " seed=" + std::to_string(aa.seed);
    return s;
}

// --resume: the folder, and what its manifest must match.
ResumableRender resumableRenderOf(const RenderOptions& o, const Scene& scene, const std::string& device) {
    ResumableRender job{.dir = o.resumeDir, .identity = {}, .width = scene.width, .height = scene.height, .device = device};
    job.identity.set(kPieceSceneKey, o.scenePath);
    job.identity.set(kPieceSceneHashKey, fnv1aHex(readTextFile(o.scenePath, "scene file")));
    job.identity.set(kPieceSettingsKey, settingsOf(scene, o.backend));
    if (const char* stop = std::getenv("ECLAIR_TEST_RESUME_STOP_AFTER")) job.stopAfterBands = std::atoi(stop);
    return job;
}

// A piece's metadata: where it lies, which scene and settings made it (eclair merge checks them).
ImageMetadata pieceMetadataOf(const RenderOptions& o, const Scene& scene, const RenderResult& result) {
    ImageMetadata m;
    m.set(kPieceSceneKey, o.scenePath);
    m.set(kPieceSceneHashKey, fnv1aHex(readTextFile(o.scenePath, "scene file")));
    m.set(kPieceSettingsKey, settingsOf(scene, o.backend));
    m.set("eclair.device", result.device);
    setPiecePosition(m, {scene.width, scene.height, result.window});
    return m;
}

bool isPiece(const RenderOptions& o) { return !o.crop.empty() || o.pieceCount != 0; }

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
    const PixelWindow window = windowFor(o, scene);  // checked against the image before any work
    int loadedBands = 0;
    Renderer renderer(o, scene);
    if (!o.quiet) printHeader(summary, o, scene, renderer.device());
    std::optional<ProgressBar> bar;
    if (!o.quiet) bar.emplace(ProgressBar::forStderr());
    const RenderProgressCallback progress = bar ? bar->callback() : RenderProgressCallback{};
    RenderResult result;
    if (o.resumeDir.empty()) {
        result = renderer.render(window, progress);
    } else {
        result = renderResumable(resumableRenderOf(o, scene, renderer.device().name),
                                 [&](const PixelWindow& band, const RenderProgressCallback& p) { return renderer.render(band, p); },
                                 progress, loadedBands);
    }
    if (bar) bar->finish();
    if (!o.quiet) {
        for (const std::string& note : result.notes) std::cerr << "eclair: note: " << note << "\n";
    }
    if (!o.quiet && loadedBands > 0) {
        std::fprintf(summary, "eclair: resumed from %s: %d band(s) loaded\n", o.resumeDir.c_str(), loadedBands);
    }

    const auto writeStart = Clock::now();
    const bool png = imageFormatFor(o.outputPath) == ImageFormat::Png;
    ImageMetadata metadata = renderMetadata(scene, result, renderer.device(), encoding, png);
    if (isPiece(o)) {
        for (const auto& [key, value] : pieceMetadataOf(o, scene, result).entries) metadata.set(key, value);
        writePiece(o.outputPath, result.image, metadata);
    } else {
        writeImageFile(o.outputPath, {.beauty = result.image, .layers = imageLayersOf(result.layers), .metadata = metadata},
                       encoding);
    }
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
