#include "lab/bench_embree.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <optional>
#include <string_view>

#include <glm/geometric.hpp>

#include "bvh_layout.h"
#include "cli/number_check.h"
#include "cpu/cpu_renderer.h"
#include "io/scene_loader.h"
#include "lab/bench_scenes.h"
#include "lab/embree_tracer.h"
#include "scene/errors.h"
#include "scene/image_compare.h"
#include "gpu_types.h"
#include "path_signature.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

using Clock = std::chrono::steady_clock;

// Best and slowest of the repeats of one timing, in seconds.
struct Timing {
    double best = 1e300, slowest = 0.0;
    void add(double seconds) {
        best = std::min(best, seconds);
        slowest = std::max(slowest, seconds);
    }
};

// Wall-clock and CPU timings of the same runs: on a shared machine only the process's CPU time
// (all its threads, lavapipe's included) stays meaningful.
struct Timings {
    Timing wall, cpu;
    void add(double wallSeconds, double cpuSeconds) {
        wall.add(wallSeconds);
        cpu.add(cpuSeconds);
    }
};

void timeRun(Timings& t, const std::function<void()>& body) {
    const auto start = Clock::now();
    const std::clock_t cpuStart = std::clock();
    body();
    t.add(std::chrono::duration<double>(Clock::now() - start).count(), double(std::clock() - cpuStart) / CLOCKS_PER_SEC);
}

// "Mrays/s (± spread %)" of `rays` over big.best - small.best (small may be empty: 0 s); the
// spread is the repeats' (slowest - best) of both timings over the time difference.
struct Rate {
    double mrays = 0.0, spread = 0.0;
};
Rate rateOf(std::uint64_t rays, const Timing& big, const Timing* small) {
    const double seconds = big.best - (small ? small->best : 0.0);
    if (!(seconds > 0.0)) return {};
    const double spread = (big.slowest - big.best) + (small ? small->slowest - small->best : 0.0);
    return {double(rays) / seconds * 1e-6, spread / seconds};
}
std::string text(const Rate& r) {
    if (r.mrays <= 0.0) return "-";
    char out[48];
    std::snprintf(out, sizeof out, "%.2f (±%.0f %%)", r.mrays, 100.0 * r.spread);
    return out;
}
std::string ratio(const Rate& eclair, const Rate& other) {
    if (eclair.mrays <= 0.0 || other.mrays <= 0.0) return "-";
    char out[24];
    std::snprintf(out, sizeof out, "%.2fx", eclair.mrays / other.mrays);
    return out;
}

std::string imageError(const Image& tested, const Image& reference) {
    const ImageComparison c = compareImages(tested, reference);
    char out[64];
    std::snprintf(out, sizeof out, "%.3f %% > 1/255, max %.2g", 100.0 * c.fractionOver1(), c.maxAbsDiff);
    return out;
}

// Embree's hits and shadow outcomes against the CPU reference's on every `stride`th pixel.
struct SampleCheck {
    long pixels = 0, hitDiffers = 0, triangleDiffers = 0, shadowRays = 0, shadowDiffers = 0;
    double maxRelativeT = 0.0;
};

SampleCheck checkAgainstReference(const CpuRenderer& cpu, const CameraBasis& camera, const EmbreeCameraHits& hits,
                                  const std::vector<std::uint32_t>& blocked, const std::vector<Vec3>& lights,
                                  double offset, int stride) {
    SampleCheck c;
    const cpu::SceneGeometry& geometry = cpu.geometry();
    const Vec3 eye = cpu.scene().camera.from;
    for (std::size_t i = 0; i < hits.t.size(); i += std::size_t(stride)) {
        ++c.pixels;
        const int x = int(i % std::size_t(hits.width)), y = int(i / std::size_t(hits.width));
        const cpu::Ray ray{eye, camera.direction(x + 0.5, y + 0.5)};
        const std::optional<cpu::SurfaceHit> hit = geometry.nearestHit(ray);
        if (hit.has_value() != (hits.t[i] >= 0.0f)) {
            ++c.hitDiffers;
            continue;
        }
        if (!hit) continue;
        if (hit->primitive != gpu::surfaceId(gpu::kPrimitiveTriangle, hits.triangle[i])) {
            ++c.triangleDiffers;
            continue;
        }
        c.maxRelativeT = std::max(c.maxRelativeT, std::abs(double(hits.t[i]) - hit->t) / hit->t);
        const Vec3 n = glm::dot(hit->outwardNormal, ray.direction) > 0.0 ? -hit->outwardNormal : hit->outwardNormal;
        for (std::size_t l = 0; l < lights.size(); ++l) {
            const Vec3 toLight = lights[l] - hit->point;
            const Vec3 d = glm::normalize(toLight);
            if (!(glm::dot(n, d) > 0.0)) continue;
            const Vec3 origin = hit->point + offset * n;
            const Vec3 through = geometry.shadowTransmittance({origin, d}, glm::length(lights[l] - origin));
            const bool cpuBlocked = through == Vec3(0.0);
            ++c.shadowRays;
            if (cpuBlocked != ((blocked[i] >> l & 1u) != 0u)) ++c.shadowDiffers;
        }
    }
    return c;
}

