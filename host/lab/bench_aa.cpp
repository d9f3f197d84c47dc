#include "lab/bench_aa.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string_view>
#include <sstream>

#include "cli/number_check.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "io/text_file.h"
#include "lab/bench_aa_povray.h"
#include "lab/bench_scenes.h"
#include "lab/loglog_plot.h"
#include "scene/antialiasing.h"
#include "scene/errors.h"
#include "scene/scene_overrides.h"
#include "scene/srgb.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

double srgb(double c) { return linearToSrgb(std::clamp(c, 0.0, 1.0)); }

// Errors of `test` against `reference`: RMSE of the linear values; on sRGB-encoded values, PSNR,
// the largest channel difference and the share of pixels with a channel off by more than 1/255.
struct ErrorMetrics {
    double rmse = 0, psnr = 0, maxError = 0, fractionOver1 = 0;
};

ErrorMetrics measure(const Image& test, const Image& reference) {
    ErrorMetrics m;
    double linear = 0, encoded = 0;
    long over = 0;
    for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
        double worst = 0;
        for (int c = 0; c < 3; ++c) {
            double d = double(test.pixels[i][c]) - double(reference.pixels[i][c]);
            linear += d * d;
            double e = srgb(test.pixels[i][c]) - srgb(reference.pixels[i][c]);
            encoded += e * e;
            worst = std::max(worst, std::abs(e));
        }
        m.maxError = std::max(m.maxError, worst);
        over += worst > 1.0 / 255.0;
    }
    const double n = 3.0 * double(reference.pixels.size());
    m.rmse = std::sqrt(linear / n);
    m.psnr = encoded > 0 ? 10.0 * std::log10(n / encoded) : 999.0;
    m.fractionOver1 = double(over) / double(reference.pixels.size());
    return m;
}

struct Run {
    std::string mode, setting;
    Antialiasing aa;
    std::optional<std::uint32_t> sampleLanes;  // GpuRenderOptions::sampleLanes; unset: the renderer's default
};

struct Row {
    Run run;
    double ms = 0, detectMs = -1, meanSpp = 0;
    std::uint64_t cameraRays = 0, totalRays = 0;
    double listedFraction = -1;  // adaptive: share of the pixels the base pass listed
    ErrorMetrics error;
    std::string levelMs;  // adaptive, where the device times compute: each level's refinement, "63.1/12.7/..."
};

Run adaptiveRun(int base, int inverse, int maxSpp, int sweepUps, bool dense = true, bool stepped = true, bool thin = true) {
    Antialiasing aa;
    aa.mode = AaMode::Adaptive;
    aa.baseSpp = base;
    aa.threshold = 1.0 / inverse;
    aa.maxSpp = maxSpp;
    aa.sweepUps = sweepUps;
    aa.denseBlocks = dense;
    aa.steppedRefinement = stepped;
    aa.thinFeatures = thin;
    return {"adaptive", "base " + std::to_string(base) + ", t=1/" + std::to_string(inverse) + ", max " + std::to_string(maxSpp) +
                            ", sweep " + std::to_string(sweepUps) + (dense ? "" : ", dense off") + (stepped ? "" : ", steps off") +
                            (thin ? "" : ", thin off"), aa};
}

