// cpu_renderer.h — the reference renderer: the lecture's recursive ray tree in double precision,
// multithreaded over rows. Shares the Scene with the Vulkan backend, nothing else.
#pragma once

#include "cpu/cpu_geometry.h"
#include "scene/camera_basis.h"
#include "scene/pixel_window.h"
#include "scene/render_progress.h"
#include "scene/render_result.h"
#include "scene/scene.h"

namespace eclair {

// What tracing one camera sample adds up: rays by kind, the sample's ray-tree hash (what it hit
// at each node, the branch, the shadow-ray outcomes) for adaptive antialiasing, and its path
// signature (shaders/path_signature.h), which the shader's probes compute alike.
struct Tally {
    RayCounts counts;
    std::uint32_t hash = 0;
    std::uint32_t signature = 0;
    std::uint32_t shadowBits = 0;  // of the current hit: bit i set when point light i was blocked
    bool blocked = false;          // the last shadow ray was blocked
};

class CpuRenderer {
public:
    // threads = 0: one per hardware thread. Builds the reference's BVH unless brute force.
    explicit CpuRenderer(const Scene& scene, unsigned threads = 0,
                         cpu::PrimitiveSearch search = cpu::PrimitiveSearch::Bvh);
    CpuRenderer(const CpuRenderer&) = delete;  // geometry_ refers to scene_
    CpuRenderer& operator=(const CpuRenderer&) = delete;

    // `progress`, when set, is called from this thread about every 0.1 s and after each pass.
    RenderResult render(const RenderProgressCallback& progress = {}) const;
    // The pixels of `window` only, each as the whole image's render has it (adaptive refinement
    // runs over the window grown by adaptiveHalo).
    RenderResult render(const PixelWindow& window, const RenderProgressCallback& progress = {}) const;

    // The path signature (Tally::signature) of every pixel centre's ray tree, row-major: what the
    // shader's probes report as PixelProbe::signature.
    std::vector<std::uint32_t> pixelSignatures() const;

    // The scene as the reference traces it: translated so that the camera sits at the origin
    // (camera_relative.h); geometry() answers rays in these coordinates.
    const Scene& scene() const { return scene_; }
    const cpu::SceneGeometry& geometry() const { return geometry_; }
    // "CPU reference (N threads, double)": RenderResult::device.
    std::string deviceName() const;
    unsigned threads() const { return threads_; }

    // The radiance of one camera ray through pixel (x, y)'s centre (for tests).
    Vec3 tracePixel(int x, int y, Tally& tally) const;
    // The radiance of the camera ray through film position (fx, fy), in pixels from the image's
    // top-left corner.
    Vec3 traceSample(double fx, double fy, Tally& tally) const;

private:
    // Intensity returned along `ray`, a node of the ray tree at `depth` with path `weight` and
    // signature path `path`.
    Vec3 trace(const cpu::Ray& ray, int depth, std::uint32_t path, double weight, Tally& tally) const;
    // A child ray: traced only while its weight is positive and >= min_weight.
    Vec3 traceChild(const cpu::Ray& ray, int depth, std::uint32_t path, double weight, Tally& tally,
                    std::uint64_t RayCounts::*kind) const;
    // ka Sd Ia + sum over light samples of f(d) Il (kd Sd N.L + W Ss (V.R)^n), shadowed.
    // Shadow rays start at shadowOrigin; n is the shading normal facing v.
    Vec3 localIllumination(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n, const Vec3& v,
                           const Material& m, Tally& tally) const;
    Vec3 lightSample(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n, const Vec3& v,
                     const Material& m,
                     const Vec3& position, const Vec3& intensity, const Vec3& attenuation,
                     Tally& tally) const;
    cpu::Ray cameraRay(double fx, double fy) const;
    // One pass over rows or a work list, and whom to tell how far it is.
    struct Pass {
        const RenderProgressCallback* progress = nullptr;
        int index = 0;
        int count = 1;
    };
    // The antialiasing modes (cpu_pixel_sampling.cpp): one sample at each pixel centre, N
    // uniform samples, adaptive refinement. Each fills result.image and result.rays.
    // result.window says which pixels.
    void renderCentres(RenderResult& result, const RenderProgressCallback& progress) const;
    void renderUniform(RenderResult& result, const RenderProgressCallback& progress) const;
    void renderAdaptive(RenderResult& result, const RenderProgressCallback& progress) const;
    // Runs body(i, tally) for every i in [0, count) on threads_ threads (rows, or the pixels of
    // a work list) and adds the tallies to `rays`, reporting the pass's progress meanwhile.
    // (The default names every member: Clang 14 refuses `= {}` here, before the class is complete,
    // which broke the fuzz build.)
    template <typename Body>
    void forEachIndex(std::size_t count, RayCounts& rays, Body&& body, const Pass& pass = Pass{nullptr, 0, 1}) const;

    Scene scene_;  // camera-relative (cameraRelative), in double
    unsigned threads_;
    cpu::SceneGeometry geometry_;
    CameraBasis camera_;
};

}  // namespace eclair
