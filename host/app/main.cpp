// main.cpp — eclair's entry point: parse the command line, load the scene, render it on the
// chosen backend, write the image atomically, print a summary. Errors map to exit codes:
// 1 bad input (scene, command line), 2 Vulkan failure, 3 unsupported request, 4 internal error.
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>

#include "app/cli_options.h"
#include "cpu/cpu_renderer.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "scene/antialiasing.h"
#include "scene/errors.h"
#include "scene/scene_features.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/vulkan_context.h"

namespace eclair {
namespace {

int listDevices() {
    auto devices = VulkanContext::listDevices();
    std::cout << "Vulkan devices (index for --device):\n";
    for (const DeviceInfo& d : devices) {
        std::cout << "  " << d.index << ": " << d.name << "\n"
                  << "     type " << d.typeName() << ", Vulkan " << d.apiVersionString()
                  << ", driver " << d.driver << "\n"
                  << "     uuid " << d.uuidString() << (d.compute ? "" : ", no compute queue") << "\n";
    }
    std::size_t chosen = chooseDevice(devices, "");
    std::cout << "Default device: " << chosen << " (" << devices[chosen].name << ")\n";
    return 0;
}

std::string describeAntialiasing(const Antialiasing& aa, const RenderResult& r) {
    char text[256];
    switch (aa.mode) {
    case AaMode::None: return "none (one ray through each pixel centre)";
    case AaMode::Uniform:
        std::snprintf(text, sizeof text, "uniform, %d samples per pixel", aa.spp);
        return text;
    case AaMode::Adaptive: {
        std::snprintf(text, sizeof text, "adaptive, base %d spp, up to %d, threshold %.4g; pixels refined by level:",
                      aa.baseSpp, aa.maxSpp, aa.threshold);
        std::string out = text;
        for (std::size_t k = 0; k < r.adaptiveLevelPixels.size(); ++k) {
            const bool sweepUp = int(k) + 1 > adaptiveLevels(aa) - aa.sweepUps;
            std::snprintf(text, sizeof text, " %d spp%s %llu", adaptiveTarget(aa, int(k) + 1), sweepUp ? " (sweep-up)" : "",
                          static_cast<unsigned long long>(r.adaptiveLevelPixels[k]));
            out += text;
        }
        if (r.adaptiveDetectSeconds >= 0.0) {
            std::snprintf(text, sizeof text, "; detection and lists %.1f ms", r.adaptiveDetectSeconds * 1e3);
            out += text;
        }
        return out;
    }
    }
    return "?";
}

void printStats(const RenderResult& r) {
    const BvhStats& b = r.bvh;
    std::printf("  bvh         built in %.1f ms: %zu nodes, %zu leaves, depth %d, leaf size mean %.2f max %u, "
                "SAH cost %.2f\n",
                b.buildMilliseconds, b.nodes, b.leaves, b.depth, b.meanLeafSize, b.maxLeafSize, b.sahCost);
    const RayCounts& c = r.rays;
    const double s = r.renderSeconds;
    std::printf("  Mrays/s     camera %.2f, shadow %.2f, reflected %.2f, refracted %.2f (each kind's count "
                "over the whole render time)\n",
                mraysPerSecond(c.camera, s), mraysPerSecond(c.shadow, s), mraysPerSecond(c.reflected, s), mraysPerSecond(c.refracted, s));
}

void printSummary(const RenderOptions& o, const Scene& scene, const RenderResult& r,
                  double loadSeconds, double totalSeconds) {
    const RayCounts& c = r.rays;
    std::printf("eclair: %s -> %s\n", scene.sourcePath.c_str(), o.outputPath.c_str());
    std::printf("  device      %s [%s]\n", r.device.c_str(), o.backend == Backend::Vulkan ? "vulkan" : "cpu");
    std::printf("  resolution  %dx%d, max depth %d\n", scene.width, scene.height, scene.render.maxDepth);
    std::printf("  features    %s\n", deriveFeatures(scene).describe().c_str());
    std::printf("  antialias   %s\n", describeAntialiasing(scene.render.aa, r).c_str());
    std::printf("  geometry    %zu spheres, %zu triangles, %zu cones, %zu planes; %zu materials\n",
                scene.spheres.size(), scene.triangles.size(), scene.cones.size(), scene.planes.size(),
                scene.materials.size());
    std::printf("  time        load %.3f s, setup %.3f s, render %.3f s, total %.3f s\n", loadSeconds,
                r.setupSeconds, r.renderSeconds, totalSeconds);
    std::printf("  rays        camera %llu, shadow %llu, reflected %llu, refracted %llu\n",
                static_cast<unsigned long long>(c.camera), static_cast<unsigned long long>(c.shadow),
                static_cast<unsigned long long>(c.reflected), static_cast<unsigned long long>(c.refracted));
    std::printf("  throughput  %.2f Mrays/s (%llu rays in the render time)\n",
                mraysPerSecond(c.total(), r.renderSeconds), static_cast<unsigned long long>(c.total()));
    if (o.stats) printStats(r);
}

int render(const RenderOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    imageFormatFor(o.outputPath);  // reject an unsupported extension before any work
    Scene scene = loadScene(o.scenePath);
    const double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet) {
        for (const std::string& note : scene.notes) std::cerr << "eclair: note: " << note << "\n";
    }
    applyOverrides(scene, o.overrides);  // the command line's values, checked with the scene

    RenderResult result;
    if (o.backend == Backend::Cpu) {
        result = CpuRenderer(scene, o.threads).render();
    } else {
        VulkanContext context({.device = o.device, .validation = o.validation});
        result = GpuRenderer(context).render(scene, {.tileSize = o.tileSize});
        auto messages = context.takeValidationMessages();
        if (!messages.empty()) {
            for (const auto& m : messages) std::cerr << m << "\n";
            throw UnsupportedError(std::to_string(messages.size()) +
                                   " Vulkan validation message(s); no image written");
        }
    }
    writeImage(o.outputPath, result.image);
    double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet) printSummary(o, scene, result, loadSeconds, total);
    return 0;
}

}  // namespace
}  // namespace eclair

int main(int argc, char** argv) {
    using namespace eclair;
    try {
        CommandLine cli;
        if (auto exitCode = parseCommandLine(argc, argv, cli)) return *exitCode;
        switch (cli.command) {
            case Command::Devices: return listDevices();
            case Command::Render: return render(cli.render);
        }
        return 4;
    } catch (const std::exception& e) {
        return reportError("eclair", e);
    }
}