// "BASE:INVERSE:MAX[:SWEEP[:DENSE[:LANES[:STEP[:THIN]]]]]" -> an adaptive run; throws SceneError
// naming the option on a bad value.
Run parseAdaptiveSetting(const std::string& text) {
    // Three to eight whole integers, each in [0, 2^20] (then antialiasingProblem's own ranges);
    // the fifth, DENSE, is 0 or 1; the sixth, LANES, 1 to 64 (the device decides which it takes);
    // the seventh, STEP (stepped refinement), 0 or 1; the eighth, THIN (thin features), 0 or 1.
    std::vector<int> fields;
    for (const std::string_view field : splitFields(text, ':')) {
        const std::optional<long long> v = wholeInteger(field);
        fields.push_back(v && *v >= 0 && *v <= (1 << 20) ? int(*v) : -1);
    }
    const bool valid = fields.size() >= 3 && fields.size() <= 8 && std::ranges::find(fields, -1) == fields.end();
    if (!valid || fields[1] < 1 || (fields.size() >= 5 && fields[4] > 1) || (fields.size() >= 6 && (fields[5] < 1 || fields[5] > 64)) ||
        (fields.size() >= 7 && fields[6] > 1) || (fields.size() == 8 && fields[7] > 1)) {
        throw SceneError("--adaptive \"" + text + "\": expected BASE:INVERSE:MAX[:SWEEP[:DENSE[:LANES[:STEP[:THIN]]]]], integers, "
                         "INVERSE in [1, 1048576], DENSE 0 or 1, LANES 1 to 64, STEP 0 or 1, THIN 0 or 1, e.g. 2:32:32:2 "
                         "(threshold 1/32), 2:32:32:2:0 (dense blocks off), 2:32:32:2:1:1 (one sample lane per pixel), "
                         "2:32:32:2:1:8:0 (stepped refinement off) or 2:32:32:2:1:8:1:0 (thin features off)");
    }
    const int base = fields[0], inverse = fields[1], maxSpp = fields[2];
    const int sweepUps = fields.size() >= 4 ? fields[3] : Antialiasing{}.sweepUps;
    const bool dense = fields.size() >= 5 ? fields[4] == 1 : Antialiasing{}.denseBlocks;
    const bool stepped = fields.size() >= 7 ? fields[6] == 1 : Antialiasing{}.steppedRefinement;
    const bool thin = fields.size() == 8 ? fields[7] == 1 : Antialiasing{}.thinFeatures;
    Run run = adaptiveRun(base, inverse, maxSpp, sweepUps, dense, stepped, thin);
    if (fields.size() >= 6) {
        run.sampleLanes = std::uint32_t(fields[5]);
        run.setting += ", lanes " + std::to_string(fields[5]);
    }
    if (const std::string problem = antialiasingProblem(run.aa); !problem.empty()) {
        throw SceneError("--adaptive \"" + text + "\": " + problem);
    }
    return run;
}

// An adaptive run's family: the settings a threshold sweep keeps ("adaptive b2 m32 s0").
std::string familyOf(const Run& run) {
    return "adaptive b" + std::to_string(run.aa.baseSpp) + " m" + std::to_string(run.aa.maxSpp) + " s" +
           std::to_string(run.aa.sweepUps) + (run.aa.denseBlocks ? "" : " nd") + (run.aa.steppedRefinement ? "" : " ns") +
           (run.aa.thinFeatures ? "" : " nt") + (run.sampleLanes ? " l" + std::to_string(*run.sampleLanes) : "");
}

std::vector<Run> sweep(const std::vector<std::string>& adaptive, std::vector<int> uniformSpp) {
    std::vector<Run> runs;
    runs.push_back({"none", "centre", Antialiasing{}});
    if (std::find(uniformSpp.begin(), uniformSpp.end(), 16) == uniformSpp.end()) uniformSpp.push_back(16);
    std::sort(uniformSpp.begin(), uniformSpp.end());
    for (int spp : uniformSpp) {
        Antialiasing aa;
        aa.mode = AaMode::Uniform;
        aa.spp = spp;
        runs.push_back({"uniform", std::to_string(spp) + " spp", aa});
    }
    struct Setting {
        int base, inverse, maxSpp, sweepUps;
    };
    if (!adaptive.empty()) {
        for (const std::string& text : adaptive) runs.push_back(parseAdaptiveSetting(text));
        return runs;
    }
    // Base 2 up to 32 without sweep-ups over thresholds (the cheapest curve), the default (2
    // sweep-ups) over thresholds, and base 1 and base 4 for comparison.
    for (Setting s : {Setting{2, 8, 32, 0}, {2, 16, 32, 0}, {2, 24, 32, 0}, {2, 32, 32, 0}, {2, 64, 32, 0}, {2, 16, 32, 2},
                      {2, 32, 32, 2}, {2, 64, 32, 2}, {1, 32, 32, 2}, {4, 32, 64, 2}}) {
        runs.push_back(adaptiveRun(s.base, s.inverse, s.maxSpp, s.sweepUps));
    }
    runs.push_back(adaptiveRun(2, 32, 32, 2, false));  // the default without dense blocks
    return runs;
}

