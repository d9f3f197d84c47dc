#include "app/cli_options.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <filesystem>
#include <vector>

#include "cli/number_check.h"
#include "cli/program_command_line.h"
#include "render_limits.h"
#include "scene/antialiasing.h"
#include "scene/errors.h"
#include "scene/scene_validation.h"
#include "vulkan/device_description.h"

namespace eclair {
namespace {

// --seed: render.aa.seed is 32 bits.
constexpr long long kMaxSeed = 4294967295LL;

const char* const kExitStatus =
    "Exit status: 0 success; 1 bad input (scene file, output name, command-line value, images that cannot be\n"
    "compared) or an RMSE above compare's --max-rmse; 2 a Vulkan call failed; 3 an unsupported request (unknown\n"
    "device, no Vulkan device, a ray tree or BVH too deep for the shader's stacks, validation messages); 4 an\n"
    "internal error.";

// What the sampling flags given say about the antialiasing mode: "" when they agree with the
// mode (set from them when --aa is absent), else why they are refused.
std::string resolveSamplingFlags(SceneOverrides& s) {
    std::vector<std::string> adaptiveFlags;
    if (s.threshold) adaptiveFlags.push_back("--threshold");
    if (s.baseSpp) adaptiveFlags.push_back("--base-spp");
    if (s.maxSpp) adaptiveFlags.push_back("--max-spp");
    if (s.sweepUps) adaptiveFlags.push_back("--sweep-ups");
    const bool uniformFlag = s.spp.has_value();
    const std::string adaptiveFlag = adaptiveFlags.empty() ? "" : adaptiveFlags.front();
    if (!s.aaMode) {
        if (uniformFlag && !adaptiveFlags.empty()) {
            return "--spp (uniform antialiasing) and " + adaptiveFlag +
                   " (adaptive) contradict each other; choose a mode with --aa";
        }
        if (uniformFlag) s.aaMode = AaMode::Uniform;
        if (!adaptiveFlags.empty()) s.aaMode = AaMode::Adaptive;
        return "";
    }
    switch (*s.aaMode) {
    case AaMode::None:
        if (uniformFlag || !adaptiveFlags.empty() || s.seed) {
            const std::string flag = uniformFlag ? "--spp" : !adaptiveFlags.empty() ? adaptiveFlag : "--seed";
            return "--aa none traces one ray through each pixel centre: " + flag + " would be ignored";
        }
        break;
    case AaMode::Uniform:
        if (!adaptiveFlags.empty()) return "--aa uniform does not use " + adaptiveFlag + " (an adaptive setting)";
        break;
    case AaMode::Adaptive:
        if (uniformFlag) return "--aa adaptive does not use --spp (uniform); set --base-spp and --max-spp";
        break;
    }
    return "";
}

// --tile N (a tile side) or K/N (a piece): "" when valid, else why not.
std::string parseTileFlag(const std::string& text, RenderOptions& r) {
    if (text.empty()) return "";
    auto number = [](std::string_view digits, long& value) {
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        return !digits.empty() && error == std::errc() && end == digits.data() + digits.size();
    };
    const std::size_t slash = text.find('/');
    long k = 0, n = 0;
    if (slash == std::string::npos) {
        if (!number(text, k) || k < 8 || k > 4096) return "--tile " + text + ": a tile side must be 8 to 4096 pixels (or K/N, a piece)";
        r.tileSize = unsigned(k);
        return "";
    }
    const std::string_view view(text);
    if (!number(view.substr(0, slash), k) || !number(view.substr(slash + 1), n) || n < 1 || k < 1 || k > n || n > 16384) {
        return "--tile " + text + ": piece K/N needs integers 1 <= K <= N <= 16384";
    }
    if (!r.crop.empty()) return "--tile " + text + " and --crop both choose the pixels to render; give one";
    r.pieceIndex = int(k);
    r.pieceCount = int(n);
    return "";
}

// --devices LIST: "" when valid (or not given), else why not.
std::string parseDeviceList(const std::string& text, RenderOptions& r) {
    if (text.empty()) return "";
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        std::string item = text.substr(start, comma - start);
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        if (item.empty()) return "--devices " + text + ": an empty entry; list device indices or names separated by commas";
        r.devices.push_back(item);
        if (comma == text.size()) break;
        start = comma + 1;
    }
    if (!r.device.empty()) return "--device and --devices both choose the devices; give one";
    return "";
}

// <scene stem>.png; a piece: <stem>-tile-K-of-N.exr or <stem>-crop-x0-y0-x1-y1.exr (EXR float: exact).
std::string defaultOutputPath(const RenderOptions& r) {
    const std::string stem = std::filesystem::path(r.scenePath).stem().string();
    if (r.pieceCount != 0) return stem + "-tile-" + std::to_string(r.pieceIndex) + "-of-" + std::to_string(r.pieceCount) + ".exr";
    if (r.crop.empty()) return stem + ".png";
    std::string window = r.crop;
    for (char& c : window) c = c == ',' ? '-' : c;
    return stem + "-crop-" + window + ".exr";
}

// The first of the device-specific flags given for the other backend, with why: "" when none.
std::string backendMismatch(const CLI::App& render, const RenderOptions& r) {
    if (r.backend == Backend::Cpu) {
        for (const char* flag : {"--device", "--devices", "--tile", "--validation"}) {
            if (std::string(flag) == "--tile" && r.pieceCount != 0) continue;  // --tile K/N: both backends
            if (render.count(flag)) return std::string(flag) + " applies to the Vulkan backend, not to --backend cpu";
        }
    } else if (render.count("--threads")) {
        return "--threads applies to --backend cpu (the Vulkan backend runs on its device)";
    }
    return "";
}

// `eclair explain`: its options.
CLI::App* addExplainCommand(ProgramCommandLine& cli, ExplainOptions& e) {
    CLI::App* explain = cli.addCommand("explain", "Explain one pixel: its ray tree with every term of the illumination model");
    explain->add_option("SCENE", e.scenePath, "Scene file: .json, .nff or .obj")->required();
    explain->add_option_function<std::vector<int>>(
                "--pixel", [&e](const std::vector<int>& xy) { e.x = xy[0]; e.y = xy[1]; },
                "The pixel, column X and row Y from the top-left corner (required)")
        ->check(integerIn(0, gpu::kMaxImageSide - 1))
        ->required()
        ->expected(2)
        ->delimiter(',')
        ->option_text("X,Y");
    explain->add_option("--sample", e.sample,
                        "Explain sample K of the pixel's antialiasing pattern (default: the pixel centre)")
        ->check(integerIn(0, kMaxUniformSpp - 1))
        ->option_text("K");
    explain->add_option("--max-depth", e.overrides.maxDepth, "Maximum ray-tree depth, 0 to 64 (default: the scene's render.max_depth)")
        ->check(integerIn(0, kMaxRayDepth))
        ->option_text("D");
    explain->add_flag_callback("--no-shadows", [&e] { e.overrides.shadows = false; }, "Trace no shadow rays (default: the scene's render.shadows)");
    cli.addChoiceOption(explain, "--aa", {"none", "uniform", "adaptive"},
                        [&e](const std::string& mode) { e.overrides.aaMode = aaModeNamed(mode); },
                        "Antialiasing whose sample --sample picks (default: the scene's render.aa.mode)");
    explain->add_option("--spp", e.overrides.spp, "Uniform: samples per pixel (default: the scene's render.aa.spp)")
        ->check(integerIn(1, kMaxUniformSpp))
        ->option_text("N");
    explain->add_option("--seed", e.overrides.seed, "Sample pattern seed (default: the scene's render.aa.seed)")
        ->check(integerIn(0, kMaxSeed))
        ->option_text("N");
    cli.addChoiceOption(explain, "--backend", {"vulkan", "cpu"},
                        [&e](const std::string& name) { e.backend = name == "cpu" ? Backend::Cpu : Backend::Vulkan; },
                        "cpu: the CPU reference only; vulkan: also the GPU's values, failing without a device "
                        "(default: the GPU's values where a Vulkan device is present)");
    explain->add_flag("--json", e.json, "Print the tree as JSON instead of text (default: text)");
    explain->add_option("--svg", e.svgPath, "Also draw the tree as SVG to PATH, written atomically (default: no drawing)")->option_text("PATH");
    return explain;
}

}  // namespace

