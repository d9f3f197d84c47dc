// cpu_renderer.h — the reference renderer: the lecture's recursive ray tree in double precision,
// multithreaded over rows. Shares the Scene with the Vulkan backend, nothing else.
#pragma once

#include <algorithm>
#include <iterator>

#include <glm/vec2.hpp>

#include "cpu/cpu_geometry.h"
#include "scene/camera_basis.h"
#include "scene/pixel_window.h"
#include "scene/render_progress.h"
#include "scene/ray_tree.h"
#include "scene/render_layers.h"
#include "scene/render_result.h"
#include "scene/scene.h"

namespace eclair {

// One camera sample's share of the term layers (render_layers.h order) and its first hit.
struct SampleTerms {
    SampleTerms() { std::fill(std::begin(term), std::end(term), Vec3(0.0)); }
    Vec3 term[kTermLayerCount];
    bool hit = false;
    double depth = 0.0;  // camera-ray distance to the first hit
    Vec3 normal{0.0};    // shading normal there, facing the camera
    Vec3 albedo{0.0};    // Sd of the material there
};

// One pixel's layer sums over its samples, each sample's terms scaled by what clamping did to it.
struct PixelLayerSums {
    PixelLayerSums() { std::fill(std::begin(term), std::end(term), Vec3(0.0)); }
    Vec3 term[kTermLayerCount];
    int samples = 0;
    int hits = 0;
    double depth = 0.0;
    Vec3 normal{0.0}, albedo{0.0};
};

// The ambient, diffuse and specular parts of a local colour.
struct LocalTerms {
    Vec3 ambient{0.0};
    Vec3 diffuse{0.0};
    Vec3 specular{0.0};
};

// What tracing one camera sample adds up: rays by kind, the sample's ray-tree hash (what it hit
// at each node, the branch, the shadow-ray outcomes) for adaptive antialiasing, and its path
// signature (shaders/path_signature.h), which the shader's probes compute alike.
struct Tally {
    RayCounts counts;
    std::uint32_t hash = 0;
    std::uint32_t signature = 0;
    std::uint32_t shadowBits = 0;  // of the current hit: bit i set when point light i was blocked
    bool blocked = false;          // the last shadow ray was blocked
    RayNode* node = nullptr;       // explainSample: the node being traced, else null
    SampleTerms* terms = nullptr;  // layers: the camera node's terms, else null
};

class CpuRenderer {
public:
    // threads = 0: one per hardware thread. Builds the reference's BVH unless brute force.
    explicit CpuRenderer(const Scene& scene, unsigned threads = 0,
                         cpu::PrimitiveSearch search = cpu::PrimitiveSearch::Bvh);
    CpuRenderer(const CpuRenderer&) = delete;  // geometry_ refers to scene_
    CpuRenderer& operator=(const CpuRenderer&) = delete;

    // `progress`, when set, is called from this thread about every 0.1 s and after each pass.
    // `layers` fills RenderResult::layers (render_layers.h), in that order.
    RenderResult render(const RenderProgressCallback& progress = {}, const std::vector<RenderLayer>& layers = {}) const;
    // The pixels of `window` only, each as the whole image's render has it (adaptive refinement
    // runs over the window grown by adaptiveHalo); layers cover the window too.
    RenderResult render(const PixelWindow& window, const RenderProgressCallback& progress = {},
                        const std::vector<RenderLayer>& layers = {}) const;

    // The ray tree of pixel (x, y)'s sample `sample` (its centre when -1, the only sample
    // without antialiasing), every term recorded; root.intensity is the sample's radiance.
    ExplainedSample explainSample(int x, int y, int sample) const;

    // The radiance of the camera ray through film position (fx, fy), unclamped, with its terms
    // (whose sum it is) and first hit in `terms`.
    Vec3 traceTerms(double fx, double fy, SampleTerms& terms) const;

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
                    std::uint64_t RayCounts::*kind, RayNodeKind nodeKind) const;
    // ka Sd Ia + sum over light samples of f(d) Il (kd Sd N.L + W Ss (V.R)^n), shadowed.
    // Shadow rays start at shadowOrigin; n is the shading normal facing v. Also adds the three
    // parts to `parts` and, when tally.node is set, one LightTerm per light to it.
    Vec3 localIllumination(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n, const Vec3& v,
                           const Material& m, Tally& tally, LocalTerms& parts) const;
    Vec3 lightSample(const Vec3& p, const Vec3& shadowOrigin, const Vec3& n, const Vec3& v,
                     const Material& m,
                     const Vec3& position, const Vec3& intensity, const Vec3& attenuation,
                     Tally& tally, LocalTerms& parts, LightTerm* record) const;
    // Film position of pixel (x, y)'s sample `sample` (-1: the centre).
    glm::dvec2 samplePosition(int x, int y, int sample) const;
    cpu::Ray cameraRay(double fx, double fy) const;
    // One pass over rows or a work list, and whom to tell how far it is.
    struct Pass {
        const RenderProgressCallback* progress = nullptr;
        int index = 0;
        int count = 1;
    };
    // The antialiasing modes (cpu_pixel_sampling.cpp): one sample at each pixel centre, N
    // uniform samples, adaptive refinement. Each fills result.image and result.rays.
    // result.window says which pixels. With `sums` (one entry per pixel of the window), each
    // also adds every sample's layers to its pixel's entry.
    using LayerSums = std::vector<PixelLayerSums>;
    void renderCentres(RenderResult& result, const RenderProgressCallback& progress, LayerSums* sums) const;
    void renderUniform(RenderResult& result, const RenderProgressCallback& progress, LayerSums* sums) const;
    void renderAdaptive(RenderResult& result, const RenderProgressCallback& progress, LayerSums* sums) const;
    // One camera sample at film position (fx, fy), clamped to [0, 1] when `clamped`; with
    // `sums`, its terms (scaled as the clamp scaled it) and first hit are added there.
    Vec3 shadeSample(double fx, double fy, bool clamped, Tally& tally, PixelLayerSums* sums) const;
    // Runs body(i, tally) for every i in [0, count) on threads_ threads (rows, or the pixels of
    // a work list) and adds the tallies to `rays`, reporting the pass's progress meanwhile.
    // (The default names every member: Clang 14 refuses `= {}` here, before the class is complete,
    // which broke the fuzz build.)
    template <typename Body>
    void forEachIndex(std::size_t count, RayCounts& rays, Body&& body, const Pass& pass = Pass{nullptr, 0, 1}) const;

    Scene scene_;  // camera-relative (cameraRelative), in double
    Vec3 worldOrigin_;  // cameraRelativeOrigin of the scene given: explained trees are moved back by it
    unsigned threads_;
    cpu::SceneGeometry geometry_;
    CameraBasis camera_;
};

}  // namespace eclair
