#include "lab/stability_probes.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "cpu/cpu_renderer.h"
#include "scene/camera_basis.h"
#include "vulkan/gpu_scene.h"

namespace eclair {
namespace {

using Real = long double;  // 64-bit mantissa on x86: exact enough to judge float and double
using RealVec = glm::vec<3, Real>;

RealVec real(const Vec3& v) { return RealVec(Real(v.x), Real(v.y), Real(v.z)); }

// As the shader holds a double value: rounded to float.
Vec3 asFloat(const Vec3& v) { return Vec3(glm::vec3(v)); }

// Nearest root t > 0 of |o + t d - c| = r, d as given (not assumed unit); -1 when there is none.
Real exactSphereDistance(const Vec3& origin, const Vec3& direction, const Vec3& centre, double radius) {
    const RealVec f = real(origin) - real(centre), d = real(direction);
    const Real a = glm::dot(d, d), b = glm::dot(f, d), c = glm::dot(f, f) - Real(radius) * Real(radius);
    const Real discriminant = b * b - a * c;
    if (discriminant < 0) return -1;
    const Real q = -(b + std::copysign(std::sqrt(discriminant), b));
    Real t0 = q / a, t1 = q != 0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    return t0 > 0 ? t0 : t1 > 0 ? t1 : -1;
}

// An open cone as the exact tests read it: unit axis from the base, length, radii.
struct RealCone {
    RealVec base, axis;
    Real length, baseRadius, apexRadius;
};

RealCone realCone(const Cone& c) {
    const RealVec axis = real(c.apex) - real(c.base);
    const Real length = glm::length(axis);
    return {real(c.base), axis / length, length, Real(c.baseRadius), Real(c.apexRadius)};
}

// As the GPU holds a cone (gpu_scene.cpp): base, unit axis, length and radii rounded to float.
RealCone floatCone(const Cone& c) {
    const Vec3 axis = c.apex - c.base;
    const double length = glm::length(axis);
    return {real(asFloat(c.base)), real(asFloat(axis / length)), Real(float(length)), Real(float(c.baseRadius)),
            Real(float(c.apexRadius))};
}

// Whether o + t d, t > 0, meets the open cone: the roots of the surface's quadratic in t (with
// d as given), each kept when its height along the axis lies on the cone.
bool exactConeHit(const RealVec& o, const RealVec& d, const RealCone& cone) {
    const Real slope = (cone.apexRadius - cone.baseRadius) / cone.length;
    const RealVec rel = o - cone.base;
    const Real h0 = glm::dot(rel, cone.axis), dh = glm::dot(d, cone.axis);
    const RealVec across = rel - h0 * cone.axis, dAcross = d - dh * cone.axis;
    const Real radius0 = cone.baseRadius + slope * h0;
    const Real qa = glm::dot(dAcross, dAcross) - slope * slope * dh * dh;
    const Real qb = 2 * (glm::dot(across, dAcross) - slope * dh * radius0);
    const Real qc = glm::dot(across, across) - radius0 * radius0;
    const Real disc = qb * qb - 4 * qa * qc;
    if (disc < 0 || qa == 0) return false;
    for (Real root : {(-qb - std::sqrt(disc)) / (2 * qa), (-qb + std::sqrt(disc)) / (2 * qa)}) {
        const Real h = h0 + root * dh;
        if (root > 0 && h >= 0 && h <= cone.length) return true;
    }
    return false;
}

// The exact answer for one ray: +1 hit, 0 miss, -1 a tie (the answer changes when the origin
// moves by `tie` across the ray in either of two directions).
int exactConeClass(const RealVec& o, const RealVec& d, const RealCone& cone, double tie) {
    const RealVec across = glm::normalize(glm::cross(d, cone.axis)), up = glm::normalize(glm::cross(d, across));
    const bool hit = exactConeHit(o, d, cone);
    for (const RealVec& e : {across, -across, up, -up}) {
        if (exactConeHit(o + Real(tie) * e, d, cone) != hit) return -1;
    }
    return hit ? 1 : 0;
}

}  // namespace

Material emitting() {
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

Scene sphereScene(const Vec3& centre, double radius, const Camera& camera, int size) {
    Scene s;
    s.width = s.height = size;
    s.camera = camera;
    s.ambient = Vec3(1.0);
    s.render.maxDepth = 0;
    s.render.shadows = false;
    s.materials.push_back(emitting());
    s.spheres.push_back({centre, radius, 0});
    return s;
}

Scene farSphereScene(double distance) {
    const double fov = 2.0 * std::atan(1.25 / distance) * 180.0 / std::numbers::pi;
    return sphereScene(Vec3(0.0), 1.0, Camera{{0, 0, -distance}, {0, 0, 0}, {0, 1, 0}, fov}, 101);
}

Vec3 cameraDirection(const Scene& s, int x, int y) {
    return cameraBasis(s.camera, s.width, s.height).direction(x + 0.5, y + 0.5);
}

namespace {
// Renders with `options` plus probe = true.
RenderResult probed(GpuRenderer& gpu, const Scene& s, GpuRenderOptions options) {
    options.probe = true;
    return gpu.render(s, options);
}

// The scene in the coordinates the GPU's records and probes use (camera-relative unless the
// options ask for world coordinates).
Scene gpuCoordinates(const Scene& s, const GpuRenderOptions& options) {
    return packedCoordinates(s, (options.naive & gpu::kNaiveWorldCoordinates) == 0);
}
}  // namespace

BackendPair sphereDistanceError(GpuRenderer* gpu, const Scene& s, const GpuRenderOptions& options) {
    const Vec3 centre = s.spheres.front().center, from = s.camera.from;
    const double radius = s.spheres.front().radius;
    BackendPair e;
    e.cpu = 0.0;
    const CpuRenderer reference(s);
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            const Vec3 d = cameraDirection(s, x, y);
            const Real exact = exactSphereDistance(from, d, centre, radius);
            const auto hit = reference.geometry().nearestHit({reference.scene().camera.from, d});
            if (exact > 0 && hit) e.cpu = std::max(e.cpu, double(std::abs(Real(hit->t) - exact) / exact));
        }
    }
    if (!gpu) return e;
    e.vulkan = 0.0;
    const RenderResult r = probed(*gpu, s, options);
    const Scene packed = gpuCoordinates(s, options);
    for (const PixelProbe& p : r.probes) {
        if (p.t < 0.0f) continue;
        const Real exact = exactSphereDistance(asFloat(packed.camera.from), Vec3(p.direction),
                                               asFloat(packed.spheres.front().center), double(float(radius)));
        if (exact > 0) e.vulkan = std::max(e.vulkan, double(std::abs(Real(p.t) - exact) / exact));
    }
    return e;
}

