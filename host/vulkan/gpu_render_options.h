// gpu_render_options.h — what a Vulkan render may change beyond the scene: tile size, feature
// specialisation, naive techniques, node counting, pixel probes and progress reports.
#pragma once

#include <cstdint>

#include "scene/render_progress.h"

namespace eclair {

struct GpuRenderOptions {
    // Pixels per tile side, one submit per tile; 0 = automatic: 128 on a CPU device (lavapipe:
    // small tiles reuse their output memory, 8.1 vs 6.8 Mrays/s at 256 on the bunny), 512 on a GPU.
    std::uint32_t tileSize = 0;
    bool specialise = true;        // false: compile every feature in (to measure what that costs)
    std::uint32_t naive = 0;       // gpu::kNaive* bits: robust techniques swapped for naive ones
    bool countNodes = false;       // count BVH node visits into RenderResult::bvhNodeVisits
    // Fill RenderResult::probes (each pixel centre's camera ray, hit and path signature) instead
    // of the image; needs render.aa mode none.
    bool probe = false;
    // Called after every tile's submit and every adaptive level's (which then gets a submit of
    // its own), with the ray counters read back alongside.
    RenderProgressCallback progress;
};

}  // namespace eclair