// The reference: the mean of two independent uniform renders (different sample scrambles);
// half their RMS difference estimates its own error. Cached by the scene text and settings.
Image referenceFor(GpuRenderer& gpu, const Scene& scene, const std::string& path, const AaBenchOptions& o,
                   double& referenceRmse) {
    const std::string text = readTextFile(path, "scene file");
    std::ostringstream key;
    key << std::hex << std::hash<std::string>{}(text) << "-" << std::dec << scene.width << "x" << scene.height << "-"
        << o.referenceSpp << "spp-v1";
    const fs::path cacheDir = o.cacheDir.empty() ? fs::path(o.outDir) / "cache" : fs::path(o.cacheDir);
    fs::create_directories(cacheDir);
    std::array<Image, 2> halves;
    for (int k = 0; k < 2; ++k) {
        const fs::path file = cacheDir / (fs::path(path).stem().string() + "-" + key.str() + "-" + char('a' + k) + ".pfm");
        if (fs::exists(file)) {
            // Trusted only when it is a readable PFM of the scene's size with finite pixels.
            std::string problem;
            try {
                Image cached = readPfm(file.string());
                const bool finite = std::all_of(cached.pixels.begin(), cached.pixels.end(), [](const auto& p) {
                    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
                });
                if (cached.width != scene.width || cached.height != scene.height) {
                    problem = std::to_string(cached.width) + "x" + std::to_string(cached.height) + " instead of " +
                              std::to_string(scene.width) + "x" + std::to_string(scene.height);
                } else if (!finite) {
                    problem = "pixels that are not finite";
                } else {
                    halves[std::size_t(k)] = std::move(cached);
                    continue;
                }
            } catch (const SceneError& e) {
                problem = e.what();
            }
            std::fprintf(stderr, "bench-aa: note: ignoring the cached reference %s (%s); rendering it again\n",
                         file.string().c_str(), problem.c_str());
        }
        SceneOverrides uniform;
        uniform.aaMode = AaMode::Uniform;
        uniform.spp = o.referenceSpp;
        uniform.seed = 1000u + std::uint32_t(k);
        const Scene s = withOverrides(scene, uniform);
        std::fprintf(stderr, "bench-aa: rendering the reference for %s (%d spp, half %d of 2)\n", path.c_str(),
                     o.referenceSpp, k + 1);
        halves[std::size_t(k)] = gpu.render(s).image;
        writeImage(file.string(), halves[std::size_t(k)]);
    }
    Image mean(scene.width, scene.height);
    for (std::size_t i = 0; i < mean.pixels.size(); ++i) mean.pixels[i] = 0.5f * (halves[0].pixels[i] + halves[1].pixels[i]);
    referenceRmse = measure(halves[0], halves[1]).rmse / 2.0;  // sqrt(MSE(A, B) / 4)
    return mean;
}

// The cost at which the adaptive curve reaches `rmse`: the points sorted by cost, the first
// segment that crosses it, interpolated log-log; < 0 when no point reaches it.
double costAtError(std::vector<std::pair<double, double>> costError, double rmse) {
    std::sort(costError.begin(), costError.end());
    for (std::size_t i = 0; i < costError.size(); ++i) {
        if (costError[i].second > rmse) continue;
        if (i == 0) return costError[0].first;
        auto [c0, e0] = costError[i - 1];
        auto [c1, e1] = costError[i];
        if (!(e0 > e1)) return c1;
        double f = (std::log(e0) - std::log(rmse)) / (std::log(e0) - std::log(e1));
        return std::exp(std::log(c0) + f * (std::log(c1) - std::log(c0)));
    }
    return -1.0;
}

std::string fixed(double v, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}
std::string general(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

}  // namespace