std::string describe(const SampleCheck& c, int stride) {
    char out[200];
    std::snprintf(out, sizeof out,
                  "%ld pixels (1 in %d): %ld hit/miss and %ld triangles differ, max |dt|/t %.1e; %ld shadow rays: "
                  "%ld differ",
                  c.pixels, stride, c.hitDiffers, c.triangleDiffers, c.maxRelativeT, c.shadowRays, c.shadowDiffers);
    return out;
}

// "TRAV:INT:LEAF" -> the builder's settings; throws SceneError naming --bvh on a bad value.
BvhSettings bvhSettingsFrom(const std::string& text) {
    const std::vector<std::string_view> fields = splitFields(text, ':');
    const auto bad = [&] {
        return SceneError("--bvh \"" + text + "\": expected TRAV:INT:LEAF, costs in [0.01, 100] and a leaf size in [1, " +
                          std::to_string(gpu::kBvhMaxLeafSize) + "], e.g. 1:1:8");
    };
    if (fields.size() != 3) throw bad();
    // (A cost read from a field, or -1: out of range, refused.)
    const double trav = wholeNumber(fields[0]).value_or(-1.0), inter = wholeNumber(fields[1]).value_or(-1.0);
    const long long leaf = wholeInteger(fields[2]).value_or(0);
    const auto cost = [](double c) { return c >= 0.01 && c <= 100.0; };
    if (!cost(trav) || !cost(inter) || leaf < 1 || leaf > long(gpu::kBvhMaxLeafSize)) throw bad();
    BvhSettings s;
    s.traversalCost = trav;
    s.intersectionCost = inter;
    s.maxLeafSize = std::uint32_t(leaf);
    return s;
}

Scene sized(const Scene& s, int width, int height, bool shadows) {
    SceneOverrides o;
    o.width = width;
    o.height = height;
    o.maxDepth = 0;
    o.shadows = shadows;
    o.aaMode = AaMode::None;
    return withOverrides(s, o);
}

}  // namespace

