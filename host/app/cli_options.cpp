#include "app/cli_options.h"

#include <filesystem>
#include <map>

#include <CLI/CLI.hpp>

#include "scene/antialiasing.h"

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
    // The overrides are checked with the scene they change (sceneProblem): a bad value exits 1.
    SceneOverrides& s = r.overrides;
    render->add_option("--width", s.width, "Image width in pixels, 1 to 16384 (overrides image.width)");
    render->add_option("--height", s.height, "Image height in pixels, 1 to 16384 (overrides image.height)");
    render->add_option("--max-depth", s.maxDepth, "Maximum ray-tree depth, 0 to 64 (overrides render.max_depth)");
    render->add_option("--threads", r.threads, "CPU backend threads (default: all)")->check(CLI::Range(0u, 1024u));
    render->add_option("--tile", r.tileSize, "Vulkan tile side in pixels, one submit per tile (default: 128 on CPU devices, 512 on GPUs)")->check(CLI::Range(8u, 4096u));
    render->add_option_function<std::string>("--aa", [&s](const std::string& mode) { s.aaMode = aaModeNamed(mode); },
                                             "Antialiasing: none (pixel centres), uniform or adaptive (overrides render.aa.mode)")
        ->check(CLI::IsMember({"none", "uniform", "adaptive"}));
    render->add_option("--spp", s.spp, "Uniform: samples per pixel (overrides render.aa.spp)");
    render->add_option("--threshold", s.threshold, "Adaptive: sRGB difference that refines, in (0, 1] (overrides render.aa.threshold)");
    render->add_option("--base-spp", s.baseSpp, "Adaptive: samples of the first pass, 1, 2 or 4 (overrides render.aa.base_spp)");
    render->add_option("--sweep-ups", s.sweepUps, "Adaptive: levels at max_spp for what propagation finds late, 0 to 2 (overrides render.aa.sweep_ups)");
    render->add_option("--max-spp", s.maxSpp, "Adaptive: most samples per pixel, a power of 2 (overrides render.aa.max_spp)");
    render->add_flag_callback("--no-shadows", [&s] { s.shadows = false; }, "Trace no shadow rays (overrides render.shadows)");
    render->add_flag("--stats", r.stats, "Print BVH statistics (build time, nodes, depth, leaf sizes, SAH cost) and rays per second by kind");
    render->add_flag("--validation", r.validation, "Enable the Vulkan validation layer; any message fails the render");
    render->add_flag("-q,--quiet", r.quiet, "Print nothing but errors");

    CLI::App* devices = app.add_subcommand("devices", "List the Vulkan devices and the automatic choice");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    out.command = devices->parsed() ? Command::Devices : Command::Render;
    if (out.command == Command::Render && r.outputPath.empty()) {
        r.outputPath = std::filesystem::path(r.scenePath).stem().string() + ".png";
    }
    return std::nullopt;
}

}  // namespace eclair
