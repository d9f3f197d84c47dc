#include "app/render_stats_json.h"

#include <cstdio>
#include <sstream>

#include "cli/build_version.h"
#include "io/image_io.h"
#include "scene/antialiasing.h"
#include "scene/scene_features.h"

namespace eclair {
namespace {

using json = nlohmann::ordered_json;

json nullIfEmpty(const std::string& text) { return text.empty() ? json(nullptr) : json(text); }

std::vector<std::string> featureNames(const Scene& scene) {
    const std::string described = deriveFeatures(scene).describe();
    std::vector<std::string> names;
    std::istringstream words(described);
    for (std::string word; words >> word;) {
        if (word != "ambient-only") names.push_back(word);
    }
    return names;
}

json antialiasingJson(const Antialiasing& aa, const RenderResult& r) {
    json out{{"mode", aaModeName(aa.mode)}, {"seed", aa.seed}};
    if (aa.mode == AaMode::Uniform) out["spp"] = aa.spp;
    if (aa.mode != AaMode::Adaptive) return out;
    out["base_spp"] = aa.baseSpp;
    out["max_spp"] = aa.maxSpp;
    out["threshold"] = aa.threshold;
    out["sweep_ups"] = aa.sweepUps;
    json levels = json::array();
    for (std::size_t k = 0; k < r.adaptiveLevelPixels.size(); ++k) {
        const int level = int(k) + 1;
        levels.push_back({{"level", level},
                          {"target_spp", adaptiveTarget(aa, level)},
                          {"sweep_up", level > adaptiveLevels(aa) - aa.sweepUps},
                          {"pixels", r.adaptiveLevelPixels[k]},
                          {"refine_seconds", k < r.adaptiveLevelSeconds.size() ? json(r.adaptiveLevelSeconds[k]) : json(nullptr)}});
    }
    out["levels"] = levels;
    out["dense_blocks"] = r.adaptiveDenseBlocks;
    out["thin_feature_pixels"] = r.adaptiveThinFeaturePixels;
    return out;
}

json raysJson(const RayCounts& c) {
    return {{"camera", c.camera}, {"shadow", c.shadow}, {"reflected", c.reflected}, {"refracted", c.refracted},
            {"total", c.total()}};
}

json bvhJson(const BvhStats& b) {
    return {{"build_ms", b.buildMilliseconds}, {"nodes", b.nodes}, {"leaves", b.leaves}, {"depth", b.depth},
            {"mean_leaf_size", b.meanLeafSize}, {"max_leaf_size", b.maxLeafSize}, {"sah_cost", b.sahCost}};
}

json timesJson(const RenderTimes& t, const RenderResult& r) {
    const json detection = r.adaptiveDetectSeconds >= 0.0 ? json(r.adaptiveDetectSeconds) : json(nullptr);
    return {{"load", t.load},   {"setup", t.setup}, {"render", t.render},
            {"write", t.write}, {"total", t.total}, {"adaptive_detection", detection}};
}

json mraysJson(const RayCounts& c, double seconds) {
    return {{"camera", mraysPerSecond(c.camera, seconds)},
            {"shadow", mraysPerSecond(c.shadow, seconds)},
            {"reflected", mraysPerSecond(c.reflected, seconds)},
            {"refracted", mraysPerSecond(c.refracted, seconds)},
            {"total", mraysPerSecond(c.total(), seconds)}};
}

}  // namespace

json renderStatsJson(const RenderReport& report) {
    const Scene& scene = report.scene;
    const RenderResult& r = report.result;
    const RenderDevice& d = report.device;
    const RenderTimes& t = report.times;
    json device{{"backend", d.backend == Backend::Vulkan ? "vulkan" : "cpu"},
                {"name", d.name},
                {"type", d.type},
                {"api_version", nullIfEmpty(d.apiVersion)},
                {"driver", nullIfEmpty(d.driver)},
                {"threads", d.threads ? json(*d.threads) : json(nullptr)}};
    return {
        {"schema", "eclair-render-stats"},
        {"schema_version", kRenderStatsVersion},
        {"eclair", {{"version", buildVersion()}, {"git_revision", buildRevision()}}},
        {"scene",
         {{"path", scene.sourcePath},
          {"features", featureNames(scene)},
          {"primitives",
           {{"spheres", scene.spheres.size()},
            {"triangles", scene.triangles.size()},
            {"cones", scene.cones.size()},
            {"planes", scene.planes.size()}}},
          {"materials", scene.materials.size()},
          {"point_lights", scene.pointLights.size()},
          {"area_lights", scene.areaLights.size()}}},
        {"output", {{"path", report.options.outputPath}, {"format", imageFormatName(imageFormatFor(report.options.outputPath))}}},
        {"devices", json::array({device})},
        {"image",
         {{"width", scene.width},
          {"height", scene.height},
          {"region", {{"x0", 0}, {"y0", 0}, {"x1", scene.width}, {"y1", scene.height}}}}},
        {"render",
         {{"max_depth", scene.render.maxDepth},
          {"shadows", scene.render.shadows},
          {"antialiasing", antialiasingJson(scene.render.aa, r)},
          {"samples", r.rays.camera}}},
        {"bvh", bvhJson(r.bvh)},
        {"times_seconds", timesJson(t, r)},
        {"rays", raysJson(r.rays)},
        {"mrays_per_second", mraysJson(r.rays, t.render)},
    };
}

void writeRenderStats(const std::string& path, const json& stats) {
    const std::string text = stats.dump(2) + "\n";
    if (path == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
        return;
    }
    writeFileAtomically(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace eclair
