#include "lab/lab_options.h"

#include <string_view>

#include "cli/number_check.h"
#include "cli/program_command_line.h"
#include "gpu_types.h"
#include "render_limits.h"
#include "vulkan/device_description.h"

namespace eclair {
namespace {

// What each gpu::kCoherence* bit of --coherence does (bench-gpu, bench-embree).
constexpr const char* kCoherenceBitsHelp =
    "1 Morton-ordered pixels, 2 packet traversal of camera rays, 4 shadow rays' leaves tested in batches, "
    "8 batches filled speculatively, 16 closest-hit rays' leaves in batches, 32 closest-hit rays' leaves queued, "
    "64 shadow rays' leaves queued (default: one row, the renderer's default: 97 on CPU devices, 0 on GPUs)";

CLI::Option* addRepeatOption(CLI::App* command, int& repeat, int most, const std::string& what) {
    return command->add_option("--repeat", repeat, "Best of N " + what + " for each timing, 1 to " + std::to_string(most) +
                                                       " (default " + std::to_string(repeat) + ")")
        ->check(integerIn(1, most))
        ->option_text("N");
}

// "WxH" with both integers in [1, 16384].
std::optional<std::pair<int, int>> parseImageSize(const std::string& text) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    const std::optional<long long> w = wholeInteger(std::string_view(text).substr(0, x));
    const std::optional<long long> h = wholeInteger(std::string_view(text).substr(x + 1));
    const auto side = [](std::optional<long long> v) { return v && *v >= 1 && *v <= gpu::kMaxImageSide; };
    if (!side(w) || !side(h)) return std::nullopt;
    return std::pair{int(*w), int(*h)};
}

}  // namespace