Scene thinConeScene(double ratio, const Vec3& centre, bool tapered) {
    const double r = 1.0, distance = ratio * r;
    const Vec3 axis = glm::normalize(Vec3(1.0, 0.35, 0.25));
    const double fov = 2.0 * std::atan(1.6 * r / distance) * 180.0 / std::numbers::pi;
    Scene s = sphereScene(centre, r, Camera{centre + Vec3(0.1 * r, 0.2 * r, -distance), centre, {0, 1, 0}, fov}, 101);
    s.spheres.clear();
    s.cones.push_back({centre - 4.0 * r * axis, tapered ? 1.3 * r : r, centre + 4.0 * r * axis, tapered ? 0.4 * r : r, 0});
    return s;
}

BackendPair thinConeMisclassified(GpuRenderer* gpu, const Scene& s, const GpuRenderOptions& options) {
    const Cone& cone = s.cones.front();
    const double tie = 1e-5 * std::min(cone.baseRadius, cone.apexRadius);
    BackendPair e;
    auto percent = [](long wrong, long counted) { return counted ? 100.0 * double(wrong) / double(counted) : 0.0; };
    {
        const CpuRenderer reference(s);
        const RealCone exact = realCone(cone);
        long wrong = 0, counted = 0;
        for (int y = 0; y < s.height; ++y) {
            for (int x = 0; x < s.width; ++x) {
                const Vec3 d = cameraDirection(s, x, y);
                const int truth = exactConeClass(real(s.camera.from), real(d), exact, tie);
                if (truth < 0) continue;
                ++counted;
                wrong += (truth == 1) != reference.geometry().nearestHit({reference.scene().camera.from, d}).has_value();
            }
        }
        e.cpu = percent(wrong, counted);
    }
    if (!gpu) return e;
    const Scene packed = gpuCoordinates(s, options);
    const RealCone exact = floatCone(packed.cones.front());
    const RealVec origin = real(asFloat(packed.camera.from));
    long wrong = 0, counted = 0;
    for (const PixelProbe& p : probed(*gpu, s, options).probes) {
        const int truth = exactConeClass(origin, real(Vec3(p.direction)), exact, tie);
        if (truth < 0) continue;
        ++counted;
        wrong += (truth == 1) != (p.t >= 0.0f);
    }
    e.vulkan = percent(wrong, counted);
    return e;
}

