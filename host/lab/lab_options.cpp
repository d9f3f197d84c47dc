#include "lab/lab_options.h"

#include <CLI/CLI.hpp>

namespace eclair {

std::optional<int> parseLabCommandLine(int argc, const char* const* argv, LabCommandLine& out) {
    CLI::App app{"eclair-lab: Eclair's benchmarks and stability suite", "eclair-lab"};
    app.require_subcommand(1);

    BenchOptions& b = out.bench;
    CLI::App* bench = app.add_subcommand("bench", "Time scenes on Vulkan (specialised and not) and on the CPU reference, with the GPU-vs-CPU error");
    bench->add_option("scenes", b.scenes, "Scene files")->required();
    bench->add_option("--width", b.overrides.width, "Image width, 1 to 16384 (overrides the scenes)");
    bench->add_option("--height", b.overrides.height, "Image height, 1 to 16384 (overrides the scenes)");
    bench->add_option("--repeat", b.repeat, "Best of N runs for each timing (default 3)")->check(CLI::Range(1, 100));
    bench->add_option("--device", b.device, "Vulkan device: index or name substring");
    bench->add_option("--threads", b.threads, "CPU reference threads (default: all)")->check(CLI::Range(0u, 1024u));

    SceneBenchOptions& sb = out.sceneBench;
    CLI::App* sceneBench = app.add_subcommand("bench-scenes", "Acceleration benchmark: BVH build, render time and Mrays/s by ray kind on Vulkan and the CPU reference");
    sceneBench->add_option("scenes", sb.scenes, "Scene files (.json, .nff, .obj)")->required();
    sceneBench->add_option("--width", sb.overrides.width, "Image width, 1 to 16384 (overrides the scenes)");
    sceneBench->add_option("--height", sb.overrides.height, "Image height, 1 to 16384 (overrides the scenes)");
    sceneBench->add_option("--repeat", sb.repeat, "Best of N renders for each timing (default 3)")->check(CLI::Range(1, 100));
    sceneBench->add_flag("--camera-only", sb.cameraOnly, "Also time each scene with camera rays only (max depth 0, no shadows)");
    sceneBench->add_flag("!--no-cpu", sb.cpu, "Skip the CPU reference");
    sceneBench->add_option("--device", sb.device, "Vulkan device: index or name substring");
    sceneBench->add_option("--threads", sb.threads, "CPU reference threads (default: all)")->check(CLI::Range(0u, 1024u));

    AaBenchOptions& ab = out.aaBench;
    CLI::App* aaBench = app.add_subcommand("bench-aa", "Antialiasing report: every mode over a sweep against a cached ground truth; CSV, Markdown and PNG plots");
    aaBench->add_option("scenes", ab.scenes, "Scene files")->required();
    aaBench->add_option("--width", ab.width, "Image width (default 160)")->check(CLI::Range(8, 4096));
    aaBench->add_option("--height", ab.height, "Image height (default 120)")->check(CLI::Range(8, 4096));
    aaBench->add_option("--reference-spp", ab.referenceSpp, "Samples per pixel of each of the two reference renders (default 256)")->check(CLI::Range(16, 4096));
    aaBench->add_option("--cache", ab.cacheDir, "Folder for cached references (default <out>/cache)");
    aaBench->add_option("--out", ab.outDir, "Folder for aa-report.csv, aa-report.md and the plots (default aa-report)");
    aaBench->add_option("--repeat", ab.repeat, "Best of N renders for each timing (default 2)")->check(CLI::Range(1, 20));
    aaBench->add_option("--device", ab.device, "Vulkan device: index or name substring");
    aaBench->add_option("--adaptive", ab.adaptive, "Adaptive settings to sweep instead of the default ones, each BASE:INVERSE:MAX[:SWEEP] (base_spp, 1/threshold, max_spp, sweep_ups), e.g. 2:32:32:2");

    CLI::App* stability = app.add_subcommand("stability", "The hard numerical cases S1-S16 on both backends against exact answers and gates, then robustness against speed");
    stability->add_option("--device", out.stability.device, "Vulkan device: index or name substring");
    stability->add_flag("--cpu-only", out.stability.cpuOnly, "Run the CPU reference only");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    out.command = bench->parsed() ? LabCommand::Bench
                  : sceneBench->parsed() ? LabCommand::SceneBench
                  : aaBench->parsed() ? LabCommand::AaBench
                                      : LabCommand::Stability;
    return std::nullopt;
}

}  // namespace eclair
