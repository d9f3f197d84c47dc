#include "lab/bench_startup.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include <unistd.h>

#include "io/scene_loader.h"
#include "lab/bench_scenes.h"
#include "scene/bounded_primitives.h"
#include "scene/bvh_builder.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/pipeline_cache_file.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// "min / median / max" of the samples, in ms.
std::string spread(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    char text[64];
    std::snprintf(text, sizeof text, "%.1f / %.1f / %.1f", ms.front(), ms[ms.size() / 2], ms.back());
    return text;
}

}  // namespace

int runStartupBench(const StartupBenchOptions& o) {
    VulkanContext context({.device = o.device});
    GpuRenderer gpu(context);
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::printf("%sScene: %s; %d repeats, alternated; ms as min / median / max\n\n",
                describeMachineAndDevice(context.info().name, context.info().driver).c_str(), o.scene.c_str(), o.repeat);

    std::vector<double> load;
    Scene scene;
    for (int i = 0; i < o.repeat; ++i) {
        const auto start = Clock::now();
        scene = loadScene(o.scene);
        load.push_back(msSince(start));
    }
    const std::vector<Aabb> boxes = boundsOf(scene, boundedPrimitives(scene));
    std::vector<double> buildOne, buildAll;
    Bvh one, all;
    for (int i = 0; i < o.repeat; ++i) {
        one = buildBvh(boxes, {.threads = 1});
        buildOne.push_back(one.stats.buildMilliseconds);
        all = buildBvh(boxes, {.threads = threads});
        buildAll.push_back(all.stats.buildMilliseconds);
    }

    // Setup at a small size, so the image costs little: the cache off, then warm from a file
    // written by a first, cold render into a fresh folder.
    SceneOverrides small;
    small.width = 64;
    small.height = 48;
    const Scene tiny = withOverrides(scene, small);
    const fs::path folder = fs::temp_directory_path() / ("eclair-bench-startup-" + std::to_string(::getpid()));
    fs::remove_all(folder);
    ::setenv("ECLAIR_PIPELINE_CACHE_DIR", folder.c_str(), 1);
    const double cold = gpu.render(tiny).setupSeconds * 1e3;
    std::uintmax_t cacheBytes = 0;
    for (const auto& e : fs::directory_iterator(folder)) cacheBytes += e.file_size();
    std::vector<double> off, warm, offBuild, warmBuild;
    int warmPipelines = 0;
    for (int i = 0; i < o.repeat; ++i) {
        const RenderResult a = gpu.render(tiny, {.pipelineCache = false});
        off.push_back(a.setupSeconds * 1e3);
        offBuild.push_back(a.bvh.buildMilliseconds);
        const RenderResult b = gpu.render(tiny);
        warm.push_back(b.setupSeconds * 1e3);
        warmBuild.push_back(b.bvh.buildMilliseconds);
        warmPipelines = b.warmPipelines;
    }
    fs::remove_all(folder);

    std::printf("| step | ms | note |\n|---|---|---|\n");
    std::printf("| load %s | %s | %zu triangles, %zu spheres |\n", fs::path(o.scene).filename().c_str(),
                spread(load).c_str(), scene.triangles.size(), scene.spheres.size());
    std::printf("| BVH build, 1 thread | %s | SAH cost %.2f, %zu nodes |\n", spread(buildOne).c_str(), one.stats.sahCost,
                one.stats.nodes);
    std::printf("| BVH build, %u threads | %s | SAH cost %.2f, same tree: %s |\n", threads, spread(buildAll).c_str(),
                all.stats.sahCost, all.nodes.size() == one.nodes.size() && all.order == one.order ? "yes" : "NO");
    std::printf("| Vulkan setup, first render, empty cache folder | %.1f | wrote %ju bytes of cache files |\n", cold,
                cacheBytes);
    std::printf("| Vulkan setup, pipeline cache off | %s | of which BVH build %s |\n", spread(off).c_str(),
                spread(offBuild).c_str());
    std::printf("| Vulkan setup, pipeline cache warm | %s | of which BVH build %s; %d pipeline(s) from the cache |\n",
                spread(warm).c_str(), spread(warmBuild).c_str(), warmPipelines);
    std::printf("\nsetup = BVH build, packing, upload, pipeline creation and the warm-up dispatch (64x48 image).\n");
    return 0;
}

}  // namespace eclair