BackendPair groundHeightError(GpuRenderer* gpu, double radius, const GpuRenderOptions& options) {
    const Vec3 centre(0.0, -radius, 0.0);
    const double ulp = double(std::nextafter(float(radius), std::numeric_limits<float>::infinity()) - float(radius));
    auto height = [&](const Vec3& p, const Scene& frame) {  // |p - centre| - R, exactly, in that frame
        return double(std::abs(glm::length(real(p) - real(frame.spheres.front().center)) - Real(radius))) / ulp;
    };
    BackendPair e{gpu ? 0.0 : -1.0, 0.0};
    for (double distance : {0.5, 2.0, 10.0, 100.0}) {
        // The ground point `distance` away along z, and a narrow view around it.
        const double drop = radius - std::sqrt(radius * radius - distance * distance);
        const Scene s = sphereScene(centre, radius, Camera{{0, 1, 0}, {0, -drop, distance}, {0, 1, 0}, 2.0}, 16);
        const CpuRenderer reference(s);
        for (int y = 0; y < s.height; ++y) {
            for (int x = 0; x < s.width; ++x) {
                const auto hit = reference.geometry().nearestHit({reference.scene().camera.from, cameraDirection(s, x, y)});
                if (hit) e.cpu = std::max(e.cpu, height(hit->point, reference.scene()));
            }
        }
        if (!gpu) continue;
        const Scene packed = gpuCoordinates(s, options);
        for (const PixelProbe& p : probed(*gpu, s, options).probes) {
            if (p.t >= 0.0f) e.vulkan = std::max(e.vulkan, height(Vec3(p.point), packed));
        }
    }
    return e;
}

double signatureFlips(GpuRenderer& gpu, const Scene& scene) {
    const std::vector<std::uint32_t> reference = CpuRenderer(scene).pixelSignatures();
    const RenderResult r = probed(gpu, scene, {});
    long flips = 0;
    for (std::size_t i = 0; i < reference.size(); ++i) flips += r.probes[i].signature != reference[i];
    return 100.0 * double(flips) / double(reference.size());
}

double glassSignatureFlips(GpuRenderer& gpu) {
    Scene s;
    s.width = 96;
    s.height = 72;
    s.ambient = Vec3(0.2);
    s.background = {0.1, 0.2, 0.4};
    s.render.maxDepth = 6;
    Material glass;
    glass.ka = glass.kd = 0.02;
    glass.ks = 0.5;
    glass.shininess = 80;
    glass.kr = 0.1;
    glass.kt = 0.9;
    glass.ior = 1.5;
    Material floor;
    floor.kd = 0.8;
    floor.ka = 0.2;
    s.materials = {glass, floor};
    s.spheres.push_back({{0, 0, 0}, 1.0, 0});
    s.spheres.push_back({{1.6, -0.4, 1.5}, 0.6, 0});
    s.spheres.push_back({{0, 0, 0}, 4.0, 0});  // a glass shell around everything
    s.planes.push_back({{0, -1, 0}, {0, 1, 0}, 1});
    s.pointLights.push_back({{2, 3, -2}, Vec3(0.8), {1, 0, 0}});
    double worst = 0.0;
    // From inside the shell at two places: rays exit the shell or are totally reflected in it,
    // and enter and leave the small spheres.
    for (const Camera& c : {Camera{{0.4, 0.6, -3.0}, {0, 0, 0}, {0, 1, 0}, 50.0},
                            Camera{{-2.5, 1.5, 1.0}, {1.6, -0.4, 1.5}, {0, 1, 0}, 60.0}}) {
        s.camera = c;
        worst = std::max(worst, signatureFlips(gpu, s));
    }
    // From outside, without the shell.
    s.spheres.pop_back();
    s.camera = {{0.5, 1.0, -6.0}, {0.3, -0.2, 0.5}, {0, 1, 0}, 40.0};
    return std::max(worst, signatureFlips(gpu, s));
}

