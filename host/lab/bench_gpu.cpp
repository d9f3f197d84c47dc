#include "lab/bench_gpu.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include <glm/geometric.hpp>

#include "cpu/cpu_renderer.h"
#include "io/scene_loader.h"
#include "lab/bench_scenes.h"
#include "scene/image_compare.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/kernel_specialization.h"

namespace eclair {
namespace {

// The fastest and slowest render time of `repeat` renders, and the fastest render.
struct Timed {
    RenderResult best;
    double slowest = 0.0;
    int repeats = 1;
};

Timed timeRenders(GpuRenderer& gpu, const Scene& scene, const GpuRenderOptions& options, int repeat) {
    Timed t{gpu.render(scene, options), 0.0, repeat};
    t.slowest = t.best.renderSeconds;
    for (int i = 1; i < repeat; ++i) {
        RenderResult r = gpu.render(scene, options);
        t.slowest = std::max(t.slowest, r.renderSeconds);
        if (r.renderSeconds < t.best.renderSeconds) t.best = std::move(r);
    }
    return t;
}

// "rays/s (spread)": `rays` over the best time less `base`, and the spread of the repeats as a
// share of it; "-" without rays or without a positive time difference.
std::string rate(std::uint64_t rays, const Timed& t, const Timed* base) {
    const double seconds = t.best.renderSeconds - (base ? base->best.renderSeconds : 0.0);
    if (rays == 0 || !(seconds > 0.0)) return "-";
    const double spread = (t.slowest - t.best.renderSeconds) + (base ? base->slowest - base->best.renderSeconds : 0.0);
    char text[64];
    if (t.repeats < 2) {
        std::snprintf(text, sizeof text, "%.1f (1 render)", double(rays) / seconds * 1e-6);
    } else {
        std::snprintf(text, sizeof text, "%.1f (±%.0f %%)", double(rays) / seconds * 1e-6, 100.0 * spread / seconds);
    }
    return text;
}

// Vulkan vs the CPU reference on the crop x 0..side of pixel centres at the image's centre.
std::string cropError(const Scene& scene, const Image& gpu, int side, unsigned threads) {
    side = std::min({side, scene.width, scene.height});
    const int x0 = (scene.width - side) / 2, y0 = (scene.height - side) / 2;
    const CpuRenderer cpu(scene, threads);
    Image tested(side, side), reference(side, side);
    std::vector<std::thread> workers;
    const unsigned count = std::max(1u, cpu.threads());
    for (unsigned w = 0; w < count; ++w) {
        workers.emplace_back([&, w] {
            Tally tally;
            for (int y = int(w); y < side; y += int(count)) {
                for (int x = 0; x < side; ++x) {
                    reference.at(x, y) = glm::vec3(cpu.tracePixel(x0 + x, y0 + y, tally));
                    tested.at(x, y) = gpu.at(x0 + x, y0 + y);
                }
            }
        });
    }
    for (std::thread& t : workers) t.join();
    const ImageComparison c = compareImages(tested, reference);
    char text[96];
    std::snprintf(text, sizeof text, "%dx%d: %.3f %% > 1/255, max %.2g", side, side, 100.0 * c.fractionOver1(),
                  c.maxAbsDiff);
    return text;
}

// Adaptive antialiasing at its defaults at the first size, the refinement with one sample lane
// per pixel (a dispatch per sample index) beside the device's default lanes: their times, each
// level's refinement time and whether the images are the same bit for bit, as they must be
// (the lanes' sums are added in order through subgroup shuffles; a difference would show a
// device whose lanes do not reconverge where the shader needs them to).
void printAdaptiveLanes(GpuRenderer& gpu, const DeviceInfo& device, const std::vector<Scene>& scenes,
                        const GpuBenchOptions& o) {
    std::printf("\nAdaptive antialiasing (defaults) at %dx%d, tile default: the refinement with 1 sample lane per "
                "pixel and with the default (%u on this device)\n\n"
                "| scene | sample lanes | render ms | levels ms | camera rays | image |\n|---|---|---|---|---|---|\n",
                o.sizes.front().first, o.sizes.front().second, sampleLanesFor({}, device));
    for (const Scene& loaded : scenes) {
        SceneOverrides size;
        size.width = o.sizes.front().first;
        size.height = o.sizes.front().second;
        size.aaMode = AaMode::Adaptive;
        const Scene adaptive = withOverrides(loaded, size);
        const std::string name = std::filesystem::path(loaded.sourcePath).filename().string();
        std::optional<Image> oneLane;
        for (std::optional<std::uint32_t> lanes : {std::optional<std::uint32_t>(1u), std::optional<std::uint32_t>()}) {
            const Timed t = timeRenders(gpu, adaptive, {.sampleLanes = lanes}, o.repeat);
            const std::string levels = levelMilliseconds(t.best);
            std::string image = "-";
            if (!oneLane) {
                oneLane = t.best.image;
            } else {
                image = t.best.image.pixels == oneLane->pixels ? "same as 1 lane" : "DIFFERS from 1 lane";
            }
            std::printf("| %s | %s | %.1f | %s | %llu | %s |\n", name.c_str(), lanes ? "1" : "default",
                        t.best.renderSeconds * 1e3, levels.empty() ? "-" : levels.c_str(),
                        static_cast<unsigned long long>(t.best.rays.camera), image.c_str());
            std::fflush(stdout);
        }
    }
}

}  // namespace

Scene generatedTerrain(std::uint64_t triangles) {
    const auto cells = static_cast<int>(std::ceil(std::sqrt(double(std::max<std::uint64_t>(triangles, 2)) / 2.0)));
    const int n = cells + 1;  // vertices per side
    Scene s;
    s.sourcePath = "terrain-" + std::to_string(std::uint64_t{2} * std::uint64_t(cells) * std::uint64_t(cells)) + " (generated)";
    s.materials = {Material{.name = "ground", .diffuse = Vec3(0.55, 0.6, 0.4)},
                   Material{.name = "mirror", .kd = 0.1, .ks = 0.5, .shininess = 80.0, .kr = 0.8},
                   Material{.name = "glass", .kd = 0.05, .kr = 0.1, .kt = 0.85, .ior = 1.5}};
    const double extent = 20.0, step = extent / cells;
    auto height = [](double x, double z) { return 0.6 * std::sin(0.9 * x) * std::cos(0.7 * z); };
    auto normal = [](double x, double z) {
        const double dx = 0.6 * 0.9 * std::cos(0.9 * x) * std::cos(0.7 * z);
        const double dz = -0.6 * 0.7 * std::sin(0.9 * x) * std::sin(0.7 * z);
        return glm::normalize(Vec3(-dx, 1.0, -dz));
    };
    auto corner = [&](int i, int j) {
        const double x = -extent / 2 + i * step, z = -extent / 2 + j * step;
        return std::pair<Vec3, Vec3>{Vec3(x, height(x, z), z), normal(x, z)};
    };
    s.triangles.reserve(2 * std::size_t(cells) * std::size_t(cells));
    for (int j = 0; j + 1 < n; ++j) {
        for (int i = 0; i + 1 < n; ++i) {
            const auto a = corner(i, j), b = corner(i + 1, j), c = corner(i, j + 1), d = corner(i + 1, j + 1);
            // Counter-clockwise seen from above (+y).
            for (const auto& t : {std::array{a, c, b}, std::array{b, c, d}}) {
                Triangle tri;
                for (std::size_t k = 0; k < 3; ++k) {
                    tri.vertex[k] = t[k].first;
                    tri.normal[k] = t[k].second;
                }
                tri.smooth = true;
                s.triangles.push_back(tri);
            }
        }
    }
    s.spheres = {{Vec3(-2.5, 2.0, 0.0), 1.5, 1}, {Vec3(2.5, 2.0, 1.0), 1.5, 1}, {Vec3(0.0, 1.8, -3.0), 1.2, 2}};
    s.camera = {.from = Vec3(0.0, 7.0, -15.0), .at = Vec3(0.0, 0.5, 0.0), .up = Vec3(0.0, 1.0, 0.0), .fov = 45.0};
    s.pointLights = {{.position = Vec3(-10.0, 20.0, -10.0), .intensity = Vec3(0.9)}};
    s.ambient = Vec3(0.15);
    s.background = Vec3(0.3, 0.4, 0.6);
    s.render.maxDepth = 5;
    return s;
}

int runGpuBench(const GpuBenchOptions& o) {
    const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    VulkanContext context({.device = o.device});
    std::printf("%sCPU reference: %u threads, double precision, on the crop\n"
                "Timings: best of %d renders (± the spread of the repeats); no antialiasing\n\n",
                describeMachineAndDevice(context.info().name, context.info().driver).c_str(), threads, o.repeat);
    GpuRenderer gpu(context);
    std::vector<Scene> scenes;
    for (const std::string& path : o.scenes) scenes.push_back(loadScene(path));
    if (o.generatedTriangles > 0) scenes.push_back(generatedTerrain(o.generatedTriangles));
    std::printf("| scene | triangles | size | tile | coherence | camera Mrays/s | shadow Mrays/s | secondary Mrays/s | "
                "full render ms | GPU vs CPU on the centre crop |\n|---|---|---|---|---|---|---|---|---|---|\n");
    // The modes swept at each tile; nullopt: the renderer's default.
    std::vector<std::optional<std::uint32_t>> modes(o.coherence.begin(), o.coherence.end());
    if (modes.empty()) modes.push_back(std::nullopt);
    for (const Scene& loaded : scenes) {
        const std::string name = std::filesystem::path(loaded.sourcePath).filename().string();
        for (const auto& [width, height] : o.sizes) {
            SceneOverrides size;
            size.width = width;
            size.height = height;
            size.aaMode = AaMode::None;
            const Scene full = withOverrides(loaded, size);
            SceneOverrides primary;
            primary.maxDepth = 0;
            const Scene shadowed = withOverrides(full, primary);
            primary.shadows = false;
            const Scene camera = withOverrides(full, primary);
            for (std::size_t i = 0; i < o.tiles.size(); ++i) {
                for (std::size_t m = 0; m < modes.size(); ++m) {
                    const GpuRenderOptions options{.tileSize = o.tiles[i], .coherence = modes[m]};
                    const Timed c = timeRenders(gpu, camera, options, o.repeat);
                    const Timed s = timeRenders(gpu, shadowed, options, o.repeat);
                    const Timed f = timeRenders(gpu, full, options, o.repeat);
                    const RayCounts& rays = f.best.rays;
                    // The error once per size, on the last row's image (tiles and modes do not
                    // change pixels).
                    const bool last = i + 1 == o.tiles.size() && m + 1 == modes.size();
                    const std::string error = last ? cropError(full, f.best.image, o.crop, threads) : std::string("-");
                    const std::string mode = modes[m] ? std::to_string(*modes[m]) : std::string("default");
                    std::printf("| %s | %zu | %dx%d | %u | %s | %s | %s | %s | %.1f | %s |\n", name.c_str(),
                                loaded.triangles.size(), width, height, o.tiles[i], mode.c_str(),
                                rate(c.best.rays.camera, c, nullptr).c_str(), rate(s.best.rays.shadow, s, &c).c_str(),
                                rate(rays.reflected + rays.refracted, f, &s).c_str(), f.best.renderSeconds * 1e3,
                                error.c_str());
                    std::fflush(stdout);
                }
            }
        }
    }
    std::printf("\ncamera = camera rays / the time of a render with max depth 0 and no shadows; shadow = "
                "shadow rays / (time with shadows - that); secondary = reflected and refracted rays / (full "
                "Whitted time - time at depth 0), their own shadow rays included. Error: share of the crop's "
                "pixels differing by more than 1/255 in linear float, and the largest difference.\n");
    printAdaptiveLanes(gpu, context.info(), scenes, o);
    return 0;
}

}  // namespace eclair
