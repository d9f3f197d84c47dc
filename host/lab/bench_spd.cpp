#include "lab/bench_spd.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include <unistd.h>

#include "cpu/cpu_renderer.h"
#include "io/scene_loader.h"
#include "lab/bench_scenes.h"
#include "lab/timed_process.h"
#include "scene/errors.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

// Fastest and slowest of a scene's repeats; failed runs are counted apart.
struct Timings {
    double best = 0.0, worst = 0.0;
    int runs = 0;
    int failures = 0;
    int lastStatus = 0;

    void add(const ProcessRun& r) {
        if (r.exitStatus != 0) {
            ++failures;
            lastStatus = r.exitStatus;
            return;
        }
        best = runs ? std::min(best, r.seconds) : r.seconds;
        worst = runs ? std::max(worst, r.seconds) : r.seconds;
        ++runs;
    }
    std::string text() const {
        if (!runs) return "failed (exit status " + std::to_string(lastStatus) + ")";
        char out[64];
        std::snprintf(out, sizeof out, "%.2f (+%.2f)", best, worst - best);
        return out;
    }
};

// "0.62" for a / b's best times, added to the geometric mean's sums; "-" unless both ran.
std::string ratioText(const Timings& a, const Timings& b, double& logSum, int& count) {
    if (!a.runs || !b.runs) return "-";
    const double r = a.best / b.best;
    logSum += std::log(r);
    ++count;
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", r);
    return text;
}

// `eclair` beside this eclair-lab.
fs::path eclairBinary() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return (ec ? fs::path("eclair") : self.parent_path() / "eclair");
}

std::vector<fs::path> spdScenes(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw SceneError(dir.string() + ": not a folder");
    std::vector<fs::path> scenes;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        if (e.path().extension() == ".nff") scenes.push_back(e.path());
    }
    if (scenes.empty()) throw SceneError(dir.string() + ": holds no .nff scene");
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

}  // namespace

int runSpdBench(const SpdBenchOptions& o) {
    const std::vector<fs::path> scenes = spdScenes(o.dir);
    const fs::path povDir = o.povDir.empty() ? fs::path(o.dir) / "pov" : fs::path(o.povDir);
    const bool povray = programOnPath("povray");
    const fs::path eclair = o.eclair.empty() ? eclairBinary() : fs::path(o.eclair);

    std::array<char, 32> pattern{};
    std::snprintf(pattern.data(), pattern.size(), "/tmp/eclair-spd-XXXXXX");
    if (!mkdtemp(pattern.data())) throw SceneError("could not make a scratch folder under /tmp");
    const fs::path scratch = pattern.data();

    VulkanContext context({.device = o.device});
    GpuRenderer gpu(context);
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    const std::string size = std::to_string(o.width) + "x" + std::to_string(o.height);
    std::printf("%sEnd to end, process start to PNG written, %s; best of %d (+ spread to the slowest), the two "
                "renderers alternated\nEclair: %s render SCENE -o OUT.png --width %d --height %d --quiet (Vulkan, the "
                "scene's defaults)\nPOV-Ray: povray +INAME.pov +OOUT.png +W%d +H%d +WT2 -A -D (%s)\n\n",
                describeMachineAndDevice(context.info().name, context.info().driver).c_str(), size.c_str(), o.repeat,
                eclair.string().c_str(), o.width, o.height, o.width, o.height,
                povray ? povDir.string().c_str() : "skipped: povray is not on PATH (Debian package povray)");
    const bool withBaseline = !o.baseline.empty();
    if (withBaseline) std::printf("Baseline: %s, timed after each POV-Ray run\n\n", o.baseline.c_str());
    std::printf("| scene | Eclair s | POV-Ray s | Eclair / POV-Ray |%s rays | Eclair Mrays/s | GPU vs CPU |\n"
                "|---|---|---|---|%s---|---|---|\n",
                withBaseline ? " baseline s | baseline / POV-Ray |" : "", withBaseline ? "---|---|" : "");
    double logSum = 0.0, baselineLogSum = 0.0;
    int ratios = 0, baselineRatios = 0;
    for (const fs::path& path : scenes) {
        const std::string name = path.stem().string();
        const fs::path pov = povDir / (name + ".pov");
        const bool withPov = povray && fs::exists(pov);
        std::vector<std::string> eclairArgs = {eclair.string(), "render", path.string(), "-o",
                                               (scratch / "eclair.png").string(), "--width", std::to_string(o.width),
                                               "--height", std::to_string(o.height), "--quiet"};
        if (!o.device.empty()) eclairArgs.insert(eclairArgs.end(), {"--device", o.device});
        const std::vector<std::string> povArgs = {"povray", "+I" + pov.string(), "+O" + (scratch / "pov.png").string(),
                                                  "+W" + std::to_string(o.width), "+H" + std::to_string(o.height),
                                                  "+WT2", "-A", "-D"};
        std::vector<std::string> baselineArgs = eclairArgs;
        baselineArgs[0] = o.baseline;
        Timings ours, theirs, before;
        for (int i = 0; i < o.repeat; ++i) {
            ours.add(runTimedProcess(eclairArgs));
            if (withPov) theirs.add(runTimedProcess(povArgs));
            if (!o.baseline.empty()) before.add(runTimedProcess(baselineArgs));
        }

        SceneOverrides overrides;
        overrides.width = o.width;
        overrides.height = o.height;
        const Scene scene = withOverrides(loadScene(path.string()), overrides);
        const RenderResult fast = gpu.render(scene);
        const RenderResult reference = CpuRenderer(scene, threads).render();
        const std::uint64_t rays = fast.rays.total();

        const std::string ratio = ratioText(ours, theirs, logSum, ratios);
        const std::string povText = !povray ? "skipped" : !withPov ? "no " + pov.filename().string() : theirs.text();
        std::string baselineColumns;
        if (!o.baseline.empty()) {
            baselineColumns.append(" ").append(before.text()).append(" | ");
            baselineColumns.append(ratioText(before, theirs, baselineLogSum, baselineRatios)).append(" |");
        }
        std::printf("| %s | %s | %s | %s |%s %llu | %.2f | %s |\n", name.c_str(), ours.text().c_str(), povText.c_str(),
                    ratio.c_str(), baselineColumns.c_str(), static_cast<unsigned long long>(rays),
                    ours.runs ? mraysPerSecond(rays, ours.best) : 0.0,
                    errorAgainstReference(fast.image, reference.image).c_str());
        std::fflush(stdout);
    }
    std::error_code ec;
    fs::remove_all(scratch, ec);
    if (ratios) {
        std::printf("\nGeometric mean of Eclair / POV-Ray over %d scenes: %.3f\n", ratios, std::exp(logSum / ratios));
        if (baselineRatios) {
            std::printf("Geometric mean of baseline / POV-Ray over %d scenes: %.3f\n", baselineRatios,
                        std::exp(baselineLogSum / baselineRatios));
        }
    } else {
        std::printf("\nGeometric mean: none (no scene timed on both)\n");
    }
    std::printf("Mrays/s: every ray of Eclair's render (camera, shadow, reflected, refracted) over its best end-to-end "
                "time. GPU vs CPU: Eclair's Vulkan image against the CPU reference's, in linear float.\n");
    return 0;
}

}  // namespace eclair