double pathFlips(GpuRenderer& gpu, double offset, int maxDepth) {
    const Vec3 c(offset);
    Scene s;
    s.width = s.height = 128;
    s.camera = {c + Vec3(0, 1.5, -7), c + Vec3(0, 0.2, 0), {0, 1, 0}, 45.0};
    s.ambient = Vec3(0.1);
    s.background = {0.05, 0.05, 0.1};
    s.render.maxDepth = maxDepth;
    Material diffuse;
    diffuse.kd = 0.8;
    diffuse.ka = 0.2;
    diffuse.ks = 0.3;
    diffuse.shininess = 30;
    Material mirror = diffuse;
    mirror.kr = 0.9;
    Material glass = diffuse;
    glass.kd = 0.05;
    glass.kr = 0.1;
    glass.kt = 0.85;
    glass.ior = 1.5;
    s.materials = {diffuse, mirror, glass};
    s.spheres.push_back({c + Vec3(-2.2, 0, 0.5), 1.0, 0});
    s.spheres.push_back({c + Vec3(2.2, 0.1, 0.8), 1.1, 1});
    s.spheres.push_back({c + Vec3(-0.3, -0.2, -1.2), 0.8, 2});
    s.spheres.push_back({c + Vec3(0.8, 0.6, 1.6), 0.7, 2});
    s.planes.push_back({c + Vec3(0, -1, 0), {0, 1, 0}, 0});
    s.pointLights.push_back({c + Vec3(3, 6, -4), Vec3(0.9), {1, 0, 0}});
    return signatureFlips(gpu, s);
}

double nodeFalseMisses(const SceneRender& bvh, const SceneRender& bruteForce, double offset) {
    const Vec3 centre(offset);
    std::mt19937 rng(9009);
    std::uniform_real_distribution<double> depth(200.0, 300.0);
    Scene s;
    s.width = s.height = 64;
    s.camera = {centre, centre + Vec3(0.31, 0.17, 1.0), {0, 1, 0}, 40.0};
    s.background = {1, 0, 1};
    s.ambient = Vec3(1.0);
    s.render.maxDepth = 0;
    s.render.shadows = false;
    s.materials.push_back(emitting());
    const double pixelAngle = 2.0 * cameraBasis(s.camera, s.width, s.height).tanHalfFov / s.height;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            const double t = depth(rng);
            const Vec3 aim = s.camera.from + t * cameraDirection(s, x, y);
            const double side = 0.3 * t * pixelAngle;  // well inside the pixel's own footprint
            const int flat = int(rng() % 3);          // the axis the triangle (and its box) is flat in
            Vec3 e1(0.0), e2(0.0);
            e1[(flat + 1) % 3] = (rng() & 1) ? side : -side;
            e2[(flat + 2) % 3] = (rng() & 1) ? side : -side;
            Triangle tri;
            if (rng() & 1) {
                tri.vertex = {aim, aim + e1, aim + e2};  // aimed at a corner of the box
            } else {
                tri.vertex = {aim - 0.5 * e1, aim + 0.5 * e1, aim - 0.5 * e1 + e2};  // at an edge's midpoint
            }
            s.triangles.push_back(tri);
        }
    }
    const RenderResult a = bvh(s), b = bruteForce(s);
    long hits = 0, missed = 0;
    for (std::size_t i = 0; i < a.image.pixels.size(); ++i) {
        const bool hitA = Vec3(a.image.pixels[i]) != s.background, hitB = Vec3(b.image.pixels[i]) != s.background;
        hits += hitB;
        missed += hitA != hitB;
    }
    return hits ? 100.0 * double(missed) / double(hits) : 0.0;
}

}  // namespace eclair
