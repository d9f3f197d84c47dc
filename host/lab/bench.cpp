#include "lab/bench.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "cpu/cpu_renderer.h"
#include "io/scene_loader.h"
#include "lab/best_of.h"
#include "scene/image_compare.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

double mrays(const RenderResult& r) { return mraysPerSecond(r.rays.total(), r.renderSeconds); }

}  // namespace

int runBench(const BenchOptions& o) {
    VulkanContext context({.device = o.device});
    GpuRenderer gpu(context);
    unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    std::printf("Vulkan device: %s (%s); CPU reference: %u threads; best of %d\n\n",
                context.info().name.c_str(), context.info().driver.c_str(), threads, o.repeat);
    std::printf("| scene | size | rays/px | Vulkan ms | Mrays/s | unspecialised ms | ratio | CPU ms | Mrays/s | "
                "> 1/255 | > 32/255 | max diff |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& path : o.scenes) {
        const Scene scene = withOverrides(loadScene(path), o.overrides);
        RenderResult fast = bestOf(o.repeat, [&] { return gpu.render(scene); });
        RenderResult general = bestOf(o.repeat, [&] { return gpu.render(scene, {.specialise = false}); });
        RenderResult cpu = bestOf(o.repeat, [&] { return CpuRenderer(scene, threads).render(); });
        ImageComparison c = compareImages(fast.image, cpu.image);
        double pixels = double(scene.width) * double(scene.height);
        std::printf("| %s | %dx%d | %.2f | %.1f | %.2f | %.1f | %.2f | %.1f | %.2f | %.3f %% | %.3f %% | %.2g |\n",
                    std::filesystem::path(path).stem().string().c_str(), scene.width, scene.height,
                    double(fast.rays.total()) / pixels, fast.renderSeconds * 1e3, mrays(fast),
                    general.renderSeconds * 1e3, general.renderSeconds / fast.renderSeconds,
                    cpu.renderSeconds * 1e3, mrays(cpu), 100.0 * c.fractionOver1(),
                    100.0 * c.fractionOver32(), c.maxAbsDiff);
        std::fflush(stdout);
    }
    std::printf("\nratio = unspecialised / specialised Vulkan time; errors are Vulkan vs CPU reference "
                "on linear float pixels.\n");
    return 0;
}

}  // namespace eclair
