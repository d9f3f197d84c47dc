// render_result.h — what a backend returns: the image and what it cost.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bvh_builder.h"
#include "gpu_types.h"
#include "image.h"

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

struct RenderResult {
    Image image;
    RayCounts rays;
    std::string device;         // "CPU reference (N threads)" or the Vulkan device name
    double setupSeconds = 0.0;  // BVH build; Vulkan: also packing, upload, pipeline creation
    double renderSeconds = 0.0; // tracing, including readback
    BvhStats bvh;               // the tree the backend traced (build time included)
    std::vector<std::uint64_t> adaptiveLevelPixels;  // adaptive AA: pixels refined at level 1, 2, ...
    double adaptiveDetectSeconds = -1.0;  // adaptive AA: detection + list building (-1: not timed)
    std::uint64_t bvhNodeVisits = 0;      // Vulkan with GpuRenderOptions::countNodes
    std::vector<gpu::PixelProbe> probes;  // Vulkan with GpuRenderOptions::probe, row-major
};

}  // namespace eclair
