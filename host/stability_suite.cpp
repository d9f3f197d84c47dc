#include "stability_suite.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "cpu_renderer.h"
#include "gpu_renderer.h"

namespace eclair {
namespace {

using Render = std::function<RenderResult(const Scene&)>;

// Counts NaN/Inf pixels over every render of the suite (S12).
struct Finiteness {
    long nonFinite = 0;
    void check(const Image& image) {
        for (const glm::vec3& p : image.pixels) nonFinite += !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    }
};

Material emitting() {  // ambient only: the pixel shows Sd exactly where the surface is hit
    Material m;
    m.ka = 1.0;
    m.kd = m.ks = 0.0;
    m.diffuse = Vec3(1.0);
    return m;
}

Material matte() {
    Material m;
    m.ka = m.ks = 0.0;
    m.kd = 1.0;
    m.diffuse = Vec3(1.0);
    return m;
}

// The camera ray through pixel (x, y)'s centre, exactly as the model defines it, in double.
Vec3 cameraDirection(const Scene& s, int x, int y) {
    const Vec3 w = glm::normalize(s.camera.at - s.camera.from);
    const Vec3 u = glm::normalize(glm::cross(w, s.camera.up));
    const Vec3 v = glm::cross(u, w);
    const double t = std::tan(s.camera.fov * std::numbers::pi / 360.0);
    const double sx = (2.0 * (x + 0.5) / s.width - 1.0) * double(s.width) / s.height;
    const double sy = 1.0 - 2.0 * (y + 0.5) / s.height;
    return glm::normalize(w + t * (sx * u + sy * v));
}

// S1: a unit sphere D radii away filling the view (H1); % of pixels whose hit/miss differs from
// the exact answer (distance from the centre to the ray's line below 1), silhouette ties left out.
double farSphereMisclassified(const Render& render, double distance, Finiteness& finite) {
    Scene s;
    s.width = s.height = 101;
    s.camera.from = {0, 0, -distance};
    s.camera.at = {0, 0, 0};
    s.camera.fov = 2.0 * std::atan(1.25 / distance) * 180.0 / std::numbers::pi;
    s.ambient = Vec3(1.0);
    s.render.maxDepth = 0;
    s.materials.push_back(emitting());
    s.spheres.push_back({{0, 0, 0}, 1.0, 0});
    RenderResult r = render(s);
    finite.check(r.image);
    long wrong = 0, counted = 0;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            const Vec3 d = cameraDirection(s, x, y);
            const Vec3 o = s.camera.from;
            const double miss = glm::length(o - glm::dot(o, d) * d) - 1.0;
            if (std::abs(miss) < 1e-9) continue;
            ++counted;
            wrong += (miss < 0.0) != (r.image.at(x, y).x > 0.5f);
        }
    }
    return 100.0 * double(wrong) / double(counted);
}

// S4: shadow acne on a convex sphere and on a tilted plane, each alone (nothing can shadow a lit
// point), with everything translated by T: % of lit pixels that change when shadow rays are on.
double acne(const Render& render, double offset, Finiteness& finite) {
    const Vec3 c(offset);
    auto measure = [&](Scene s) {
        s.width = 96;
        s.height = 72;
        s.render.maxDepth = 0;
        s.materials.push_back(matte());
        s.render.shadows = false;
        RenderResult off = render(s);
        s.render.shadows = true;
        RenderResult on = render(s);
        finite.check(off.image);
        finite.check(on.image);
        long lit = 0, changed = 0;
        for (std::size_t i = 0; i < off.image.pixels.size(); ++i) {
            if (off.image.pixels[i].x <= 1.0f / 255.0f) continue;
            ++lit;
            changed += std::abs(off.image.pixels[i].x - on.image.pixels[i].x) > 1.0f / 255.0f;
        }
        return lit ? double(changed) / double(lit) : 0.0;
    };
    Scene sphere;
    sphere.camera = {c + Vec3(0, 1.5, -4), c, {0, 1, 0}, 40.0};
    sphere.pointLights.push_back({c + Vec3(3, 5, -4), Vec3(1.0), {1, 0, 0}});
    sphere.spheres.push_back({c, 1.0, 0});
    Scene plane;
    plane.camera = {c + Vec3(0.5, 2, -4), c + Vec3(0, 0, 1), {0, 1, 0}, 50.0};
    plane.pointLights.push_back({c + Vec3(-2, 6, -3), Vec3(1.0), {1, 0, 0}});
    plane.planes.push_back({c, glm::normalize(Vec3(0.2, 1, -0.3)), 0});
    return 100.0 * std::max(measure(sphere), measure(plane));
}

