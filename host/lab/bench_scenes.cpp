#include "lab/bench_scenes.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cpu/cpu_renderer.h"
#include "io/scene_loader.h"
#include "lab/best_of.h"
#include "scene/image_compare.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

void printRow(const std::string& scene, const std::string& variant, const char* backend,
              const Scene& s, const RenderResult& r, const std::string& error) {
    const RayCounts& c = r.rays;
    const double t = r.renderSeconds;
    std::printf("| %s | %s | %s | %dx%d | %zu | %.1f | %.1f | %.1f | %.2f | %.2f | %.2f | %.2f | %.2f | %s |\n",
                scene.c_str(), variant.c_str(), backend, s.width, s.height,
                s.spheres.size() + s.triangles.size() + s.cones.size() + s.planes.size(),
                r.bvh.buildMilliseconds, r.setupSeconds * 1e3, t * 1e3, mraysPerSecond(c.camera, t),
                mraysPerSecond(c.shadow, t), mraysPerSecond(c.reflected, t), mraysPerSecond(c.refracted, t), mraysPerSecond(c.total(), t),
                error.c_str());
    std::fflush(stdout);
}

}  // namespace

std::string describeMachine() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line, model;
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    }
    if (model.empty()) model = "unknown CPU";
    return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

std::string errorAgainstReference(const Image& tested, const Image& reference) {
    const ImageComparison c = compareImages(tested, reference);
    char text[96];
    std::snprintf(text, sizeof text, "%.3f %% > 1/255, max %.2g", 100.0 * c.fractionOver1(), c.maxAbsDiff);
    return text;
}

std::string levelMilliseconds(const RenderResult& result) {
    std::string text;
    for (double seconds : result.adaptiveLevelSeconds) {
        char level[32];
        std::snprintf(level, sizeof level, "%s%.1f", text.empty() ? "" : "/", seconds * 1e3);
        text += level;
    }
    return text;
}

std::string describeMachineAndDevice(const std::string& deviceName, const std::string& driver) {
    return "Machine: " + describeMachine() + "\nVulkan device: " + deviceName + " (" + driver + ")\n";
}

int runSceneBench(const SceneBenchOptions& o) {
    VulkanContext context({.device = o.device});
    GpuRenderer gpu(context);
    const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    std::printf("%sCPU reference: %u threads, double precision\n"
                "Timings: best of %d renders; Mrays/s of a kind = its ray count / the whole render time\n\n",
                describeMachineAndDevice(context.info().name, context.info().driver).c_str(),
                threads, o.repeat);
    std::printf("| scene | rays | backend | size | primitives | BVH build ms | setup ms | render ms | camera Mrays/s | "
                "shadow | reflected | refracted | total Mrays/s | GPU vs CPU |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& path : o.scenes) {
        const auto loadStart = std::chrono::steady_clock::now();
        const Scene loaded = loadScene(path);
        const double loadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - loadStart).count();
        const Scene base = withOverrides(loaded, o.overrides);
        const std::string name = std::filesystem::path(path).filename().string() +
                                 " (load " + std::to_string(int(loadMs + 0.5)) + " ms)";
        std::vector<std::pair<std::string, Scene>> variants;
        if (o.cameraOnly) {
            SceneOverrides cameraRays;
            cameraRays.maxDepth = 0;
            cameraRays.shadows = false;
            variants.emplace_back("camera only", withOverrides(base, cameraRays));
        }
        variants.emplace_back("Whitted, depth " + std::to_string(base.render.maxDepth), base);
        for (const auto& [variant, scene] : variants) {
            RenderResult fast = bestOf(o.repeat, [&] { return gpu.render(scene); });
            std::string error = "-";
            if (o.cpu) {
                CpuRenderer cpu(scene, threads);
                RenderResult reference = bestOf(o.repeat, [&] { return cpu.render(); });
                error = errorAgainstReference(fast.image, reference.image);
                printRow(name, variant, "Vulkan", scene, fast, error);
                printRow(name, variant, "CPU", scene, reference, "reference");
            } else {
                printRow(name, variant, "Vulkan", scene, fast, error);
            }
        }
    }
    std::printf("\nsetup = BVH build (CPU); Vulkan: also packing, upload and pipeline creation. Error: share of "
                "pixels differing by more than 1/255 in linear float, and the largest difference.\n");
    return 0;
}

}  // namespace eclair
