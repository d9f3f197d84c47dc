#include "lab/stability_suite.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "cpu/cpu_renderer.h"
#include "gpu_types.h"
#include "io/scene_loader.h"
#include "io/text_file.h"
#include "lab/stability_probes.h"
#include "lab/stability_spawning.h"
#include "scene/image_compare.h"
#include "scene/scene_merge.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {
namespace {

// Counts NaN/Inf pixels over every render of the suite (S12).
struct Finiteness {
    long nonFinite = 0;
    void check(const Image& image) {
        for (const glm::vec3& p : image.pixels) nonFinite += !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    }
};

// `render`, checking every image it makes (S12).
SceneRender checking(const SceneRender& render, Finiteness& finite) {
    return [&render, &finite](const Scene& s) {
        RenderResult r = render(s);
        finite.check(r.image);
        return r;
    };
}

// S1: a unit sphere D radii away filling the view; % of pixels whose hit/miss differs from
// the exact answer (distance from the centre to the ray's line below 1), silhouette ties left out.
double farSphereMisclassified(const SceneRender& render, double distance, Finiteness& finite) {
    const Scene s = farSphereScene(distance);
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
double acne(const SceneRender& render, double offset, Finiteness& finite) {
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

}  // namespace

Scene vertexAimedMeshScene(const Vec3& centre, std::uint32_t seed) {
    std::mt19937 rng(seed);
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
    return s;
}

namespace {

// S7: that mesh around `centre`: % of interior pixels that miss it.
double meshLeaks(const SceneRender& render, const Vec3& centre, Finiteness& finite) {
    const Scene s = vertexAimedMeshScene(centre, 1280);
    RenderResult r = render(s);
    finite.check(r.image);
    long leaks = 0, counted = 0;
    for (int y = 1; y + 1 < s.height; ++y) {
        for (int x = 1; x + 1 < s.width; ++x) {
            ++counted;
            leaks += Vec3(r.image.at(x, y)) == s.background;
        }
    }
    return 100.0 * double(leaks) / double(counted);
}

// S11: a camera whose rays are all NaN (from = NaN): every pixel must be a deterministic miss
// (the background), with no NaN and no hang. Returns the % of pixels that are not.
double invalidRays(const SceneRender& render, double which, Finiteness& finite) {
    Scene s;
    s.width = s.height = 32;
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    s.camera.from = which == 0 ? Vec3(nan, 0, -5) : Vec3(0, inf, -5);
    s.background = {0.25, 0.5, 0.75};
    s.materials.push_back(matte());
    s.spheres.push_back({{0, 0, 0}, 1.0, 0});
    s.triangles.push_back({{Vec3(-1, -1, 1), Vec3(1, -1, 1), Vec3(0, 1, 1)}, {}, false, 0});
    s.cones.push_back({{2, -1, 0}, 0.5, {2, 1, 0}, 0.25, 0});
    s.planes.push_back({{0, -1, 0}, {0, 1, 0}, 0});
    s.pointLights.push_back({{0, 5, -5}, Vec3(1.0), {1, 0, 0}});
    RenderResult r = render(s);
    finite.check(r.image);
    long wrong = 0;
    for (const glm::vec3& p : r.image.pixels) wrong += p != glm::vec3(s.background);
    return 100.0 * double(wrong) / double(r.image.pixels.size());
}

// A small scene with every feature of the model: glass, mirror and Phong spheres, a reflective
// floor, point and area lights with attenuation (after scenes/showcase.json).
constexpr const char* kAgreementScene = R"({
  "camera": {"from": [0, 2.2, -8], "at": [0, 0.6, 0], "fov": 38},
  "image": {"width": 96, "height": 72}, "ambient": [0.15, 0.15, 0.15], "background": [0.05, 0.06, 0.12],
  "render": {"max_depth": 6, "ray_attenuation": [1, 0.02, 0]},
  "materials": {"floor": {"ka": 0.3, "kd": 0.7, "ks": 0.1, "n": 10, "diffuse": [0.85, 0.8, 0.7], "kr": 0.15},
                "mirror": {"ka": 0.05, "kd": 0.05, "ks": 0.6, "n": 200, "kr": 0.9},
                "glass": {"ka": 0.02, "kd": 0.05, "ks": 0.5, "n": 120, "kr": 0.1, "kt": 0.88, "ior": 1.5},
                "plastic": {"ka": 0.25, "kd": 0.75, "ks": 0.5, "n": 40, "diffuse": [0.9, 0.55, 0.1]}},
  "lights": [{"type": "point", "position": [-6, 8, -6], "intensity": [0.7, 0.7, 0.65], "attenuation": [1, 0, 0.002]},
             {"type": "area", "corner": [-1, 6, 1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "samples": [3, 3],
              "intensity": [0.5, 0.45, 0.4]}],
  "objects": [{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "floor"},
              {"type": "sphere", "center": [0, 0.3, 0], "radius": 1.3, "material": "glass"},
              {"type": "sphere", "center": [-2.6, 0.2, 1.2], "radius": 1.2, "material": "mirror"},
              {"type": "sphere", "center": [2.5, -0.2, 0.8], "radius": 0.8, "material": "plastic"}]})";

// S10: BVH nodes visited per camera ray when every ray has an exactly zero x component (a
// one-pixel-wide image looking down +z), over the same rays turned by 1e-3 rad. A slab
// test that computes 0 * infinity degrades on the first; the ratio must stay <= 2.
double axisAlignedCostRatio(GpuRenderer& gpu, Finiteness& finite, std::uint32_t naive = 0) {
    auto nodesPerRay = [&](double angle) {
        Scene s;
        s.width = 1;
        s.height = 256;
        s.camera.from = {0.3, 0.45, -20};
        s.camera.at = s.camera.from + Vec3(std::sin(angle), 0, std::cos(angle));
        s.camera.fov = 30;
        s.render.maxDepth = 0;
        s.ambient = Vec3(1.0);
        s.materials.push_back(emitting());
        for (int i = 0; i < 8; ++i) {
            for (int j = 0; j < 8; ++j) {
                for (int k = 0; k < 8; ++k) s.spheres.push_back({Vec3(i - 3.5, j - 3.5, k - 3.5), 0.2, 0});
            }
        }
        RenderResult r = gpu.render(s, {.naive = naive, .countNodes = true});
        finite.check(r.image);
        return double(r.bvhNodeVisits) / double(r.rays.total());
    };
    return nodesPerRay(0.0) / nodesPerRay(1e-3);
}

// S16: a Phong highlight at V.R = 0.5^(1/n), exactly 0.5 in exact arithmetic, on one
// pixel: the relative error in %. Vulkan allows pow a relative error of about 2^(n 2^-21) - 1.
double highlightError(const SceneRender& render, double n, Finiteness& finite) {
    Scene s;
    s.width = s.height = 1;
    s.camera = {{0, 0, -5}, {0, 0, 0}, {0, 1, 0}, 40.0};
    s.render.maxDepth = 0;
    s.render.shadows = false;
    Material m;
    m.ka = m.kd = 0.0;
    m.ks = 1.0;
    m.shininess = n;
    m.specular = Vec3(1.0);
    s.materials.push_back(m);
    s.planes.push_back({{0, 0, 0}, {0, 0, -1}, 0});
    const double theta = std::acos(std::pow(0.5, 1.0 / n));  // the angle between V = N and R
    s.pointLights.push_back({Vec3(std::sin(theta), 0, -std::cos(theta)) * 10.0, Vec3(1.0), {1, 0, 0}});
    RenderResult r = render(s);
    finite.check(r.image);
    return 100.0 * std::abs(double(r.image.at(0, 0).x) - 0.5) / 0.5;
}

// S8: the GPU's BVH against its own brute force (the same primitive tests, every primitive) on
// a random field of spheres, cones and triangles with shadows: % of pixels that differ at all,
// over a normal view and a one-pixel-wide one whose rays all have a zero x component.
double bvhAgainstBruteForce(GpuRenderer& gpu, Finiteness& finite, std::uint32_t naive = 0) {
    std::mt19937 rng(2222);
    std::uniform_real_distribution<double> position(-4.0, 4.0), size(0.05, 0.5), unit(0.0, 1.0);
    Scene s;
    s.ambient = Vec3(0.2);
    auto point = [&]() { return Vec3(position(rng), position(rng), position(rng)); };
    for (int i = 0; i < 8; ++i) {
        Material m = matte();
        m.diffuse = Vec3(unit(rng), unit(rng), unit(rng));
        m.ka = 0.3;
        s.materials.push_back(m);
    }
    auto material = [&]() { return std::uint32_t(unit(rng) * 7.99); };
    for (int i = 0; i < 120; ++i) s.spheres.push_back({point(), size(rng), material()});
    for (int i = 0; i < 60; ++i) {
        Vec3 b = point();
        s.cones.push_back({b, size(rng), b + Vec3(size(rng), 2 * size(rng), size(rng)), size(rng), material()});
    }
    for (int i = 0; i < 300; ++i) {
        Triangle t;
        Vec3 p = point();
        t.vertex = {p, p + Vec3(size(rng), size(rng), -size(rng)), p + Vec3(-size(rng), size(rng), size(rng))};
        t.material = material();
        s.triangles.push_back(t);
    }
    // Axis-aligned triangles whose boxes start exactly at x = 1, the plane the one-pixel-wide
    // view's rays travel in ((lo - o) / d is 0 / 0 there without the safe inverse).
    for (int k = 0; k < 24; ++k) {
        Triangle t;
        const double y = -4.0 + k / 3.0, z = -6.0 + 0.5 * k;
        t.vertex = {Vec3(1, y, z), Vec3(1.5, y, z), Vec3(1, y + 0.3, z)};
        t.material = material();
        s.triangles.push_back(t);
    }
    s.pointLights.push_back({{3, 9, -6}, Vec3(0.8), {1, 0, 0}});
    long differing = 0, pixels = 0;
    for (int view = 0; view < 2; ++view) {
        s.width = view == 0 ? 96 : 1;
        s.height = view == 0 ? 72 : 256;
        s.camera = {{1, 0.2, -12}, view == 0 ? Vec3(0.0) : Vec3(1, 0.2, 0), {0, 1, 0}, 40.0};
        RenderResult a = gpu.render(s, {.naive = naive}), b = gpu.render(s, {.naive = naive | gpu::kNaiveBruteForce});
        finite.check(a.image);
        finite.check(b.image);
        for (std::size_t i = 0; i < a.image.pixels.size(); ++i) differing += a.image.pixels[i] != b.image.pixels[i];
        pixels += long(a.image.pixels.size());
    }
    return 100.0 * double(differing) / double(pixels);
}

// S13: energy at a glass surface seen from inside: a one-pixel camera in the glass looks
// at its boundary plane at angle `degrees`; nothing else is there, so whether the ray refracts
// out or is totally reflected back in, both children return the background and the pixel must
// be ((1 - kt) kr + kt) background exactly. Returns the relative deviation.
double glassEnergyError(const SceneRender& render, double degrees, Finiteness& finite) {
    Scene s;
    s.width = s.height = 1;
    const double a = degrees * std::numbers::pi / 180.0;
    s.camera = {{0, 0, 0}, {std::sin(a), 0, std::cos(a)}, {0, 1, 0}, 10.0};
    s.background = {0.8, 0.6, 0.4};
    s.render.maxDepth = 1;
    Material glass;
    glass.ka = glass.kd = glass.ks = 0.0;
    glass.kr = 0.1;
    glass.kt = 0.9;
    glass.ior = 1.5;
    s.materials.push_back(glass);
    s.planes.push_back({{0, 0, 1}, {0, 0, 1}, 0});  // the outside is z > 1: the camera is inside
    RenderResult r = render(s);
    finite.check(r.image);
    const double expected = ((1.0 - glass.kt) * glass.kr + glass.kt) * s.background.x;
    return std::abs(double(r.image.at(0, 0).x) - expected) / expected;
}

// S17's cases: every radius ratio and offset, cylinders and cones.
struct ThinCone {
    double ratio, offset;
    bool tapered;
};
std::vector<ThinCone> thinConeCases() {
    std::vector<ThinCone> cases;
    for (double ratio : {1e3, 3e3, 1e4}) {
        for (double offset : {0.0, 1e4}) {
            for (bool tapered : {false, true}) cases.push_back({ratio, offset, tapered});
        }
    }
    return cases;
}

// The agreement scene with everything translated by `offset` in every axis.
Scene agreementScene(double offset);

// S14: that scene on both backends with everything translated by T: % of pixels off by more
// than 1/255 (gate 0.1 % at T = 0), the float32 GPU against the double reference.
double showcaseDisagreement(GpuRenderer& gpu, double offset, Finiteness& finiteGpu, Finiteness& finiteCpu) {
    const Scene s = agreementScene(offset);
    RenderResult g = gpu.render(s), c = CpuRenderer(s).render();
    finiteGpu.check(g.image);
    finiteCpu.check(c.image);
    return 100.0 * compareImages(g.image, c.image).fractionOver1();
}

Scene agreementScene(double offset) {
    Scene s = parseSceneJson(kAgreementScene, "stability S14 scene");
    if (offset == 0.0) return s;
    Scene moved = s;
    moved.spheres.clear();
    moved.planes.clear();
    moved.materials.clear();
    moved.pointLights.clear();
    moved.areaLights.clear();
    MergeOptions o;
    o.transform.translation = Vec3(offset);
    o.lights = true;
    mergeScene(moved, s, o, "stability");
    moved.camera.from += Vec3(offset);
    moved.camera.at += Vec3(offset);
    return moved;
}

// The timing scene: the agreement scene plus a tessellated sphere (3,968 triangles: 32 rings of
// 64 quads, two triangles each, less the 64 degenerate ones at each pole).
Scene timingScene() {
    Scene s = agreementScene(0.0);
    s.width = 160;
    s.height = 120;
    const Vec3 c(1.2, -0.55, -1.9);
    const int rings = 32, segments = 64;
    auto point = [&](int i, int j) {
        double theta = M_PI * i / rings, phi = 2.0 * M_PI * j / segments;
        return c + 0.45 * Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    };
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            Triangle a, b;
            a.vertex = {point(i, j), point(i + 1, j), point(i + 1, j + 1)};
            b.vertex = {point(i, j), point(i + 1, j + 1), point(i, j + 1)};
            a.material = b.material = 3;  // plastic
            if (i > 0) s.triangles.push_back(a);
            if (i + 1 < rings) s.triangles.push_back(b);
        }
    }
    return s;
}

}  // namespace