std::optional<int> parseLabCommandLine(int argc, const char* const* argv, LabCommandLine& out) {
    ProgramCommandLine cli("eclair-lab", "eclair-lab: Eclair's benchmarks and stability suite", describeDefaultDevice);

    BenchOptions& b = out.bench;
    CLI::App* bench = cli.addCommand("bench", "Time scenes on Vulkan (specialised and not) and on the CPU reference, with the GPU-vs-CPU error");
    bench->add_option("SCENES", b.scenes, "Scene files")->required();
    addImageSizeOptions(bench, b.overrides, "each scene");
    addRepeatOption(bench, b.repeat, 100, "runs");
    addDeviceOption(bench, b.device);
    addThreadsOption(bench, b.threads, "CPU reference threads");

    SceneBenchOptions& sb = out.sceneBench;
    CLI::App* sceneBench = cli.addCommand("bench-scenes", "Acceleration benchmark: BVH build, render time and Mrays/s by ray kind on Vulkan and the CPU reference");
    sceneBench->add_option("SCENES", sb.scenes, "Scene files (.json, .nff, .obj)")->required();
    addImageSizeOptions(sceneBench, sb.overrides, "each scene");
    addRepeatOption(sceneBench, sb.repeat, 100, "renders");
    sceneBench->add_flag("--camera-only", sb.cameraOnly, "Also time each scene with camera rays only (max depth 0, no shadows)");
    sceneBench->add_flag("!--no-cpu", sb.cpu, "Skip the CPU reference");
    addDeviceOption(sceneBench, sb.device);
    addThreadsOption(sceneBench, sb.threads, "CPU reference threads");

    GpuBenchOptions& gb = out.gpuBench;
    std::vector<std::string> sizes;
    CLI::App* gpuBench = cli.addCommand("bench-gpu", "Real-GPU benchmark (scripts/gpu-bench.sh): camera, shadow and secondary Mrays/s by image and tile size, GPU vs CPU on a crop");
    gpuBench->add_option("SCENES", gb.scenes, "Scene files besides the generated one (e.g. bunny.obj)");
    gpuBench->add_option("--generated-triangles", gb.generatedTriangles, "Triangles of the generated height field, 0 for none (default 1000000)")
        ->check(integerIn(0, 20000000))
        ->option_text("N");
    gpuBench->add_option("--sizes", sizes, "Image sizes WxH (default 1920x1080 3840x2160)")
        ->check(CLI::Validator([](std::string& v) { return parseImageSize(v) ? std::string() : "expected WxH, each an integer in [1, 16384], got '" + v + "'"; }, "WxH"))
        ->option_text("WxH ...");
    gpuBench->add_option("--tiles", gb.tiles, "Tile sides to sweep, each 8 to 4096 (default 256 512 1024)")
        ->check(integerIn(8, 4096))
        ->option_text("N ...");
    gpuBench->add_option("--coherence", gb.coherence, std::string("kCoherence modes to sweep at each tile, a row each: ") + kCoherenceBitsHelp)
        ->check(integerIn(0, int(gpu::kCoherenceBits)))
        ->option_text("BITS ...");
    gpuBench->add_option("--crop", gb.crop, "Side of the centre crop rendered by the CPU reference, 1 to 1024 (default 64)")
        ->check(integerIn(1, 1024))
        ->option_text("N");
    addDeviceOption(gpuBench, gb.device);
    addThreadsOption(gpuBench, gb.threads, "CPU reference threads");
    addRepeatOption(gpuBench, gb.repeat, 100, "renders");

    StartupBenchOptions& st = out.startupBench;
    CLI::App* startupBench = cli.addCommand("bench-startup", "Start-up benchmark: scene load, BVH build on 1 and all threads, Vulkan setup with the pipeline cache off and warm");
    startupBench->add_option("SCENE", st.scene, "Scene file (e.g. bunny.obj)")->required();
    addDeviceOption(startupBench, st.device);
    addRepeatOption(startupBench, st.repeat, 100, "runs");

    CountsBenchOptions& cb = out.countsBench;
    CLI::App* countsBench = cli.addCommand("bench-counts", "Per ray class, BVH nodes and primitive tests by kind per ray, counted in the shader, beside POV-Ray 3.7's +GS statistics");
    countsBench->add_option("SCENES", cb.scenes, "Scene files (.json, .nff, .obj)")->required();
    addImageSizeOptions(countsBench, cb.overrides, "each scene");
    countsBench->add_option("--pov-dir", cb.povDir, "Folder of the POV-Ray versions NAME.pov of the scenes (default ../shared/scenes/spd/pov)")->option_text("DIR");
    addDeviceOption(countsBench, cb.device);

    EmbreeBenchOptions& eb = out.embreeBench;
    CLI::App* embreeBench = cli.addCommand("bench-embree", "Camera and shadow Mrays/s on a triangle mesh, Eclair against Embree 3 on the same threads, each with its error against the CPU reference");
    embreeBench->add_option("SCENE", eb.scene, "Triangle mesh scene file (e.g. ../shared/scenes/meshes/bunny.obj)")->required();
    addImageSizeOptions(embreeBench, eb.overrides, "the scene (the smaller size; the larger is twice each side)");
    addRepeatOption(embreeBench, eb.repeat, 100, "runs");
    embreeBench->add_option("--sample-stride", eb.sampleStride, "Check Embree against the CPU reference on every Nth pixel, 1 to 1000 (default 7)")
        ->check(integerIn(1, 1000))
        ->option_text("N");
    embreeBench->add_option("--threads", eb.threads, "Embree and CPU reference threads, 1 to 256 (default 2)")
        ->check(integerIn(1, 256))
        ->option_text("N");
    embreeBench->add_option("--coherence", eb.coherence, std::string("Eclair rows with these kCoherence bits: ") + kCoherenceBitsHelp)
        ->check(integerIn(0, int(gpu::kCoherenceBits)))
        ->option_text("BITS ...");
    embreeBench->add_option("--bvh", eb.bvh, "Eclair rows with these BVH builder settings, each TRAV:INT:LEAF (C_trav and C_int of the SAH, numbers in [0.01, 100]; largest leaf, 1 to 16), e.g. 1:1:8, the default")
        ->option_text("T:I:L ...");
    embreeBench->add_option("--camera-hits-first", eb.cameraHitsFirst, "Eclair rows with tiles' image pass split in two, camera rays first and then the rest of the hit pixels' ray trees: in every tile (always), in tiles the scene covers at most half of (sparse), or in none (never) (default: one row, the renderer's default: sparse on CPU devices)")
        ->check(CLI::IsMember({"always", "sparse", "never"}))
        ->option_text("always|sparse|never ...");
    addDeviceOption(embreeBench, eb.device);
    SpdBenchOptions& sp = out.spdBench;
    CLI::App* spdBench = cli.addCommand("bench-spd", "SPD scenes end to end (process start to PNG) with eclair render and POV-Ray 3.7 +WT2 -A, alternated: times, ratio, Mrays/s, GPU vs CPU error, geometric mean");
    spdBench->add_option("DIR", sp.dir, "Folder of SPD scenes NAME.nff (e.g. ../shared/scenes/spd)")->required();
    spdBench->add_option("--pov-dir", sp.povDir, "Folder of their POV-Ray versions NAME.pov (default DIR/pov)")->option_text("DIR");
    addRepeatOption(spdBench, sp.repeat, 100, "runs of each renderer");
    spdBench->add_option("--width", sp.width, "Image width, 1 to 16384 (default 512)")->check(integerIn(1, gpu::kMaxImageSide))->option_text("W");
    spdBench->add_option("--height", sp.height, "Image height, 1 to 16384 (default 512)")->check(integerIn(1, gpu::kMaxImageSide))->option_text("H");
    spdBench->add_option("--eclair", sp.eclair, "The eclair binary to time (default: the one beside eclair-lab)")->option_text("PATH");
    spdBench->add_option("--baseline", sp.baseline, "Another eclair binary (before a change) to time alternately beside it, with its own ratio column")->option_text("PATH");
    addDeviceOption(spdBench, sp.device);

    AaBenchOptions& ab = out.aaBench;
    CLI::App* aaBench = cli.addCommand("bench-aa", "Antialiasing report: every mode over a sweep against a cached ground truth; CSV, Markdown and PNG plots");
    aaBench->add_option("SCENES", ab.scenes, "Scene files")->required();
    aaBench->add_option("--width", ab.width, "Image width, 8 to 4096 (default 160)")->check(integerIn(8, 4096))->option_text("W");
    aaBench->add_option("--height", ab.height, "Image height, 8 to 4096 (default 120)")->check(integerIn(8, 4096))->option_text("H");
    aaBench->add_option("--reference-spp", ab.referenceSpp, "Samples per pixel of each of the two reference renders, 16 to 4096 (default 256)")
        ->check(integerIn(16, 4096))
        ->option_text("N");
    aaBench->add_option("--cache", ab.cacheDir, "Folder for cached references (default: <out>/cache)")->option_text("DIR");
    aaBench->add_option("--out", ab.outDir, "Folder for aa-report.csv, aa-report.md and the plots (default: aa-report)")->option_text("DIR");
    addRepeatOption(aaBench, ab.repeat, 20, "renders");
    addDeviceOption(aaBench, ab.device);
    aaBench->add_option("--adaptive", ab.adaptive, "Adaptive settings to sweep instead of the default ones, each BASE:INVERSE:MAX[:SWEEP[:DENSE[:LANES[:STEP[:THIN]]]]] (base_spp, 1/threshold, max_spp, sweep_ups, dense blocks 1 or 0, the refinement's sample lanes per pixel: 1 for one dispatch per sample index, stepped refinement 1 or 0, thin features 1 or 0), e.g. 2:32:32:2; repeatable")
        ->option_text("B:I:M[:S[:D]]");
    aaBench->add_option("--uniform", ab.uniform, "Uniform samples per pixel measured, 1 to 4096 (default 1 4 16 64; 16 is always measured)")
        ->check(CLI::Range(1, 4096).description(""))->option_text("SPP ...");
    aaBench->add_option("--povray", ab.povrayDir, "Also POV-Ray's own curve (+AM1, +AM2) for each scene with a <name>.pov in DIR, against POV-Ray's reference; skipped with a message where povray is missing")
        ->option_text("DIR");

    CLI::App* stability = cli.addCommand("stability", "The hard numerical cases S1-S19 on both backends against exact answers and gates, then robustness against speed (docs/stability.md)");
    addDeviceOption(stability, out.stability.device);
    stability->add_flag("--cpu-only", out.stability.cpuOnly, "Run the CPU reference only (no Vulkan device needed)");
    stability->add_flag("--robustness-only", out.stability.robustnessOnly,
                        "Only the robustness-against-speed table, each metric at its worst case (as the tests run it)");

    cli.setExitStatus(
        "Exit status: 0 success; 1 bad input (scene file, command-line value) or a failed stability gate; 2 a\n"
        "Vulkan call failed; 3 an unsupported request (unknown device, no Vulkan device); 4 an internal error.");
    if (auto exitCode = cli.parse(argc, argv)) return exitCode;
    if (!sizes.empty()) {
        gb.sizes.clear();
        for (const std::string& v : sizes) gb.sizes.push_back(*parseImageSize(v));
    }
    out.command = bench->parsed() ? LabCommand::Bench
                  : sceneBench->parsed() ? LabCommand::SceneBench
                  : gpuBench->parsed() ? LabCommand::GpuBench
                  : startupBench->parsed() ? LabCommand::StartupBench
                  : countsBench->parsed() ? LabCommand::CountsBench
                  : embreeBench->parsed() ? LabCommand::EmbreeBench
                  : spdBench->parsed() ? LabCommand::SpdBench
                  : aaBench->parsed() ? LabCommand::AaBench
                                      : LabCommand::Stability;
    return std::nullopt;
}

}  // namespace eclair
