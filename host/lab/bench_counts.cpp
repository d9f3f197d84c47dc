#include "lab/bench_counts.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include "io/scene_loader.h"
#include "lab/bench_scenes.h"
#include "lab/povray_statistics.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

double perRay(std::uint64_t count, std::uint64_t rays) {
    return rays ? double(count) / double(rays) : 0.0;
}

void printEclairRow(const char* name, std::uint64_t rays, const TraversalCounts& t, const std::string& note) {
    const std::uint64_t primitives = t.spheres + t.triangles + t.cones + t.planes;
    std::printf("| Eclair | %s | %llu | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %s |\n", name,
                static_cast<unsigned long long>(rays), perRay(t.nodes, rays), perRay(t.spheres, rays),
                perRay(t.triangles, rays), perRay(t.cones, rays), perRay(t.planes, rays), perRay(primitives, rays),
                note.c_str());
}

TraversalCounts sum(const std::array<TraversalCounts, 3>& all) {
    TraversalCounts s;
    for (const TraversalCounts& t : all) {
        s.nodes += t.nodes;
        s.spheres += t.spheres;
        s.triangles += t.triangles;
        s.cones += t.cones;
        s.planes += t.planes;
    }
    return s;
}

std::uint64_t shapeTests(const PovrayStatistics& p, const char* name) {
    const auto it = p.shapeTests.find(name);
    return it == p.shapeTests.end() ? 0 : it->second;
}

// POV-Ray counts every ray kind together: "Rays" (camera, reflected, refracted) plus its shadow
// ray tests; box tests are its bounding-box tests (each BVH node of ours tests two boxes).
void printPovrayRow(const PovrayStatistics& p) {
    const std::uint64_t rays = p.rays + p.shadowRayTests;
    const std::uint64_t spheres = shapeTests(p, "Sphere"), cones = shapeTests(p, "Cone/Cylinder"),
                        triangles = shapeTests(p, "Triangle") + shapeTests(p, "Smooth Triangle"),
                        planes = shapeTests(p, "Plane");
    std::uint64_t all = 0;
    for (const auto& [name, n] : p.shapeTests) all += name == "Bounding Box" ? 0 : n;
    std::printf("| POV-Ray 3.7 | all (%llu + %llu shadow) | %llu | %.2f boxes | %.2f | %.2f | %.2f | %.2f | %.2f | "
                "shadow cache hits %.0f %% of shadow tests; trace %.0f ms |\n",
                static_cast<unsigned long long>(p.rays), static_cast<unsigned long long>(p.shadowRayTests),
                static_cast<unsigned long long>(rays), perRay(shapeTests(p, "Bounding Box"), rays), perRay(spheres, rays),
                perRay(triangles, rays), perRay(cones, rays), perRay(planes, rays), perRay(all, rays),
                100.0 * perRay(p.shadowCacheHits, p.shadowRayTests), p.traceSeconds * 1e3);
}

}  // namespace

int runCountsBench(const CountsBenchOptions& o) {
    VulkanContext context({.device = o.device});
    GpuRenderer gpu(context);
    std::printf("%sCounts per ray, by ray class; Eclair's from the shader (kSpecCountNodes), POV-Ray's from +GS "
                "(+WT2 -A, all ray kinds together)\n\n",
                describeMachineAndDevice(context.info().name, context.info().driver).c_str());
    for (const std::string& path : o.scenes) {
        const Scene scene = withOverrides(loadScene(path), o.overrides);
        const RenderResult r = gpu.render(scene, {.countNodes = true});
        std::printf("%s, %dx%d: %zu spheres, %zu triangles, %zu cones, %zu planes; BVH %zu nodes, %zu leaves "
                    "(mean %.2f, largest %u primitives), depth %d, SAH cost %.2f\n\n",
                    path.c_str(), scene.width, scene.height, scene.spheres.size(), scene.triangles.size(),
                    scene.cones.size(), scene.planes.size(), r.bvh.nodes, r.bvh.leaves, r.bvh.meanLeafSize,
                    r.bvh.maxLeafSize, r.bvh.depth, r.bvh.sahCost);
        std::printf("| renderer | ray class | rays | nodes (POV-Ray: box tests) | sphere | triangle | cone | plane | "
                    "all primitives | note |\n|---|---|---|---|---|---|---|---|---|---|\n");
        const RayCounts& c = r.rays;
        printEclairRow("camera", c.camera, r.traversal[0], "");
        char cache[64];
        std::snprintf(cache, sizeof cache, "occluder cache answered %.1f %%", 100.0 * perRay(r.occluderCacheHits, c.shadow));
        printEclairRow("shadow", c.shadow, r.traversal[1], cache);
        printEclairRow("secondary", c.reflected + c.refracted, r.traversal[2], "");
        printEclairRow("all", c.total(), sum(r.traversal), std::to_string(int(r.renderSeconds * 1e3 + 0.5)) + " ms render, counters on");
        const fs::path pov = fs::path(o.povDir) / (fs::path(path).stem().string() + ".pov");
        std::string why;
        if (!fs::exists(pov)) {
            std::printf("\nPOV-Ray: skipped, no %s\n\n", pov.string().c_str());
        } else if (auto p = runPovray(pov.string(), scene.width, scene.height, why)) {
            printPovrayRow(*p);
            std::printf("\n");
        } else {
            std::printf("\nPOV-Ray: skipped, %s (%s)\n\n", why.c_str(), pov.string().c_str());
        }
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace eclair
