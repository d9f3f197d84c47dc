// frame_plan.h — the shape of one render: image size, tile side and which outputs the trace mode
// needs, and the bytes of each output buffer. The tile side is clamped so that a tile's output
// records fit one binding (maxStorageBufferRange) and no tile is larger than the image.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/pixel_window.h"
#include "scene/scene.h"
#include "scene/thin_features.h"
#include "vulkan/gpu_render_options.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

struct FramePlan {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t tile = 0;  // pixels per tile side, at least one workgroup
    bool adaptive = false;   // render.aa mode adaptive: whole-image pixel samples and work lists
    bool probe = false;      // GpuRenderOptions::probe: PixelProbes instead of radiance
    bool recordTree = false; // GpuRenderOptions::recordTree: a RayTreeLog in the probes buffer
    PixelWindow window;      // the pixels returned (GpuRenderOptions::window, else the whole image)
    PixelWindow region;      // the pixels traced: the window, grown by adaptiveHalo when adaptive
    bool spreadGroupRows = false;  // tiles' workgroup rows dispatched out of order (groupRowStride)
    bool cameraHitsFirst = false;  // tiles' image pass may be split in two (GpuRenderOptions::cameraHitsFirst)
    bool splitEveryTile = false;   // CameraHitSplit::Always
    PixelWindow covered;           // where cameraHitsFirst: the pixels the scene may cover (coveredPixels)
    std::vector<PixelSpan> thinPixels;  // adaptive: the region's pixels that may show a thin feature
                                        // (GpuRenderer's setup fills it: thin_features.h)
};

// The tiles of plan.region, row by row, each plan.tile square or smaller at the region's edges.
std::vector<PixelWindow> tilesOf(const FramePlan& plan);

// Whether `tile` is traced in two passes (kPassCameraHits, kPassShadeHits): plan.cameraHitsFirst
// and every tile, or the scene covers at most half of the tile (CameraHitSplit::WhereSparse). Where more of it may be hit, listing the hits
// costs more than the sky pixels save (docs/performance.md, "Camera hits first"); the image is the
// same either way.
bool splitsTile(const FramePlan& plan, const PixelWindow& tile);

// The stride of TilePush::groupRowStride for a dispatch `rows` workgroups high: the integer
// nearest rows / golden ratio that is coprime to rows (so r -> r * stride % rows is a
// permutation), 1 below 3 rows. lavapipe gives each of its threads one contiguous run of a
// dispatch's workgroups; with the rows in this order every run samples the whole tile, the way
// a golden-ratio sequence covers an interval, instead of one thread drawing the sky.
std::uint32_t groupRowStride(std::uint32_t rows);

// The requested side (0: kDefaultTileSide), made no larger than the image's
// longer side rounded up to whole workgroups, and no larger than the multiple of the workgroup
// size whose square of `recordBytes` records (0: none) fits `bindingRange` bytes.
inline constexpr std::uint32_t kDefaultTileSide = 512;
std::uint32_t tileSideFor(std::uint32_t requested, std::uint32_t width, std::uint32_t height,
                          std::uint64_t recordBytes, std::uint64_t bindingRange);

// TilePush::groupRowStride of a tile dispatch `height` pixels high under `plan`: groupRowStride of
// its rows of workgroups where plan.spreadGroupRows, else 0 (in order).
std::uint32_t groupRowStrideFor(const FramePlan& plan, std::uint32_t height);

// Throws UnsupportedError for probes with antialiasing or a window. spreadGroupRows follows
// GpuRenderOptions::spreadGroupRows, else is on for a CPU device; cameraHitsFirst likewise, for
// the plain image pass only (not adaptive, probes, a layer or a recorded tree).
FramePlan planFrame(const Scene& scene, const GpuRenderOptions& options, const DeviceInfo& device,
                    std::uint64_t bindingRange);

// Bytes of each output buffer; an output the plan does not use is one minimal record (every
// binding needs a buffer).
struct FrameOutputBytes {
    std::uint64_t radiance = 0;      // kPassImage: one tile of (sum, count)
    std::uint64_t probes = 0;        // probe: one tile of PixelProbes; recordTree: a RayTreeLog
    std::uint64_t pixelSamples = 0;  // adaptive: the whole image's PixelSamples
    std::uint64_t pixelLevels = 0;
    std::uint64_t workLists = 0;     // adaptive: two lists of pixels
    std::uint64_t cameraHits = 0;    // cameraHitsFirst: CameraHitHead and one tile of CameraHits
};

FrameOutputBytes outputBytesOf(const FramePlan& plan);

}  // namespace eclair
