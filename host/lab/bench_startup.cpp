#include "lab/bench_startup.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include <time.h>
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

// Milliseconds of this process's CPU time (every thread's), which a shared machine's other load
// does not inflate as it does wall-clock time.
double processCpuMs() {
    timespec t{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// Wall-clock and CPU time of one step, in ms.
struct StepTimes {
    std::vector<double> wall, cpu;
};

template <typename Step>
void timeStep(StepTimes& times, Step&& step) {
    const auto start = Clock::now();
    const double cpuStart = processCpuMs();
    step();
    times.cpu.push_back(processCpuMs() - cpuStart);
    times.wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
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

    StepTimes load, buildOne, buildAll;
    Scene scene;
    for (int i = 0; i < o.repeat; ++i) timeStep(load, [&] { scene = loadScene(o.scene); });
    const std::vector<Aabb> boxes = boundsOf(scene, boundedPrimitives(scene));
    Bvh one, all;
    for (int i = 0; i < o.repeat; ++i) {
        timeStep(buildOne, [&] { one = buildBvh(boxes, {.threads = 1}); });
        timeStep(buildAll, [&] { all = buildBvh(boxes, {.threads = threads}); });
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
    const double coldCpuStart = processCpuMs();
    const double cold = gpu.render(tiny).setupSeconds * 1e3;
    const double coldCpu = processCpuMs() - coldCpuStart;
    std::uintmax_t cacheBytes = 0;
    for (const auto& e : fs::directory_iterator(folder)) cacheBytes += e.file_size();
    // A render's CPU time covers its whole call (setup, the 64x48 image, read-back); its wall
    // column is the setup alone (RenderResult::setupSeconds).
    StepTimes off, warm;
    std::vector<double> offBuild, warmBuild;
    int warmPipelines = 0;
    for (int i = 0; i < o.repeat; ++i) {
        RenderResult a, b;
        timeStep(off, [&] { a = gpu.render(tiny, {.pipelineCache = false}); });
        off.wall.back() = a.setupSeconds * 1e3;
        offBuild.push_back(a.bvh.buildMilliseconds);
        timeStep(warm, [&] { b = gpu.render(tiny); });
        warm.wall.back() = b.setupSeconds * 1e3;
        warmBuild.push_back(b.bvh.buildMilliseconds);
        warmPipelines = b.warmPipelines;
    }
    fs::remove_all(folder);

    std::printf("| step | wall ms | CPU ms | note |\n|---|---|---|---|\n");
    std::printf("| load %s | %s | %s | %zu triangles, %zu spheres |\n", fs::path(o.scene).filename().c_str(),
                spread(load.wall).c_str(), spread(load.cpu).c_str(), scene.triangles.size(), scene.spheres.size());
    std::printf("| BVH build, 1 thread | %s | %s | SAH cost %.2f, %zu nodes |\n", spread(buildOne.wall).c_str(),
                spread(buildOne.cpu).c_str(), one.stats.sahCost, one.stats.nodes);
    std::printf("| BVH build, %u threads | %s | %s | SAH cost %.2f, same tree: %s |\n", threads, spread(buildAll.wall).c_str(),
                spread(buildAll.cpu).c_str(), all.stats.sahCost,
                all.nodes.size() == one.nodes.size() && all.order == one.order ? "yes" : "NO");
    std::printf("| Vulkan setup, first render, empty cache folder | %.1f | %.1f | wrote %ju bytes of cache files |\n", cold,
                coldCpu, cacheBytes);
    std::printf("| Vulkan setup, pipeline cache off | %s | %s | of which BVH build %s |\n", spread(off.wall).c_str(),
                spread(off.cpu).c_str(), spread(offBuild).c_str());
    std::printf("| Vulkan setup, pipeline cache warm | %s | %s | of which BVH build %s; %d pipeline(s) from the cache |\n",
                spread(warm.wall).c_str(), spread(warm.cpu).c_str(), spread(warmBuild).c_str(), warmPipelines);
    std::printf("\nsetup = BVH build, packing, upload, pipeline creation and the warm-up dispatch (64x48 image).\n"
                "CPU ms = this process's CPU time, every thread's (lavapipe's included); for a Vulkan setup row, of\n"
                "the whole render call (setup, the 64x48 image and its read-back).\n");
    return 0;
}

}  // namespace eclair
