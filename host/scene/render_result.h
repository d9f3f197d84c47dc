// render_result.h — what a backend returns: the image and what it cost.
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/bvh_builder.h"
#include "scene/image.h"
#include "scene/pixel_window.h"
#include "scene/ray_tree.h"
#include "scene/render_layers.h"

namespace eclair {

struct RayCounts {
    std::uint64_t camera = 0;
    std::uint64_t shadow = 0;
    std::uint64_t reflected = 0;  // includes mirror rays replacing a totally reflected refraction
    std::uint64_t refracted = 0;

    std::uint64_t total() const { return camera + shadow + reflected + refracted; }
    RayCounts& operator+=(const RayCounts& o) {
        camera += o.camera;
        shadow += o.shadow;
        reflected += o.reflected;
        refracted += o.refracted;
        return *this;
    }
};

// Million rays per second; 0 for a zero time.
inline double mraysPerSecond(std::uint64_t rays, double seconds) {
    return seconds > 0.0 ? double(rays) / seconds * 1e-6 : 0.0;
}

// The two renderers: the Vulkan compute shaders, and the double-precision CPU reference.
enum class Backend { Vulkan, Cpu };

// What the stability suite reads of a pixel's centre ray instead of its colour (Vulkan, with
// GpuRenderOptions::probe): the camera ray as the shader built it, the distance and point of its
// closest hit as the shader found them (float, as the shader computed them), and the ray tree's
// path signature (shaders/path_signature.h), comparable with CpuRenderer::pixelSignatures.
struct PixelProbe {
    glm::vec3 direction{0.0f};   // the camera ray's unit direction (from the camera position)
    float t = -1.0f;             // closest-hit distance; -1 for a miss
    glm::vec3 point{0.0f};       // the hit point the shading used (refined for spheres and cones)
    std::uint32_t signature = 0;
};

// BVH nodes fetched and primitives tested by kind, summed over the rays of one class.
struct TraversalCounts {
    std::uint64_t nodes = 0;
    std::uint64_t spheres = 0;
    std::uint64_t triangles = 0;
    std::uint64_t cones = 0;
    std::uint64_t planes = 0;
};

// The ray classes of RenderResult::traversal, in its order.
enum class TraversalClass { Camera, Shadow, Secondary };

struct RenderResult {
    Image image;                // the window's pixels (the whole image unless cropped)
    PixelWindow window;         // where `image` lies in the full image
    RayCounts rays;
    std::string device;         // "CPU reference (N threads)" or the Vulkan device name
    double setupSeconds = 0.0;  // BVH build; Vulkan: also packing, upload, pipeline creation
    double renderSeconds = 0.0; // tracing, including readback
    double renderCpuSeconds = 0.0;  // Vulkan: the process's CPU time meanwhile (lavapipe's threads count)
    BvhStats bvh;               // the tree the backend traced (build time included)
    std::vector<std::uint64_t> adaptiveLevelPixels;  // adaptive AA: pixels refined at level 1, 2, ...
    std::uint64_t adaptiveDenseBlocks = 0;  // adaptive AA: blocks of the image grid made dense after the base pass
    std::uint64_t adaptiveThinFeaturePixels = 0;  // adaptive AA: pixels listed for thin features (thin_features.h)
    double adaptiveDetectSeconds = -1.0;  // adaptive AA: detection + list building (-1: not timed)
    // Vulkan adaptive AA: each level's refinement dispatches, from GPU timestamps (empty: not timed)
    std::vector<double> adaptiveLevelSeconds;
    std::uint64_t bvhNodeVisits = 0;      // Vulkan with GpuRenderOptions::countNodes
    // Vulkan with GpuRenderOptions::probe: spawned rays (shadow, mirror, refracted) that start
    // within 8 and within 64 float ulps of max|P_i| of their hit point P (docs/stability.md, S5).
    std::uint64_t spawnsWithin8Ulps = 0, spawnsWithin64Ulps = 0;
    std::array<TraversalCounts, 3> traversal{};  // the same, by TraversalClass; secondary: reflected + refracted
    std::uint64_t occluderCacheHits = 0;    // Vulkan with countNodes: shadow rays the occluder cache answered
    std::vector<PixelProbe> probes;         // Vulkan with GpuRenderOptions::probe, row-major
    std::vector<std::string> notes;         // what the user should know (a pipeline cache file ignored)
    int warmPipelines = 0;                  // Vulkan: pipelines compiled from a pipeline cache file
    std::vector<LayerValues> layers;        // the layers asked for (render_layers.h), in that order
    std::optional<RayNode> rayTree;         // Vulkan with GpuRenderOptions::recordTree: the shader's tree
};

// Adds a band's (a piece of one render: resumable bands, --devices) counts to the render's
// total: rays, setup time, node visits, the adaptive levels' pixels, dense blocks and
// thin-feature pixels; the tree is the band's. Each band's counts include its halo's.
inline void addBandCounts(RenderResult& total, const RenderResult& band) {
    total.rays += band.rays;
    total.setupSeconds += band.setupSeconds;
    total.bvh = band.bvh;
    total.bvhNodeVisits += band.bvhNodeVisits;
    total.adaptiveLevelPixels.resize(std::max(total.adaptiveLevelPixels.size(), band.adaptiveLevelPixels.size()));
    for (std::size_t i = 0; i < band.adaptiveLevelPixels.size(); ++i) total.adaptiveLevelPixels[i] += band.adaptiveLevelPixels[i];
    total.adaptiveDenseBlocks += band.adaptiveDenseBlocks;
    total.adaptiveThinFeaturePixels += band.adaptiveThinFeaturePixels;
}

}  // namespace eclair