int runEmbreeBench(const EmbreeBenchOptions& o) {
    for (const std::string& text : o.bvh) bvhSettingsFrom(text);  // bad settings fail before any work
    Scene loaded = loadScene(o.scene);
    applyOverrides(loaded, o.overrides);
    if (loaded.pointLights.size() > 32) throw SceneError(o.scene + ": bench-embree traces shadow rays to at most 32 point lights");
    const int w = loaded.width, h = loaded.height;
    const Scene cameraSmall = sized(loaded, w, h, false), cameraBig = sized(loaded, 2 * w, 2 * h, false);
    const Scene shadowSmall = sized(loaded, w, h, true), shadowBig = sized(loaded, 2 * w, 2 * h, true);

    // The reference and Embree see the camera-relative scene the reference traces.
    const CpuRenderer cpuSmall(cameraSmall, o.threads), cpuShadowed(shadowSmall, o.threads);
    const Scene& relative = cpuSmall.scene();
    std::vector<Vec3> lights;
    for (const PointLight& l : relative.pointLights) lights.push_back(l.position);
    Vec3 lo(1e300), hi(-1e300);
    for (const Triangle& t : relative.triangles) {
        for (const Vec3& v : t.vertex) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    }
    const double offset = 1e-4 * glm::length(hi - lo);  // shadow-ray origins above the surface
    const Vec3 eye = relative.camera.from;
    const CameraBasis small = cameraBasis(relative.camera, w, h), big = cameraBasis(relative.camera, 2 * w, 2 * h);
    EmbreeTracer embree(relative, o.threads);

    VulkanContext context({.device = o.device});
    GpuRenderer gpu(context);
    const std::string workers = context.info().workerThreads ? std::to_string(*context.info().workerThreads) + " worker threads" : "not lavapipe";
    std::printf("%s%s on %u threads of ours (%s); lavapipe: %s (LP_NUM_THREADS=%s)\n"
                "Scene: %s, %zu triangles, %zu point lights; sizes %dx%d and %dx%d; best of %d, alternated\n\n",
                describeMachineAndDevice(context.info().name, context.info().driver).c_str(), embree.version().c_str(),
                embree.threads(), "camera rays: COHERENT context flag", workers.c_str(),
                std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "unset",
                o.scene.c_str(), loaded.triangles.size(), loaded.pointLights.size(), w, h, 2 * w, 2 * h, o.repeat);
    std::fflush(stdout);

    // Eclair's variants; the first is the one the ratios are of.
    struct EclairVariant {
        GpuRenderOptions options;
        std::string name;
        Timings cameraSmall, cameraBig, shadowBig;
        std::uint64_t shadowRays = 0;
        std::string error;
    };
    std::vector<EclairVariant> variants;
    if (o.coherence.empty() && o.cameraHitsFirst.empty()) {
        variants.emplace_back();
        variants.back().name = "default";
    }
    for (const std::string& split : o.cameraHitsFirst) {
        GpuRenderOptions options;
        options.cameraHitsFirst = split == "always"   ? CameraHitSplit::Always
                                  : split == "sparse" ? CameraHitSplit::WhereSparse
                                                      : CameraHitSplit::Never;
        variants.push_back({options, "camera hits first " + split});
    }
    for (std::uint32_t bits : o.coherence) {
        GpuRenderOptions options;
        options.coherence = bits;
        variants.push_back({options, "coherence " + std::to_string(bits)});
    }
    for (const std::string& text : o.bvh) {
        GpuRenderOptions options;
        options.bvh = bvhSettingsFrom(text);
        variants.push_back({options, "BVH " + text});
    }
    // Warm-up renders, which are also the images checked.
    const RenderResult cpuCamera = cpuSmall.render(), cpuShadow = cpuShadowed.render();
    for (EclairVariant& v : variants) {
        v.error = "camera image " + imageError(gpu.render(cameraSmall, v.options).image, cpuCamera.image) +
                  "; with shadows " + imageError(gpu.render(shadowSmall, v.options).image, cpuShadow.image);
        v.shadowRays = gpu.render(shadowBig, v.options).rays.shadow;
    }

    const EmbreeRayMode modes[] = {EmbreeRayMode::Single, EmbreeRayMode::Packet8};
    struct EmbreeTimings {
        Timings cameraSmall, cameraBig, shadowBig;
        std::uint64_t shadowRays = 0;
        SampleCheck check;
    } embreeTimings[2];
    for (int r = 0; r < o.repeat; ++r) {
        for (EclairVariant& v : variants) {
            for (auto [scene, timings] : {std::pair{&cameraSmall, &v.cameraSmall}, std::pair{&cameraBig, &v.cameraBig},
                                          std::pair{&shadowBig, &v.shadowBig}}) {
                const RenderResult rendered = gpu.render(*scene, v.options);
                timings->add(rendered.renderSeconds, rendered.renderCpuSeconds);
            }
        }
        for (std::size_t m = 0; m < 2; ++m) {
            EmbreeTimings& e = embreeTimings[m];
            timeRun(e.cameraSmall, [&] { embree.traceCamera(small, eye, modes[m]); });
            EmbreeCameraHits hits;
            timeRun(e.cameraBig, [&] { hits = embree.traceCamera(big, eye, modes[m]); });
            timeRun(e.shadowBig, [&] { embree.traceShadows(hits, big, eye, lights, float(offset), modes[m], e.shadowRays); });
        }
    }
    for (std::size_t m = 0; m < 2; ++m) {
        const EmbreeCameraHits hits = embree.traceCamera(small, eye, modes[m]);
        std::uint64_t rays = 0;
        const auto blocked = embree.traceShadows(hits, small, eye, lights, float(offset), modes[m], rays);
        embreeTimings[m].check = checkAgainstReference(cpuSmall, small, hits, blocked, lights, offset, o.sampleStride);
    }

    const std::uint64_t extraCamera = std::uint64_t(4 * w * h) - std::uint64_t(w * h);
    // Camera and shadow rates, wall-clock and per CPU-second. Eclair's shadow time is the shadowed
    // render less the camera-only one, best against best.
    struct Rates {
        Rate cameraWall, cameraCpu, shadowWall, shadowCpu;
    };
    auto difference = [](const Timing& with, const Timing& without) {
        Timing only;
        only.best = with.best - without.best;
        only.slowest = only.best + (with.slowest - with.best) + (without.slowest - without.best);
        return only;
    };
    auto eclairRates = [&](const EclairVariant& v) {
        return Rates{rateOf(extraCamera, v.cameraBig.wall, &v.cameraSmall.wall),
                     rateOf(extraCamera, v.cameraBig.cpu, &v.cameraSmall.cpu),
                     rateOf(v.shadowRays, difference(v.shadowBig.wall, v.cameraBig.wall), nullptr),
                     rateOf(v.shadowRays, difference(v.shadowBig.cpu, v.cameraBig.cpu), nullptr)};
    };
    auto pair = [](const Rate& wall, const Rate& cpu) { return text(wall) + " / " + text(cpu); };
    auto ratios = [](const Rate& eWall, const Rate& eCpu, const Rate& wall, const Rate& cpu) {
        return ratio(eWall, wall) + " / " + ratio(eCpu, cpu);
    };
    const Rates eclair = eclairRates(variants[0]);

    std::printf("| renderer | rays | camera Mrays/s: wall / per CPU-s | shadow Mrays/s: wall / per CPU-s | Eclair (%s) / "
                "this: camera | shadow | error against the CPU reference |\n|---|---|---|---|---|---|---|\n",
                variants[0].name.c_str());
    for (const EclairVariant& v : variants) {
        const Rates r = eclairRates(v);
        std::printf("| Eclair (%s) | whitted.comp, %s | %s | %s | %s | %s | %s |\n", context.info().name.c_str(),
                    v.name.c_str(), pair(r.cameraWall, r.cameraCpu).c_str(), pair(r.shadowWall, r.shadowCpu).c_str(),
                    ratios(eclair.cameraWall, eclair.cameraCpu, r.cameraWall, r.cameraCpu).c_str(),
                    ratios(eclair.shadowWall, eclair.shadowCpu, r.shadowWall, r.shadowCpu).c_str(), v.error.c_str());
    }
    Rates fastest;
    for (std::size_t m = 0; m < 2; ++m) {
        const EmbreeTimings& e = embreeTimings[m];
        const Rates r{rateOf(extraCamera, e.cameraBig.wall, &e.cameraSmall.wall),
                      rateOf(extraCamera, e.cameraBig.cpu, &e.cameraSmall.cpu), rateOf(e.shadowRays, e.shadowBig.wall, nullptr),
                      rateOf(e.shadowRays, e.shadowBig.cpu, nullptr)};
        for (auto [best, rate] : {std::pair{&fastest.cameraWall, r.cameraWall}, std::pair{&fastest.cameraCpu, r.cameraCpu},
                                  std::pair{&fastest.shadowWall, r.shadowWall}, std::pair{&fastest.shadowCpu, r.shadowCpu}}) {
            if (rate.mrays > best->mrays) *best = rate;
        }
        std::printf("| Embree 3 | %s, rtcOccluded%s | %s | %s | %s | %s | %s |\n", embreeModeName(modes[m]).c_str(),
                    m == 0 ? "1" : "8", pair(r.cameraWall, r.cameraCpu).c_str(), pair(r.shadowWall, r.shadowCpu).c_str(),
                    ratios(eclair.cameraWall, eclair.cameraCpu, r.cameraWall, r.cameraCpu).c_str(),
                    ratios(eclair.shadowWall, eclair.shadowCpu, r.shadowWall, r.shadowCpu).c_str(),
                    describe(e.check, o.sampleStride).c_str());
    }
    std::printf("\nEclair / the faster Embree (wall / per CPU-s): camera %s, shadow %s\n",
                ratios(eclair.cameraWall, eclair.cameraCpu, fastest.cameraWall, fastest.cameraCpu).c_str(),
                ratios(eclair.shadowWall, eclair.shadowCpu, fastest.shadowWall, fastest.shadowCpu).c_str());
    std::printf("camera = (rays at %dx%d - rays at %dx%d) / (time at %dx%d - time at %dx%d); shadow = shadow rays at "
                "%dx%d / (Eclair: time of a render with shadows - without; Embree: time of the rtcOccluded pass), "
                "%llu rays for Eclair, %llu for Embree (to every light on the surface's front side); Eclair's time "
                "is RenderResult::renderSeconds (dispatch to readback), Embree's the pass on its threads; per CPU-s: the same runs' process CPU time, every thread's.\n",
                2 * w, 2 * h, w, h, 2 * w, 2 * h, w, h, 2 * w, 2 * h, static_cast<unsigned long long>(variants[0].shadowRays),
                static_cast<unsigned long long>(embreeTimings[1].shadowRays));
    return 0;
}

}  // namespace eclair