std::vector<RobustnessRow> measureRobustness(VulkanContext& context, const RobustnessOptions& o) {
    GpuRenderer renderer(context);
    const std::pair<const char*, std::uint32_t> variants[] = {
        {"all robust", 0u},
        {"textbook sphere quadratic", gpu::kNaiveSphere},
        {"fixed spawn offset 1e-4, world coordinates", gpu::kNaiveOffset | gpu::kNaiveWorldCoordinates},
        {"plain slab test", gpu::kNaiveSlab},
        {"no Newton step on quadrics", gpu::kNaiveRefinement},
        {"Moller-Trumbore triangles", gpu::kNaiveTriangle},
        {"plain 1/d in the slab test", gpu::kNaiveInverse},
        {"cone quadratic about the ray origin", gpu::kNaiveCone},
        {"former scaled offset 1e-4 (1 + max|P|)", gpu::kNaiveScaledOffset},
        {"world coordinates (no camera-relative shift)", gpu::kNaiveWorldCoordinates},
    };
    // Quick: only each metric's worst case of the full sweep.
    auto sweep = [&](std::initializer_list<double> all, double worst) {
        return o.quick ? std::vector<double>{worst} : std::vector<double>(all);
    };
    const std::vector<Vec3> meshCentres = {Vec3(0.0), Vec3(1000, -300, 500), Vec3(148376, 1234, -223423)};
    std::vector<RobustnessRow> rows;
    Finiteness finite;
    for (auto [name, bits] : variants) {
        const SceneRender render = [&, b = bits](const Scene& s) { return renderer.render(s, {.naive = b}); };
        const SceneRender bruteForce = [&, b = bits](const Scene& s) { return renderer.render(s, {.naive = b | gpu::kNaiveBruteForce}); };
        const GpuRenderOptions options{.naive = bits};
        RobustnessRow row{name, bits};
        for (double d : sweep({100, 400, 4100}, 4100)) row.farSphere = std::max(row.farSphere, farSphereMisclassified(render, d, finite));
        for (double d : sweep({100, 4100, 1e4}, 4100)) {
            row.sphereDistance = std::max(row.sphereDistance, sphereDistanceError(&renderer, farSphereScene(d), options).vulkan);
        }
        for (double r : sweep({1e3, 1e4, 1e5, 1e6}, 1e3)) row.groundHeight = std::max(row.groundHeight, groundHeightError(&renderer, r, options).vulkan);
        for (double t : sweep({0, 1e2, 1e3, 1e4, 1e5}, 1e5)) row.acne = std::max(row.acne, acne(render, t, finite));
        const SceneRender checked = checking(render, finite);
        for (double t : sweep({0, 1e3, 1e4, 1e5}, 0)) row.leak = std::max(row.leak, occluderLeaks(checked, t));
        for (double t : sweep({0, 1e4}, 1e4)) row.contact = std::max(row.contact, contactShadowErrors(checked, t));
        for (double t : sweep({0, 1e4}, 1e4)) row.slab = std::max(row.slab, thinSlabFlips(&renderer, t, options).vulkan);
        {
            Scene s = agreementScene(0.0);
            s.width = 96;
            s.height = 72;
            row.spawnWithin8 = spawnOffsetShares(renderer, s, options).within8;
            for (double t : sweep({1e4, 1e5}, 1e5)) {
                const Scene moved = agreementScene(t);
                row.translated = std::max(row.translated, 100.0 * compareImages(renderer.render(moved, options).image,
                                                                                 renderer.render(s, options).image).fractionOver1());
            }
        }
        for (double k : sweep({0, 1, 2}, 0)) row.watertight = std::max(row.watertight, meshLeaks(render, meshCentres[std::size_t(k)], finite));
        for (double t : sweep({0, 1e2, 1e4, 1e5}, 0)) row.nodeMisses = std::max(row.nodeMisses, nodeFalseMisses(render, bruteForce, t));
        for (const ThinCone& c : thinConeCases()) {
            if (o.quick && !(c.ratio == 1e4 && c.offset == 0.0)) continue;
            const Scene cone = thinConeScene(c.ratio, Vec3(c.offset), c.tapered);
            row.thinCone = std::max(row.thinCone, thinConeMisclassified(&renderer, cone, options).vulkan);
        }
        row.axisCost = axisAlignedCostRatio(renderer, finite, bits);
        row.bruteForceMismatch = bvhAgainstBruteForce(renderer, finite, bits);
        for (double k : {0.0, 1.0}) row.invalidRays = std::max(row.invalidRays, invalidRays(render, k, finite));
        if (o.quick) {
            row.agreement = row.agreementFar = std::numeric_limits<double>::quiet_NaN();  // not measured
        } else {
            for (double t : {0.0, 1e3}) {
                Scene s = agreementScene(t);
                s.width = 96;
                s.height = 72;
                double v = 100.0 * compareImages(render(s).image, CpuRenderer(s).render().image).fractionOver1();
                (t == 0.0 ? row.agreement : row.agreementFar) = v;
            }
        }
        rows.push_back(row);
    }
    // Speed, side by side: every variant once per round, the best round of each kept, so a busy
    // spell of this shared machine does not land on one variant.
    if (o.repeat > 0) {
        const Scene timing = timingScene();
        for (int round = 0; round < o.repeat; ++round) {
            for (RobustnessRow& row : rows) {
                const RenderResult r = renderer.render(timing, {.naive = row.naive});
                row.mraysPerSecond = std::max(row.mraysPerSecond, mraysPerSecond(r.rays.total(), r.renderSeconds));
            }
        }
    }
    return rows;
}

