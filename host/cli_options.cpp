#include "cli_options.h"

#include <filesystem>
#include <map>

#include <CLI/CLI.hpp>

namespace eclair {

std::optional<int> parseCommandLine(int argc, const char* const* argv, CommandLine& out) {
    CLI::App app{"Eclair: a Whitted ray tracer on Vulkan compute, with a CPU reference", "eclair"};
    app.require_subcommand(1);

    RenderOptions& r = out.render;
    CLI::App* render = app.add_subcommand("render", "Render a scene to PNG (sRGB, 8-bit) or PFM (linear float)");
    render->add_option("scene", r.scenePath, "Scene file: .json, .nff (SPD/NFF) or .obj (Wavefront, framed automatically)")->required();
    render->add_option("-o,--output", r.outputPath, "Output image, .png or .pfm (default: <scene>.png)");
    std::map<std::string, Backend> backends{{"vulkan", Backend::Vulkan}, {"cpu", Backend::Cpu}};
    render->add_option("--backend", r.backend, "vulkan (default) or cpu (the double-precision reference)")
        ->transform(CLI::CheckedTransformer(backends, CLI::ignore_case));
    render->add_option("--device", r.device, "Vulkan device: index from `eclair devices` or a name substring");
    render->add_option("--width", r.width, "Image width in pixels (overrides the scene)")->check(CLI::Range(1, 16384));
    render->add_option("--height", r.height, "Image height in pixels (overrides the scene)")->check(CLI::Range(1, 16384));
    render->add_option("--max-depth", r.maxDepth, "Maximum ray-tree depth (overrides render.max_depth)")->check(CLI::Range(0, 64));
    render->add_option("--threads", r.threads, "CPU backend threads (default: all)")->check(CLI::Range(0u, 1024u));
    render->add_option("--tile", r.tileSize, "Vulkan tile side in pixels, one submit per tile (default: 128 on CPU devices, 512 on GPUs)")->check(CLI::Range(8u, 4096u));
    render->add_option("--aa", r.aa, "Antialiasing: none (pixel centres), uniform or adaptive (overrides render.aa.mode)")
        ->check(CLI::IsMember({"none", "uniform", "adaptive"}));
    render->add_option("--spp", r.spp, "Uniform: samples per pixel (overrides render.aa.spp)");
    render->add_option("--threshold", r.threshold, "Adaptive: sRGB difference that refines, in (0, 1] (overrides render.aa.threshold)");
    render->add_option("--base-spp", r.baseSpp, "Adaptive: samples of the first pass, 1, 2 or 4 (overrides render.aa.base_spp)");
    render->add_option("--sweep-ups", r.sweepUps, "Adaptive: levels at max_spp for what propagation finds late, 0 to 2 (overrides render.aa.sweep_ups)");
    render->add_option("--max-spp", r.maxSpp, "Adaptive: most samples per pixel, a power of 2 (overrides render.aa.max_spp)");
    render->add_flag("!--no-shadows", r.shadows, "Trace no shadow rays (overrides render.shadows)");
    render->add_flag("--stats", r.stats, "Print BVH statistics (build time, nodes, depth, leaf sizes, SAH cost) and rays per second by kind");
    render->add_flag("--validation", r.validation, "Enable the Vulkan validation layer; any message fails the render");
    render->add_flag("-q,--quiet", r.quiet, "Print nothing but errors");

    CLI::App* devices = app.add_subcommand("devices", "List the Vulkan devices and the automatic choice");

    BenchOptions& b = out.bench;
    CLI::App* bench = app.add_subcommand("bench", "Time scenes on Vulkan (specialised and not) and on the CPU reference, with the GPU-vs-CPU error");
    bench->add_option("scenes", b.scenes, "Scene files")->required();
    bench->add_option("--width", b.width, "Image width (overrides the scenes)")->check(CLI::Range(1, 16384));
    bench->add_option("--height", b.height, "Image height (overrides the scenes)")->check(CLI::Range(1, 16384));
    bench->add_option("--repeat", b.repeat, "Best of N runs for each timing (default 3)")->check(CLI::Range(1, 100));
    bench->add_option("--device", b.device, "Vulkan device: index or name substring");
    bench->add_option("--threads", b.threads, "CPU reference threads (default: all)")->check(CLI::Range(0u, 1024u));

    SceneBenchOptions& sb = out.sceneBench;
    CLI::App* sceneBench = app.add_subcommand("bench-scenes", "Acceleration benchmark: BVH build, render time and Mrays/s by ray kind on Vulkan and the CPU reference");
    sceneBench->add_option("scenes", sb.scenes, "Scene files (.json, .nff, .obj)")->required();
    sceneBench->add_option("--width", sb.width, "Image width (overrides the scenes)")->check(CLI::Range(1, 16384));
    sceneBench->add_option("--height", sb.height, "Image height (overrides the scenes)")->check(CLI::Range(1, 16384));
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
    aaBench->add_option("--cache", ab.cacheDir, "Folder for cached references (default .eclair-cache)");
    aaBench->add_option("--out", ab.outDir, "Folder for aa-report.csv, aa-report.md and the plots (default aa-report)");
    aaBench->add_option("--repeat", ab.repeat, "Best of N renders for each timing (default 2)")->check(CLI::Range(1, 20));
    aaBench->add_option("--device", ab.device, "Vulkan device: index or name substring");
    aaBench->add_option("--adaptive", ab.adaptive, "Adaptive settings to sweep instead of the default ones, each BASE:INVERSE:MAX[:SWEEP] (base_spp, 1/threshold, max_spp, sweep_ups), e.g. 2:32:32:2");

    CLI::App* stability = app.add_subcommand("stability", "Hard numerical cases on both backends against exact answers and gates (first part of the suite: S1, S4, S6, S7, S10, S11, S12, S14), then robustness against speed");
    stability->add_option("--device", out.stability.device, "Vulkan device: index or name substring");
    stability->add_flag("--cpu-only", out.stability.cpuOnly, "Run the CPU reference only");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    out.command = devices->parsed() ? Command::Devices
                  : bench->parsed() ? Command::Bench
                  : sceneBench->parsed() ? Command::SceneBench
                  : aaBench->parsed() ? Command::AaBench
                  : stability->parsed() ? Command::Stability
                                    : Command::Render;
    if (out.command == Command::Render && r.outputPath.empty()) {
        r.outputPath = std::filesystem::path(r.scenePath).stem().string() + ".png";
    }
    return std::nullopt;
}

}  // namespace eclair
