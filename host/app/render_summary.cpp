#include "app/render_summary.h"

#include "scene/antialiasing.h"
#include "scene/scene_features.h"

namespace eclair {
namespace {

const char* backendName(Backend backend) { return backend == Backend::Vulkan ? "vulkan" : "cpu"; }

unsigned long long count(std::uint64_t n) { return static_cast<unsigned long long>(n); }

}  // namespace

std::string describeAntialiasing(const Antialiasing& aa, const RenderResult& r) {
    char text[256];
    switch (aa.mode) {
    case AaMode::None: return "none (one ray through each pixel centre)";
    case AaMode::Uniform:
        std::snprintf(text, sizeof text, "uniform, %d samples per pixel", aa.spp);
        return text;
    case AaMode::Adaptive: {
        std::snprintf(text, sizeof text, "adaptive, base %d spp, up to %d, threshold %.4g; pixels refined by level:",
                      aa.baseSpp, aa.maxSpp, aa.threshold);
        std::string out = text;
        for (std::size_t k = 0; k < r.adaptiveLevelPixels.size(); ++k) {
            const bool sweepUp = int(k) + 1 > adaptiveLevels(aa) - aa.sweepUps;
            std::snprintf(text, sizeof text, " %d spp%s %llu", adaptiveTarget(aa, int(k) + 1), sweepUp ? " (sweep-up)" : "",
                          count(r.adaptiveLevelPixels[k]));
            out += text;
            if (k < r.adaptiveLevelSeconds.size()) {
                std::snprintf(text, sizeof text, " (%.1f ms)", r.adaptiveLevelSeconds[k] * 1e3);
                out += text;
            }
        }
        std::snprintf(text, sizeof text, "; %llu dense blocks", count(r.adaptiveDenseBlocks));
        out += text;
        if (r.adaptiveThinFeaturePixels > 0) {
            std::snprintf(text, sizeof text, "; %llu thin-feature pixels", count(r.adaptiveThinFeaturePixels));
            out += text;
        }
        if (r.adaptiveDetectSeconds >= 0.0) {
            std::snprintf(text, sizeof text, "; detection and lists %.1f ms", r.adaptiveDetectSeconds * 1e3);
            out += text;
        }
        return out;
    }
    }
    return "?";
}

void printHeader(std::FILE* out, const RenderOptions& o, const Scene& scene, const RenderDevice& device) {
    std::fprintf(out, "eclair: %s -> %s\n", scene.sourcePath.c_str(), o.outputPath.c_str());
    std::fprintf(out, "  device      %s [%s]\n", device.name.c_str(), backendName(device.backend));
    std::fflush(out);
}

void printStats(std::FILE* out, const RenderResult& r) {
    const BvhStats& b = r.bvh;
    std::fprintf(out,
                 "  bvh         built in %.1f ms: %zu nodes, %zu leaves, depth %d, leaf size mean %.2f max %u, "
                 "SAH cost %.2f\n",
                 b.buildMilliseconds, b.nodes, b.leaves, b.depth, b.meanLeafSize, b.maxLeafSize, b.sahCost);
    const RayCounts& c = r.rays;
    const double s = r.renderSeconds;
    std::fprintf(out,
                 "  Mrays/s     camera %.2f, shadow %.2f, reflected %.2f, refracted %.2f (each kind's count "
                 "over the whole render time)\n",
                 mraysPerSecond(c.camera, s), mraysPerSecond(c.shadow, s), mraysPerSecond(c.reflected, s),
                 mraysPerSecond(c.refracted, s));
}

void printSummary(std::FILE* out, const RenderReport& report) {
    const Scene& scene = report.scene;
    const RenderResult& r = report.result;
    const RenderTimes& t = report.times;
    const RayCounts& c = r.rays;
    std::fprintf(out, "  resolution  %dx%d, max depth %d\n", scene.width, scene.height, scene.render.maxDepth);
    std::fprintf(out, "  features    %s\n", deriveFeatures(scene).describe().c_str());
    std::fprintf(out, "  antialias   %s\n", describeAntialiasing(scene.render.aa, r).c_str());
    std::fprintf(out, "  geometry    %zu spheres, %zu triangles, %zu cones, %zu planes; %zu materials\n",
                 scene.spheres.size(), scene.triangles.size(), scene.cones.size(), scene.planes.size(),
                 scene.materials.size());
    std::fprintf(out, "  time        load %.3f s, setup %.3f s, render %.3f s, write %.3f s, total %.3f s\n", t.load,
                 t.setup, t.render, t.write, t.total);
    std::fprintf(out, "  rays        camera %llu, shadow %llu, reflected %llu, refracted %llu\n", count(c.camera),
                 count(c.shadow), count(c.reflected), count(c.refracted));
    std::fprintf(out, "  throughput  %.2f Mrays/s (%llu rays in the render time)\n", mraysPerSecond(c.total(), t.render),
                 count(c.total()));
}

}  // namespace eclair