std::vector<StabilityResult> runStabilitySuite(VulkanContext* context) {
    std::unique_ptr<GpuRenderer> gpu;
    if (context) gpu = std::make_unique<GpuRenderer>(*context);
    const SceneRender vulkan = [&](const Scene& s) { return gpu->render(s); };
    const SceneRender cpu = [](const Scene& s) { return CpuRenderer(s).render(); };
    Finiteness finiteGpu, finiteCpu;
    std::vector<StabilityResult> results;

    auto worst = [&](const std::string& id, const std::string& what, double gate, const std::vector<double>& params,
                     const std::function<double(const SceneRender&, double, Finiteness&)>& metric, const char* unit) {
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
    worst("S1", "far unit sphere: % pixels misclassified, D = 100, 400, 4100, 7500, 1e4 radii", 0.0,
          {100, 400, 4100, 7500, 1e4}, farSphereMisclassified, "D");
    auto pair = [&](const std::string& id, const std::string& what, BackendPair v, double gate) {
        results.push_back({id, what, v.vulkan, v.cpu, gate});
    };
    GpuRenderer* gpuRenderer = gpu.get();
    for (double d : {100.0, 400.0, 4100.0, 7500.0, 1e4}) {
        pair("S2", "sphere hit distance, relative error: unit sphere " + formatNumber(d) + " radii away",
             sphereDistanceError(gpuRenderer, farSphereScene(d)), 1e-6);
    }
    {
        const Vec3 c(0.3, -0.2, 0.7), toward = glm::normalize(Vec3(0.2, 0.5, -1.0));
        auto inside = [&](const Vec3& from, const Vec3& at, double fov) {
            return sphereDistanceError(gpuRenderer, sphereScene(c, 1.0, Camera{from, at, {0, 1, 0}, fov}, 101));
        };
        pair("S2", "sphere hit distance, relative error: camera at the centre", inside(c, c + Vec3(0, 0, 1), 90.0), 1e-6);
        pair("S2", "sphere hit distance, relative error: camera (1 - 1e-6) r from the centre",
             inside(c + (1.0 - 1e-6) * toward, c - toward, 60.0), 1e-6);
        const Vec3 surface = c + toward;  // a refracted ray's origin: one spawn offset inside
        const double offset = double(gpu::kRayEpsilon) * (1.0 + std::max({std::abs(surface.x), std::abs(surface.y), std::abs(surface.z)}));
        pair("S2", "sphere hit distance, relative error: refracted ray from one spawn offset inside",
             inside(surface - offset * toward, c, 60.0), 1e-6);
    }
    for (double radius : {1e3, 1e4, 1e5, 1e6}) {
        pair("S3", "ground sphere R = " + formatNumber(radius) + ", camera 1 above: hit height error in ulp(R)",
             groundHeightError(gpuRenderer, radius), 0.5);
    }
    {
        StabilityResult r{"S17", "thin cones and cylinders, r = D / 1e3, D / 3e3, D / 1e4, at T = 0 and 1e4: % pixels misclassified",
                          gpu ? 0.0 : -1.0, 0.0, 0.0};
        for (const ThinCone& c : thinConeCases()) {
            const BackendPair v = thinConeMisclassified(gpuRenderer, thinConeScene(c.ratio, Vec3(c.offset), c.tapered));
            r.cpu = std::max(r.cpu, v.cpu);
            if (gpu) r.vulkan = std::max(r.vulkan, v.vulkan);
        }
        results.push_back(r);
    }
    {
        const SceneRender cpuBrute = [](const Scene& s) { return CpuRenderer(s, 0, cpu::PrimitiveSearch::BruteForce).render(); };
        const SceneRender gpuBrute = [&](const Scene& s) { return gpu->render(s, {.naive = gpu::kNaiveBruteForce}); };
        StabilityResult r{"S9", "node tests: % of rays at flat leaf boxes' corners/edges falsely missed, T = 0, 1e2, 1e4, 1e5",
                          gpu ? 0.0 : -1.0, 0.0, 0.0};
        for (double t : {0.0, 1e2, 1e4, 1e5}) {
            r.cpu = std::max(r.cpu, nodeFalseMisses(cpu, cpuBrute, t));
            if (gpu) r.vulkan = std::max(r.vulkan, nodeFalseMisses(vulkan, gpuBrute, t));
        }
        results.push_back(r);
    }
    worst("S4", "shadow acne: % lit pixels self-shadowed, scene translated by T = 0 ... 1e5", 0.0,
          {0, 1e2, 1e3, 1e4, 1e5}, acne, "T");
    const std::vector<Vec3> centres = {Vec3(0.0), Vec3(1000, -300, 500), Vec3(148376, 1234, -223423)};
    worst("S7", "watertight mesh: % rays through vertices/edges that leak, 3 centres", 0.0, {0, 1, 2},
          [&](const SceneRender& r, double k, Finiteness& f) { return meshLeaks(r, centres[std::size_t(k)], f); }, "centre");
    {
        const double critical = std::asin(1.0 / 1.5) * 180.0 / std::numbers::pi;
        std::vector<double> angles = {0.0, 20.0, 40.0, 60.0, 80.0, 89.9};
        for (int k = -4; k <= 4; ++k) angles.push_back(critical * (1.0 + k * 1e-7));
        worst("S13", "glass from inside, across the critical angle and to grazing: relative energy error", 1e-6, angles,
              glassEnergyError, "degrees");
    }
    worst("S6", "occluder leak: % receiver pixels lit through an occluder 64 ulps of max(1, |T|) above, T = 0, 1e3, 1e4, 1e5",
          0.0, {0, 1e3, 1e4, 1e5}, [](const SceneRender& r, double t, Finiteness& f) { return occluderLeaks(checking(r, f), t); }, "T");
    worst("S6", "contact shadow: % plane pixels under a resting sphere whose shadow differs from the exact one, T = 0, 1e4, 1e5",
          0.0, {0, 1e4, 1e5}, [](const SceneRender& r, double t, Finiteness& f) { return contactShadowErrors(checking(r, f), t); }, "T");
    for (double t : {0.0, 1e4}) {
        pair("S18", "glass slab 1e-4 thick at T = " + formatNumber(t) + ": % pixels whose ray tree is not front, back, target",
             thinSlabFlips(gpuRenderer, t), 0.0);
    }
    {
        Scene s = agreementScene(0.0);
        s.width = 96;
        s.height = 72;
        const std::pair<const char*, Vec3> moves[] = {{"1e3", Vec3(1e3)}, {"1e4", Vec3(1e4)}, {"1e5", Vec3(1e5)},
                                                      {"(1e5, -3e4, 7e3)", Vec3(1e5, -3e4, 7e3)}};
        for (const auto& [name, by] : moves) {
            const BackendPair v = translationDrift(gpuRenderer, s, by);
            results.push_back({"S19", std::string("showcase scene against its translate by ") + name +
                                          ": Vulkan % pixels off by > 1/255; CPU largest relative change of a pixel off edges",
                               v.vulkan, v.cpu, 1e-6, 0.1});
        }
        if (gpu) {
            const SpawnOffsetShares shares = spawnOffsetShares(*gpu, s);
            results.push_back({"S5", "spawned rays of the showcase scene (" + std::to_string(shares.spawned) +
                                         "): % farther than 8 ulps of max|P| from their hit point (median <= 8: <= 50)",
                               100.0 - shares.within8, -1, 50.0});
            results.push_back({"S5", "spawned rays of the showcase scene: % farther than 64 ulps of max|P| (p99 <= 64: <= 1)",
                               100.0 - shares.within64, -1, 1.0});
        }
    }
    worst("S11", "invalid rays (camera at NaN, at Inf): % pixels not a clean miss", 0.0, {0, 1}, invalidRays, "case");
    if (gpu) {
        results.push_back({"S8", "GPU BVH vs GPU brute force: % pixels that differ, random spheres/cones/triangles",
                           bvhAgainstBruteForce(*gpu, finiteGpu), -1, 0.0});
        results.push_back({"S10", "axis-aligned rays: BVH nodes per ray, exact-axis camera over one turned by 1e-3 rad",
                           axisAlignedCostRatio(*gpu, finiteGpu), -1, 2.0});
        results.push_back({"S13", "glass spheres from outside and inside (depth 6): % pixels whose ray-tree path differs from the reference's",
                           glassSignatureFlips(*gpu), -1, 0.0});
        for (double t : {0.0, 1e2, 1e3, 1e4}) {
            std::string what = "path flips vs the reference, H34 scene translated by T = " + formatNumber(t) + ", depth 0/1/2/3/6: ";
            double deepest = 0.0;
            for (int depth : {0, 1, 2, 3, 6}) {
                deepest = pathFlips(*gpu, t, depth);
                char v[32];
                std::snprintf(v, sizeof v, depth == 0 ? "%.3g" : "/%.3g", deepest);
                what += v;
            }
            results.push_back({"S15", what + " %", deepest, -1, t == 1e4 ? 0.05 : std::numeric_limits<double>::quiet_NaN()});
        }
        for (double t : {0.0, 1e3, 1e4, 1e5}) {
            char what[160];
            std::snprintf(what, sizeof what, "GPU vs CPU: %% showcase pixels off by > 1/255, translated by T = %g", t);
            double v = showcaseDisagreement(*gpu, t, finiteGpu, finiteCpu);
            results.push_back({"S14", what, v, -1, t == 0.0 || t == 1e5 ? 0.1 : std::numeric_limits<double>::quiet_NaN()});
        }
    }
    for (double n : {10.0, 1e3, 1e4, 1e5}) {
        char what[200];
        std::snprintf(what, sizeof what, "Phong highlight at n = %g: %% relative error (Vulkan's pow allowance %.3g %%)", n,
                      100.0 * (std::exp2(n * std::ldexp(1.0, -21)) - 1.0));
        results.push_back({"S16", what, gpu ? highlightError(vulkan, n, finiteGpu) : -1, highlightError(cpu, n, finiteCpu),
                           std::numeric_limits<double>::quiet_NaN()});
    }
    results.push_back({"S12", "NaN/Inf pixels over every render above", double(gpu ? finiteGpu.nonFinite : -1),
                       double(finiteCpu.nonFinite), 0.0});
    return results;
}

int runStability(const StabilityOptions& o) {
    std::unique_ptr<VulkanContext> context;
    if (!o.cpuOnly) context = std::make_unique<VulkanContext>(ContextOptions{.device = o.device});
    std::vector<StabilityResult> results = o.robustnessOnly ? std::vector<StabilityResult>{} : runStabilitySuite(context.get());
    std::printf("Stability suite (docs/stability.md); Vulkan device: %s\n\n", context ? context->info().name.c_str() : "none");
    std::printf("| case | metric | Vulkan | CPU reference | gate | |\n|---|---|---|---|---|---|\n");
    bool all = true;
    for (const StabilityResult& r : results) {
        all = all && r.pass();
        char vulkan[32] = "-", cpu[32] = "-", gate[64] = "report";
        if (r.vulkan >= 0) std::snprintf(vulkan, sizeof vulkan, "%.4g", r.vulkan);
        if (r.cpu >= 0) std::snprintf(cpu, sizeof cpu, "%.4g", r.cpu);
        if (r.gated()) std::snprintf(gate, sizeof gate, "<= %g", r.gate);
        if (r.gated() && r.vulkanGate >= 0) std::snprintf(gate, sizeof gate, "<= %g (Vulkan) / %g (CPU)", r.vulkanGate, r.gate);
        std::printf("| %s | %s | %s | %s | %s | %s |\n", r.id.c_str(), r.metric.c_str(), vulkan, cpu, gate,
                    !r.gated() ? "-" : r.pass() ? "pass" : "FAIL");
    }
    if (context) {
        const Scene timing = timingScene();
        std::printf("\nRobustness against speed (Vulkan): one robust technique at a time swapped for its naive "
                    "alternative; metrics as above (worst case, %%), Mrays/s on a %dx%d glass/mirror scene with a "
                    "%zu-triangle sphere (best of 3 rounds, variants interleaved)\n\n",
                    timing.width, timing.height, timing.triangles.size());
        std::printf("| variant | S1 far sphere | S2 t error | S3 ulp(R) | S4 acne | S6 leak | S7 watertight | S9 node misses | "
                    "S8 vs brute force | S10 axis cost | S11 invalid | S14 T=0 | S14 T=1e3 | S17 thin cones | S6 contact | S18 slab | "
                    "S19 T=1e4/1e5 | S5 within 8 ulps | Mrays/s | speed vs robust |\n"
                    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        std::vector<RobustnessRow> rows = measureRobustness(*context, {.quick = o.robustnessOnly});
        for (const RobustnessRow& r : rows) {
            std::printf("| %s | %.4g | %.3g | %.3g | %.4g | %.4g | %.4g | %.4g | %.4g | %.3g | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g | %.2f | %.3f |\n",
                        r.variant.c_str(), r.farSphere, r.sphereDistance, r.groundHeight, r.acne, r.leak, r.watertight,
                        r.nodeMisses, r.bruteForceMismatch, r.axisCost, r.invalidRays, r.agreement, r.agreementFar, r.thinCone,
                        r.contact, r.slab, r.translated, r.spawnWithin8, r.mraysPerSecond,
                        r.mraysPerSecond / rows.front().mraysPerSecond);
        }
    }
    return all ? 0 : 1;
}

}  // namespace eclair