int runAaBench(const AaBenchOptions& o) {
    const std::vector<Run> runs = sweep(o.adaptive, o.uniform);  // bad settings fail before any rendering
    VulkanContext context({.device = o.device});
    GpuRenderer gpu(context);
    fs::create_directories(o.outDir);
    std::ofstream csv(fs::path(o.outDir) / "aa-report.csv");
    csv << "scene,mode,setting,mean_spp,camera_rays,total_rays,ms,detect_ms,rmse,psnr_srgb,max_error_srgb,pct_over_1_255,"
           "pct_listed_by_base,mrays_per_s,level_ms\n";
    std::ostringstream corpus;  // one line per scene: the default against uniform 16
    std::ostringstream md;
    md << "Machine: " << describeMachine() << "; Vulkan device: " << context.info().name << " ("
       << context.info().driver << "); " << o.width << "x" << o.height << "; times are the best of " << o.repeat
       << " renders.\n";

    for (const std::string& path : o.scenes) {
        SceneOverrides size;
        size.width = o.width;
        size.height = o.height;
        const Scene scene = withOverrides(loadScene(path), size);
        double referenceRmse = 0;
        const Image reference = referenceFor(gpu, scene, path, o, referenceRmse);
        const std::string name = fs::path(path).stem().string();
        md << "\n### " << name << "\n\nReference: mean of two uniform " << o.referenceSpp
           << "-spp renders (" << 2 * o.referenceSpp << " spp); its estimated RMSE " << general(referenceRmse)
           << ".\n\n| mode | setting | mean spp | camera rays | total rays | ms | Mrays/s | listed by base | detect ms | levels ms | RMSE | PSNR dB | max err | > 1/255 |\n"
           << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        // Each setting's scene and options; then the repeats, each a round over every setting, so
        // that a machine that slows down or speeds up during the runs charges every row alike
        // (renders of one setting back to back would put a drift into the ratios).
        std::vector<Scene> scenes;
        std::vector<GpuRenderOptions> optionsOf;
        for (const Run& run : runs) {
            SceneOverrides antialiasing;
            antialiasing.setAntialiasing(run.aa);
            Scene s = withOverrides(scene, antialiasing);
            s.render.aa.denseBlocks = run.aa.denseBlocks;  // not scene or command-line settings
            s.render.aa.steppedRefinement = run.aa.steppedRefinement;
            s.render.aa.thinFeatures = run.aa.thinFeatures;
            scenes.push_back(std::move(s));
            optionsOf.push_back({.sampleLanes = run.sampleLanes});
        }
        std::vector<RenderResult> bests(runs.size());
        for (int repeat = 0; repeat < o.repeat; ++repeat) {
            for (std::size_t i = 0; i < runs.size(); ++i) {
                RenderResult r = gpu.render(scenes[i], optionsOf[i]);
                if (repeat == 0 || r.renderSeconds < bests[i].renderSeconds) bests[i] = std::move(r);
            }
        }
        std::vector<Row> rows;
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const Run& run = runs[i];
            const Scene& s = scenes[i];
            const RenderResult& best = bests[i];
            const double pixels = double(s.width) * double(s.height);
            Row row{run, best.renderSeconds * 1e3, best.adaptiveDetectSeconds * 1e3, double(best.rays.camera) / pixels,
                    best.rays.camera, best.rays.total(),
                    best.adaptiveLevelPixels.empty() ? -1.0 : double(best.adaptiveLevelPixels[0]) / pixels,
                    measure(best.image, reference), levelMilliseconds(best)};
            const double mrays = double(row.totalRays) / (row.ms * 1e3);
            rows.push_back(row);
            csv << name << "," << run.mode << ",\"" << run.setting << "\"," << row.meanSpp << "," << row.cameraRays << ","
                << row.totalRays << "," << row.ms << "," << (row.detectMs >= 0 ? fixed(row.detectMs, 2) : "") << ","
                << row.error.rmse << "," << row.error.psnr << "," << row.error.maxError << ","
                << 100.0 * row.error.fractionOver1 << "," << (row.listedFraction >= 0 ? fixed(100.0 * row.listedFraction, 2) : "")
                << "," << mrays << "," << row.levelMs << "\n";
            md << "| " << run.mode << " | " << run.setting << " | " << fixed(row.meanSpp, 2) << " | " << row.cameraRays
               << " | " << row.totalRays << " | " << fixed(row.ms, 1) << " | " << fixed(mrays, 2) << " | "
               << (row.listedFraction >= 0 ? fixed(100.0 * row.listedFraction, 1) + " %" : "-") << " | "
               << (row.detectMs >= 0 ? fixed(row.detectMs, 2) : "-") << " | " << (row.levelMs.empty() ? "-" : row.levelMs)
               << " | " << general(row.error.rmse) << " | "
               << fixed(row.error.psnr, 1) << " | " << fixed(row.error.maxError, 3) << " | "
               << fixed(100.0 * row.error.fractionOver1, 2) << " % |\n";
            const std::string levels = row.levelMs.empty() ? "" : " (levels " + row.levelMs + " ms)";
            std::fprintf(stderr, "bench-aa: %s %s %s: %.1f ms%s, RMSE %.3g\n", name.c_str(), run.mode.c_str(),
                         run.setting.c_str(), row.ms, levels.c_str(), row.error.rmse);
        }

        // The targets: adaptive against uniform 16 spp.
        const Row* u16 = nullptr;
        for (const Row& r : rows) {
            if (r.run.mode == "uniform" && r.run.aa.spp == 16) u16 = &r;
        }
        const Row* cheapest = nullptr;  // adaptive with RMSE <= uniform 16's, fewest camera rays
        const Row* defaults = nullptr;  // adaptive at the default settings
        const Row* withoutDense = nullptr;  // the same without dense blocks (the default before them)
        for (const Row& r : rows) {
            if (r.run.mode != "adaptive") continue;
            const Antialiasing d{};
            if (r.run.aa.threshold == d.threshold && r.run.aa.maxSpp == d.maxSpp && r.run.aa.baseSpp == d.baseSpp &&
                r.run.aa.sweepUps == d.sweepUps && r.run.aa.steppedRefinement && r.run.aa.thinFeatures && !r.run.sampleLanes) {
                (r.run.aa.denseBlocks ? defaults : withoutDense) = &r;
            }
            if (r.error.rmse <= u16->error.rmse * (1.0 + 1e-9) && (!cheapest || r.cameraRays < cheapest->cameraRays)) cheapest = &r;
        }
        md << "\n";
        // Equal error along each adaptive family's threshold sweep (same base_spp, max_spp and
        // sweep_ups), interpolated log-log between its points.
        std::vector<std::string> families;
        for (const Row& r : rows) {
            if (r.run.mode == "adaptive" && std::find(families.begin(), families.end(), familyOf(r.run)) == families.end()) {
                families.push_back(familyOf(r.run));
            }
        }
        for (const std::string& f : families) {
            std::vector<std::pair<double, double>> raysCurve, timeCurve;
            for (const Row& r : rows) {
                if (r.run.mode != "adaptive" || familyOf(r.run) != f) continue;
                raysCurve.push_back({double(r.cameraRays), r.error.rmse});
                timeCurve.push_back({r.ms, r.error.rmse});
            }
            if (raysCurve.size() < 2) continue;
            const double raysAt = costAtError(raysCurve, u16->error.rmse), msAt = costAtError(timeCurve, u16->error.rmse);
            if (raysAt > 0 && msAt > 0) {
                md << "- Equal error along the " << f << " sweep (interpolated log-log): uniform 16 spp's RMSE with "
                   << fixed(raysAt / double(u16->cameraRays), 3) << " of its camera rays (target <= 0.333) and "
                   << fixed(msAt / u16->ms, 3) << " of its time (target <= 0.5).\n";
            } else {
                md << "- Equal error along the " << f << " sweep: no point reaches uniform 16 spp's RMSE.\n";
            }
        }
        if (cheapest) {
            md << "- Cheapest sweep point at or below that error: adaptive " << cheapest->run.setting << " ("
               << general(cheapest->error.rmse) << " <= " << general(u16->error.rmse) << "), with "
               << fixed(double(cheapest->cameraRays) / double(u16->cameraRays), 3) << " of its camera rays (target <= 0.333), "
               << fixed(double(cheapest->totalRays) / double(u16->totalRays), 3) << " of its total rays and "
               << fixed(cheapest->ms / u16->ms, 3) << " of its time (target <= 0.5).\n";
        } else {
            md << "- Equal error: no adaptive setting reached uniform 16 spp's RMSE (" << general(u16->error.rmse) << ").\n";
        }
        if (defaults) {
            md << "- Default adaptive (" << defaults->run.setting << "): max error " << fixed(defaults->error.maxError, 3)
               << " against uniform 16 spp's " << fixed(u16->error.maxError, 3) << " (target: no worse); detection and lists "
               << fixed(defaults->detectMs, 2) << " ms of " << fixed(defaults->ms, 1) << " ms = "
               << fixed(100.0 * defaults->detectMs / defaults->ms, 2) << " % (target <= 10 %).\n";
        }

        corpus << "| " << name << " | " << fixed(u16->ms, 0) << " | ";
        for (const Row* r : {defaults, withoutDense}) {
            if (!r) {
                corpus << "- | - | ";
                continue;
            }
            corpus << fixed(r->ms / u16->ms, 2) << " (" << fixed(100.0 * r->listedFraction, 0) << " % listed) | "
                   << fixed(r->error.rmse / u16->error.rmse, 2) << ", max " << fixed(r->error.maxError, 3) << " | ";
        }
        corpus << fixed(u16->error.maxError, 3) << " |\n";
        if (!o.povrayDir.empty()) {
            const fs::path pov = fs::path(o.povrayDir) / (name + ".pov");
            std::string why;
            std::vector<PovrayAaPoint> curve;
            if (!fs::exists(pov)) {
                why = "no " + pov.string();
            } else {
                const fs::path cacheDir = o.cacheDir.empty() ? fs::path(o.outDir) / "cache" : fs::path(o.cacheDir);
                curve = povrayAaCurve(pov.string(), scene.width, scene.height, cacheDir.string(), why);
            }
            if (curve.empty()) {
                md << "\nPOV-Ray's curve skipped: " << why << ".\n";
            } else {
                md << "\nPOV-Ray 3.7 on " << pov.string() << " (+WT2), against its own reference (+AM1 +A0.0 +R9, 81 "
                   << "jittered samples a pixel); linear 16-bit PNG values, so its RMSE compares with POV-Ray's rows only:\n\n"
                   << "| POV-Ray setting | trace s | RMSE | max err (linear) |\n|---|---|---|---|\n";
                for (const PovrayAaPoint& p : curve) {
                    md << "| " << p.setting << " | " << fixed(p.seconds, 3) << " | " << general(p.rmse) << " | "
                       << fixed(p.maxError, 3) << " |\n";
                    csv << name << ",povray,\"" << p.setting << "\",,,," << p.seconds * 1e3 << ",," << p.rmse << ",,"
                        << p.maxError << ",,,\n";
                }
            }
        }

        // The plot: error against time and against total rays, one curve per mode, adaptive split
        // into its families so that each curve is one threshold sweep.
        auto family = [](const Run& run) { return run.mode == "adaptive" ? familyOf(run) : run.mode; };
        auto series = [&](const std::string& label, glm::vec3 colour, bool byTime) {
            PlotSeries s{label, colour, {}};
            std::vector<const Row*> picked;
            for (const Row& r : rows) {
                if (family(r.run) == label) picked.push_back(&r);
            }
            std::sort(picked.begin(), picked.end(), [](const Row* a, const Row* b) { return a->totalRays < b->totalRays; });
            for (const Row* r : picked) s.points.push_back({byTime ? r->ms : double(r->totalRays), r->error.rmse});
            return s;
        };
        std::vector<PlotPanel> panels;
        for (bool byTime : {true, false}) {
            PlotPanel p{name + (byTime ? ": RMSE vs time" : ": RMSE vs rays"), byTime ? "render ms" : "total rays", "RMSE", {}};
            p.series.push_back(series("uniform", {0.12f, 0.38f, 0.75f}, byTime));
            const glm::vec3 palette[] = {{0.9f, 0.45f, 0.1f}, {0.75f, 0.15f, 0.15f}, {0.2f, 0.6f, 0.25f}, {0.55f, 0.3f, 0.7f}};
            for (std::size_t i = 0; i < families.size(); ++i) p.series.push_back(series(families[i], palette[i % 4], byTime));
            p.series.push_back(series("none", {0.4f, 0.4f, 0.4f}, byTime));
            panels.push_back(p);
        }
        writeImage((fs::path(o.outDir) / (name + ".png")).string(), plotLogLog(panels));
    }
    md << "\n### The default against uniform 16 spp, per scene\n\nTime and RMSE as ratios to uniform 16 spp's, "
       << "side by side in this run (listed: the pixels the base pass lists); max: largest sRGB channel error.\n\n"
       << "| scene | uniform 16 ms | default: time | default: RMSE | dense blocks off: time | dense blocks off: RMSE | "
          "uniform 16 max err |\n|---|---|---|---|---|---|---|\n"
       << corpus.str();
    std::ofstream(fs::path(o.outDir) / "aa-report.md") << md.str();
    std::printf("%s", md.str().c_str());
    std::printf("\nWrote %s/aa-report.csv, aa-report.md and one PNG per scene.\n", o.outDir.c_str());
    return 0;
}

}  // namespace eclair
