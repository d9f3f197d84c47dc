// gpu_render_options.h — what a Vulkan render may change beyond the scene: tile size, feature
// specialisation, naive techniques, node counting, pixel probes, progress reports and, for tests,
// lower limits.
#pragma once

#include <cstdint>
#include <optional>

#include "scene/bvh_builder.h"
#include "scene/pixel_window.h"
#include "scene/render_progress.h"

namespace eclair {

// GpuRenderOptions::cameraHitsFirst: no tile, the tiles the scene covers at most half of
// (frame_plan.h, splitsTile), or every tile.
enum class CameraHitSplit { Never, WhereSparse, Always };

struct GpuRenderOptions {
    // Pixels per tile side, one submit per tile; 0 = automatic: 512 (frame_plan.h, tileSideFor;
    // on lavapipe each submit costs its workers time: 128 was 5-50 % slower, docs/performance.md).
    std::uint32_t tileSize = 0;
    bool specialise = true;        // false: compile every feature in (to measure what that costs)
    // The specialization constants frozen into the SPIR-V and the code they switch off removed
    // before the driver compiles it (vulkan/specialized_spirv.h: lavapipe's setup 4x shorter);
    // false: the module as built, specialized by the driver. The image is the same.
    bool freezeSpirv = true;
    std::uint32_t naive = 0;       // gpu::kNaive* bits: robust techniques swapped for naive ones
    bool countNodes = false;       // count BVH node visits into RenderResult::bvhNodeVisits
    // Most BVH references a slanted cone is split into along its axis (scene/bvh_references.h);
    // 1: none. The image is the same for any value.
    std::uint32_t maxConePieces = 8;
    // The BVH builder's settings (bins, largest leaf, SAH costs), for the lab to tune them against
    // the kernel; the hits are the same for any, up to exact ties (the CPU reference keeps the defaults).
    BvhSettings bvh;
    // Keep compiled pipelines in files under pipelineCacheDirectory() (vulkan/pipeline_cache.h);
    // ECLAIR_PIPELINE_CACHE=0 in the environment turns it off too.
    bool pipelineCache = true;
    // Fill RenderResult::probes (each pixel centre's camera ray, hit and path signature) instead
    // of the image; needs render.aa mode none.
    bool probe = false;
    // Render only these pixels of the image (--crop, --tile K/N), each bit-identical to the whole
    // image's render on the same device; unset: the whole image.
    std::optional<PixelWindow> window;
    // Record the ray tree of this pixel sample (kSpecRecordTree) into RenderResult::rayTree;
    // sample -1: the pixel centre (render.aa mode none).
    struct TreeSample {
        int x = 0, y = 0, sample = -1;
    };
    std::optional<TreeSample> recordTree;
    // gpu::kCoherence* bits: Morton-ordered pixels, packet traversal of camera rays, leaves
    // tested in batches by shadow rays and by closest-hit rays, batches filled speculatively
    // (packets and speculation only where the device has subgroup vote and ballot), leaves
    // queued by closest-hit and by shadow rays (over batches where both are set). Unset:
    // defaultCoherence (kernel_specialization.h): on CPU devices Morton pixels and both queues;
    // else none.
    std::optional<std::uint32_t> coherence;
    // Shadow rays test the primitive that last blocked their light in the same workgroup before
    // any traversal (occluder_cache.glsl); false compiles the cache out. The image is the same.
    // Off by default: on a quiet lavapipe it saved node fetches but no time (SPD rings, balls,
    // gears, mount within 2 %) and cost 13-15 % where it rarely answers (the showcase's area
    // light, the bunny's shadow rays); docs/performance.md, "The occluder cache, measured quiet".
    bool occluderCache = false;
    // Tiles' workgroup rows dispatched in a spread order (TilePush::groupRowStride); the image is
    // the same. Unset: on for CPU devices, whose threads each take a contiguous run of workgroups.
    std::optional<bool> spreadGroupRows;
    // BVH nodes, primitives, materials, point lights and planes loaded as texels of storage texel
    // buffers (kSpecRecordTexels, kTexelRecordArrays; imageLoad, which lavapipe inlines, where a
    // uniform texel buffer's texelFetch was a call per texel), not from their storage buffers; the
    // image is the same. Unset: on for CPU devices (lavapipe loads a storage buffer lane by lane);
    // never for a chunked layout or more records than a view holds.
    std::optional<bool> recordTexels;
    // Which tiles trace their image pass as two (kPassCameraHits, then kPassShadeHits over the
    // pixels whose camera ray hit); the image is the same. Only the plain image (no antialiasing
    // or uniform, no probes, layers or recorded tree). Unset: WhereSparse on CPU devices (lavapipe
    // runs every branch for all lanes, so sky pixels beside the scene pay for its shading), Never
    // on GPUs.
    std::optional<CameraHitSplit> cameraHitsFirst;
    // Adaptive refinement: the most lanes of one subgroup that trace one pixel's consecutive
    // samples in one dispatch, a sample each (kSpecSampleLanes; a power of two dividing the least
    // subgroup size); 1: a dispatch per sample index, a lane per pixel. The image is the same bit for bit.
    // Unset: kernel_specialization.h, sampleLanesFor (8 where the device can).
    std::optional<std::uint32_t> sampleLanes;
    // gpu::kLayer*: the image holds that layer (`render --aov`) instead of the radiance.
    std::uint32_t layer = 0;

    // Tests only, to reach at small sizes what large scenes do:
    // a record buffer (primitives, vertex normals, BVH nodes, primitive ids) holds at most this
    // many bytes; larger arrays are split into chunks (record_layout.h). 0: as the device allows.
    std::uint64_t testRecordBufferBytes = 0;
    // Each memory heap offers at most this many bytes. 0: what the device reports.
    std::uint64_t testHeapBytes = 0;
    // Called after every tile's submit and every adaptive level's (which then gets a submit of
    // its own), with the ray counters read back alongside.
    RenderProgressCallback progress;
};

}  // namespace eclair