// S7: a height-field mesh whose vertices lie on every other pixel's camera ray (H14, built
// around `centre`): interior pixels aim exactly at a vertex or an edge; % that miss the mesh.
double meshLeaks(const Render& render, const Vec3& centre, Finiteness& finite) {
    std::mt19937 rng(1280);
    std::uniform_real_distribution<double> depth(2.0, 3.0);
    Scene s;
    s.width = s.height = 65;
    s.camera = {centre + Vec3(0.25, -0.5, 0.125), centre + Vec3(1.25, 0.5, 3.0), {0.1, 1, 0}, 50.0};
    s.background = {1, 0, 1};
    s.ambient = Vec3(1.0);
    s.render.maxDepth = 0;
    Material m = emitting();
    m.diffuse = Vec3(0.5);
    s.materials.push_back(m);
    const int n = s.width / 2 + 1;
    std::vector<Vec3> grid(std::size_t(n * n));
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) grid[std::size_t(j * n + i)] = s.camera.from + depth(rng) * cameraDirection(s, 2 * i, 2 * j);
    }
    for (int j = 0; j + 1 < n; ++j) {
        for (int i = 0; i + 1 < n; ++i) {
            const Vec3 &a = grid[std::size_t(j * n + i)], &b = grid[std::size_t(j * n + i + 1)];
            const Vec3 &c = grid[std::size_t((j + 1) * n + i)], &d = grid[std::size_t((j + 1) * n + i + 1)];
            Triangle t1, t2;
            t1.vertex = {a, b, d};
            t2.vertex = {a, d, c};
            s.triangles.push_back(t1);
            s.triangles.push_back(t2);
        }
    }
    RenderResult r = render(s);
    finite.check(r.image);
    long leaks = 0, counted = 0;
    for (int y = 1; y + 1 < s.height; ++y) {
        for (int x = 1; x + 1 < s.width; ++x) {
            ++counted;
            const glm::vec3 p = r.image.at(x, y);  // the mesh is grey, the background magenta
            leaks += p.x > 0.75f && p.y < 0.25f;
        }
    }
    return 100.0 * double(leaks) / double(counted);
}

}  // namespace

std::vector<StabilityResult> runStabilitySuite(VulkanContext* context) {
    std::unique_ptr<GpuRenderer> gpu;
    if (context) gpu = std::make_unique<GpuRenderer>(*context);
    const Render vulkan = [&](const Scene& s) { return gpu->render(s); };
    const Render cpu = [](const Scene& s) { return CpuRenderer(s).render(); };
    Finiteness finiteGpu, finiteCpu;
    std::vector<StabilityResult> results;

    auto worst = [&](const std::string& id, const std::string& what, double gate, const std::vector<double>& params,
                     const std::function<double(const Render&, double, Finiteness&)>& metric, const char* unit) {
        StabilityResult r{id, what, -1, -1, gate};
        double worstParam = params.front();
        for (double p : params) {
            double c = metric(cpu, p, finiteCpu);
            double g = gpu ? metric(vulkan, p, finiteGpu) : -1;
            if (std::max(c, g) > std::max(r.cpu, r.vulkan)) worstParam = p;
            r.cpu = std::max(r.cpu, c);
            if (gpu) r.vulkan = std::max(r.vulkan, g);
        }
        if (std::max(r.cpu, r.vulkan) > 0.0) {
            char text[160];
            std::snprintf(text, sizeof text, " (worst at %s %g)", unit, worstParam);
            r.metric += text;
        }
        results.push_back(r);
    };
    worst("S1", "far unit sphere: % pixels misclassified, D = 100, 400, 4100 radii", 0.0, {100, 400, 4100},
          farSphereMisclassified, "D");
    worst("S4", "shadow acne: % lit pixels self-shadowed, scene translated by T = 0 ... 1e5", 0.0,
          {0, 1e2, 1e3, 1e4, 1e5}, acne, "T");
    const std::vector<Vec3> centres = {Vec3(0.0), Vec3(1000, -300, 500), Vec3(148376, 1234, -223423)};
    worst("S7", "watertight mesh: % rays through vertices/edges that leak, 3 centres", 0.0, {0, 1, 2},
          [&](const Render& r, double k, Finiteness& f) { return meshLeaks(r, centres[std::size_t(k)], f); }, "centre");
    results.push_back({"S12", "NaN/Inf pixels over every render above", double(gpu ? finiteGpu.nonFinite : -1),
                       double(finiteCpu.nonFinite), 0.0});
    return results;
}

int runStability(const StabilityOptions& o) {
    std::unique_ptr<VulkanContext> context;
    if (!o.cpuOnly) context = std::make_unique<VulkanContext>(ContextOptions{.device = o.device});
    std::vector<StabilityResult> results = runStabilitySuite(context.get());
    std::printf("Stability suite (docs/stability.md); Vulkan device: %s\n\n", context ? context->info().name.c_str() : "none");
    std::printf("| case | metric | Vulkan | CPU reference | gate | |\n|---|---|---|---|---|---|\n");
    bool all = true;
    for (const StabilityResult& r : results) {
        all = all && r.pass();
        char vulkan[32] = "-";
        if (r.vulkan >= 0) std::snprintf(vulkan, sizeof vulkan, "%.4g", r.vulkan);
        std::printf("| %s | %s | %s | %.4g | <= %g | %s |\n", r.id.c_str(), r.metric.c_str(), vulkan, r.cpu, r.gate,
                    r.pass() ? "pass" : "FAIL");
    }
    return all ? 0 : 1;
}

}  // namespace eclair