int scaledSize(int size, double scale) {
    const double scaled = std::round(double(size) * scale);
    return scaled < 1.0 ? 1 : scaled > 1e9 ? 1000000000 : int(scaled);
}

std::optional<int> parseCommandLine(int argc, const char* const* argv, CommandLine& out) {
    ProgramCommandLine cli("eclair", "Eclair: a Whitted ray tracer on Vulkan compute, with a CPU reference",
                           describeDefaultDevice);

    RenderOptions& r = out.render;
    CLI::App* render = cli.addCommand("render", "Render a scene to PNG (8 or 16 bit), EXR (half or float), HDR (RGBE) or PFM (float)");
    render->add_option("SCENE", r.scenePath, "Scene file: .json, .nff (SPD/NFF) or .obj (Wavefront, framed automatically)")
        ->required();
    render->add_option("-o,--output", r.outputPath,
                       "Output image, .png, .exr, .hdr or .pfm (default: <scene name>.png in the current folder)")
        ->option_text("PATH");
    render->add_option("--bit-depth", r.bitDepth, "Bits per channel: PNG 8 or 16 (default 8); EXR 16 (half, default) or 32 (float)")
        ->check(integerOf({8, 16, 32}))
        ->option_text("8|16|32");
    render->add_option("--exposure", r.exposure, "Multiply the image by 2^EV before the transfer, EV in [-64, 64] (default 0)")
        ->check(numberIn(-64.0, 64.0))
        ->option_text("EV");
    cli.addChoiceOption(render, "--transfer", {"srgb", "linear"},
                    [&r](const std::string& name) { r.transfer = transferNamed(name); },
                    "PNG encoding: srgb, or linear (values as rendered: SPD's convention) (default: the scene's "
                    "image.transfer: srgb, linear for .nff scenes)");
    cli.addChoiceOption(render, "--backend", {"vulkan", "cpu"},
                    [&r](const std::string& name) { r.backend = name == "cpu" ? Backend::Cpu : Backend::Vulkan; },
                    "vulkan: the compute shaders (default); cpu: the double-precision reference");
    addDeviceOption(render, r.device);
    // The overrides are checked with the scene they change (sceneProblem): a bad value exits 1.
    SceneOverrides& s = r.overrides;
    addImageSizeOptions(render, s, "the scene");
    render->add_option("--scale", r.scale,
                       "Multiply width and height by F, rounded to the nearest pixel (halves away from zero), at "
                       "least 1: a quick preview with 0.25 (default 1)")
        ->check(numberIn(1e-4, 16.0))
        ->option_text("F");
    render->add_option("--max-depth", s.maxDepth, "Maximum ray-tree depth, 0 to 64 (default: the scene's render.max_depth)")
        ->check(integerIn(0, kMaxRayDepth))
        ->option_text("D");
    render->add_flag_callback("--no-shadows", [&s] { s.shadows = false; }, "Trace no shadow rays (default: the scene's render.shadows)");
    cli.addChoiceOption(render, "--aa", {"none", "uniform", "adaptive"},
                    [&s](const std::string& mode) { s.aaMode = aaModeNamed(mode); },
                    "Antialiasing: none (pixel centres), uniform or adaptive (default: the scene's render.aa.mode; "
                    "--spp implies uniform, the adaptive settings imply adaptive)");
    render->add_option("--spp", s.spp, "Uniform: samples per pixel, 1 to 4096 (default: the scene's render.aa.spp, else 16)")
        ->check(integerIn(1, kMaxUniformSpp))
        ->option_text("N");
    render->add_option("--threshold", s.threshold,
                       "Adaptive: sRGB difference that refines, in (0, 1] (default: the scene's render.aa.threshold, else 1/32)")
        ->check(numberIn(0.0, 1.0, true))
        ->option_text("T");
    render->add_option("--base-spp", s.baseSpp, "Adaptive: samples of the first pass, 1, 2 or 4 (default: the scene's render.aa.base_spp, else 2)")
        ->check(integerOf({1, 2, 4}))
        ->option_text("B");
    render->add_option("--max-spp", s.maxSpp, "Adaptive: most samples per pixel, a power of 2 (default: the scene's render.aa.max_spp, else 32)")
        ->check(powerOfTwoIn(2, kMaxAdaptiveSpp))
        ->option_text("M");
    render->add_option("--sweep-ups", s.sweepUps,
                       "Adaptive: levels at max_spp for what propagation finds late, 0 to 2 (default: the scene's render.aa.sweep_ups, else 2)")
        ->check(integerIn(0, kMaxSweepUps))
        ->option_text("S");
    render->add_option("--seed", s.seed, "Sample pattern seed for uniform and adaptive antialiasing (default: the scene's render.aa.seed, else 0)")
        ->check(integerIn(0, kMaxSeed))
        ->option_text("N");
    addThreadsOption(render, r.threads, "CPU backend: threads");
    std::string tile;
    render->add_option("--tile", tile,
                       "N: Vulkan backend, tile side in pixels, 8 to 4096, one submit per tile (default: 512). "
                       "K/N: render piece K of N (row bands, 1 <= K <= N; both backends; for farms)")
        ->option_text("N|K/N");
    render->add_option("--crop", r.crop,
                       "Render only the pixels x0 <= x < x1, y0 <= y < y1, each as the full render has it; the file "
                       "records its place for eclair merge (default: the whole image)")
        ->option_text("x0,y0,x1,y1");
    std::string deviceList;
    render->add_option("--devices", deviceList,
                       "Vulkan backend: render on several devices at once, a comma-separated list of indices or names "
                       "(one may repeat: two logical devices on it); each takes row bands from a shared queue (default: the one "
                       "device of --device)")
        ->option_text("LIST");
    render->add_option("--resume", r.resumeDir,
                       "Checkpoint the image into DIR band by band as each is done; run again with the same DIR to "
                       "continue an interrupted render (a folder of another scene or settings is refused; default: no checkpoints)")
        ->option_text("DIR");
    render->add_flag("--validation", r.validation, "Vulkan backend: enable the validation layer, synchronization validation included; any message fails the render");
    render->add_flag("--stats", r.stats, "Also print the BVH (build time, nodes, depth, leaf sizes, SAH cost) and Mrays/s by ray kind");
    render->add_option("--stats-json", r.statsJsonPath,
                       "Write the render's statistics as JSON (docs/stats-schema.md) to PATH, '-' for stdout")
        ->option_text("PATH");
    std::string layerList;
    render->add_option("--aov", layerList,
                       "Extra layers, comma-separated: ambient, diffuse, specular, reflection, refraction, background "
                       "(they sum to the image), depth, normal, albedo, samples; layers of an .exr output, else written beside it as OUT.<layer>.<ext> "
                       "(default: none)")
        ->option_text("LAYERS");
    render->add_flag("-q,--quiet", r.quiet, "No progress, header or summary; errors, --stats and --stats-json still print");

    CompareOptions& c = out.compare;
    CLI::App* compare = cli.addCommand("compare", "Compare two images (.png, .exr, .hdr or .pfm): RMSE, PSNR, largest difference, pixels off by > 1/255");
    compare->add_option("A", c.testedPath, "The image tested")->required();
    compare->add_option("B", c.referencePath, "The reference, of the same size")->required();
    compare->add_option("--diff", c.diffPath,
                        "Write a heat map of the difference to PATH (.png, .exr, .hdr or .pfm): black equal, white the largest")
        ->option_text("PATH");
    compare->add_flag("--as-stored", c.asStored,
                      "Compare the stored values even where the files' transfers differ (a linear PNG against an sRGB one)");
    compare->add_option("--max-rmse", c.maxRmse, "Exit with status 1 when the RMSE is above X (for scripts and CI)")
        ->check(numberAtLeast(0.0))
        ->option_text("X");

    MergeOptions& m = out.merge;
    CLI::App* merge = cli.addCommand("merge", "Put the pieces of a farm render (--crop, --tile K/N; .exr or .pfm) together into the full image");
    merge->add_option("PIECES", m.piecePaths, "The pieces: float .exr files, or .pfm files with their metadata beside them (PIECE.pfm.json)")->required();
    merge->add_option("-o,--output", m.outputPath, "The full image, .png, .exr or .pfm")->required()->option_text("PATH");

    CLI::App* explain = addExplainCommand(cli, out.explain);

    CLI::App* devices = cli.addCommand("devices", "List the Vulkan devices and the automatic choice");
    cli.setExitStatus(kExitStatus);

    if (auto exitCode = cli.parse(argc, argv)) return exitCode;
    if (devices->parsed()) {
        out.command = Command::Devices;
        return std::nullopt;
    }
    if (explain->parsed()) {
        out.command = Command::Explain;
        if (std::string problem = resolveSamplingFlags(out.explain.overrides); !problem.empty()) {
            return cli.usageError(problem, explain);
        }
        return std::nullopt;
    }
    if (compare->parsed()) {
        out.command = Command::Compare;
        return std::nullopt;
    }
    if (merge->parsed()) {
        out.command = Command::Merge;
        return std::nullopt;
    }
    out.command = Command::Render;
    if (std::string problem = parseTileFlag(tile, r); !problem.empty()) return cli.usageError(problem, render);
    if (std::string problem = parseDeviceList(deviceList, r); !problem.empty()) return cli.usageError(problem, render);
    if (!r.resumeDir.empty() && (!r.crop.empty() || r.pieceCount != 0)) {
        return cli.usageError("--resume renders the whole image; it does not combine with --crop or --tile K/N", render);
    }
    if (std::string problem = backendMismatch(*render, r); !problem.empty()) return cli.usageError(problem, render);
    if (std::string problem = resolveSamplingFlags(s); !problem.empty()) return cli.usageError(problem, render);
    if (!layerList.empty()) {
        try {
            r.layers = parseRenderLayers(layerList);
        } catch (const SceneError& e) {
            return cli.usageError(e.what(), render);
        }
        // Pieces, checkpointed bands and several devices carry no layers: refuse, never drop them.
        if (!r.crop.empty() || r.pieceCount != 0 || !r.resumeDir.empty() || !r.devices.empty()) {
            return cli.usageError("--aov renders the layers of one whole image on one device; it does not combine "
                                  "with --crop, --tile K/N, --resume or --devices", render);
        }
    }
    if (r.outputPath.empty()) r.outputPath = defaultOutputPath(r);
    return std::nullopt;
}

}  // namespace eclair
