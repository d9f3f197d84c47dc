#include "vulkan/frame_plan.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gpu_types.h"
#include "scene/errors.h"
#include "scene/screen_bounds.h"

namespace eclair {
namespace {

std::uint64_t wholeGroups(std::uint64_t n) {
    return (n + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize * gpu::kWorkgroupSize;
}

// The largest multiple of the workgroup size whose square of records fits `bytes`.
std::uint64_t sideWithin(std::uint64_t bytes, std::uint64_t recordBytes) {
    auto side = static_cast<std::uint64_t>(std::sqrt(double(bytes / recordBytes)));
    while (side * side * recordBytes > bytes) --side;
    while ((side + 1) * (side + 1) * recordBytes <= bytes) ++side;
    return side / gpu::kWorkgroupSize * gpu::kWorkgroupSize;
}

}  // namespace

std::uint32_t groupRowStride(std::uint32_t rows) {
    if (rows < 3) return 1;
    auto stride = static_cast<std::uint32_t>(std::lround(double(rows) * 0.6180339887498949));
    while (std::gcd(stride, rows) != 1) ++stride;  // stride < rows: rows - 1 is coprime to rows
    return stride;
}

std::uint32_t groupRowStrideFor(const FramePlan& plan, std::uint32_t height) {
    return plan.spreadGroupRows ? groupRowStride((height + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize) : 0;
}

std::uint32_t tileSideFor(std::uint32_t requested, std::uint32_t width, std::uint32_t height,
                          std::uint64_t recordBytes, std::uint64_t bindingRange) {
    std::uint64_t side = requested != 0 ? requested : kDefaultTileSide;
    side = std::min(side, wholeGroups(std::max(width, height)));
    if (recordBytes != 0) side = std::min(side, sideWithin(bindingRange, recordBytes));
    return static_cast<std::uint32_t>(std::max<std::uint64_t>(side, gpu::kWorkgroupSize));
}

FramePlan planFrame(const Scene& scene, const GpuRenderOptions& options, const DeviceInfo& device,
                    std::uint64_t bindingRange) {
    FramePlan plan{.width = static_cast<std::uint32_t>(scene.width),
                   .height = static_cast<std::uint32_t>(scene.height),
                   .adaptive = scene.render.aa.mode == AaMode::Adaptive,
                   .probe = options.probe,
                   .recordTree = options.recordTree.has_value()};
    if (plan.probe && plan.recordTree) throw UnsupportedError("recording a ray tree and probing pixels share a buffer: one at a time");
    ensure(options.tileSize == 0 || options.tileSize >= gpu::kWorkgroupSize, "tile size smaller than a workgroup");
    if (plan.probe && scene.render.aa.mode != AaMode::None) {
        throw UnsupportedError("probing pixels needs render.aa mode \"none\"");
    }
    plan.window = options.window.value_or(wholeImage(scene.width, scene.height));
    const PixelWindow& w = plan.window;
    ensure(w.x0 >= 0 && w.y0 >= 0 && w.x0 < w.x1 && w.y0 < w.y1 && w.x1 <= scene.width && w.y1 <= scene.height,
           "the render window lies inside the image");
    if (plan.probe && !isWholeImage(w, scene.width, scene.height)) throw UnsupportedError("probing pixels needs the whole image");
    plan.region = grownWindow(w, adaptiveHalo(scene.render.aa), scene.width, scene.height);
    // What one tile writes: its probes, its radiance, or nothing per tile (adaptive: the whole
    // image's pixel samples, checked with the frame's other buffers).
    const bool cpuDevice = device.type == VK_PHYSICAL_DEVICE_TYPE_CPU;
    const CameraHitSplit split = options.cameraHitsFirst.value_or(cpuDevice ? CameraHitSplit::WhereSparse : CameraHitSplit::Never);
    plan.cameraHitsFirst = split != CameraHitSplit::Never && !plan.adaptive && !plan.probe && !plan.recordTree &&
                           options.layer == gpu::kLayerImage;
    plan.splitEveryTile = plan.cameraHitsFirst && split == CameraHitSplit::Always;
    // One tile's records must fit one binding: the camera hits (after their head) where split.
    const std::uint64_t recordBytes = plan.probe              ? sizeof(gpu::PixelProbe)
                                      : plan.adaptive         ? 0
                                      : plan.cameraHitsFirst ? sizeof(gpu::CameraHit)
                                                              : sizeof(gpu::vec4);
    const std::uint64_t head = plan.cameraHitsFirst ? sizeof(gpu::CameraHitHead) : 0;
    plan.tile = tileSideFor(options.tileSize, plan.width, plan.height, recordBytes, bindingRange - head);
    plan.spreadGroupRows = options.spreadGroupRows.value_or(cpuDevice);
    plan.covered = plan.cameraHitsFirst ? coveredPixels(scene) : wholeImage(scene.width, scene.height);
    return plan;
}

std::vector<PixelWindow> tilesOf(const FramePlan& plan) {
    std::vector<PixelWindow> tiles;
    const PixelWindow& r = plan.region;
    const int side = int(plan.tile);
    for (int y0 = r.y0; y0 < r.y1; y0 += side) {
        for (int x0 = r.x0; x0 < r.x1; x0 += side) {
            tiles.push_back({.x0 = x0, .y0 = y0, .x1 = std::min(x0 + side, r.x1), .y1 = std::min(y0 + side, r.y1)});
        }
    }
    return tiles;
}

bool splitsTile(const FramePlan& plan, const PixelWindow& tile) {
    const long long pixels = (long long)tile.width() * tile.height();
    return plan.cameraHitsFirst && (plan.splitEveryTile || 2 * overlapPixels(tile, plan.covered) <= pixels);
}

FrameOutputBytes outputBytesOf(const FramePlan& plan) {
    const std::uint64_t tilePixels = std::uint64_t(plan.tile) * plan.tile;
    const std::uint64_t imagePixels = plan.adaptive ? std::uint64_t(plan.width) * plan.height : 1;
    return {.radiance = plan.adaptive ? 16 : tilePixels * sizeof(gpu::vec4),
            .probes = plan.recordTree ? sizeof(gpu::RayTreeLog) : (plan.probe ? tilePixels : 1) * sizeof(gpu::PixelProbe),
            .pixelSamples = imagePixels * sizeof(gpu::PixelSamples),
            .pixelLevels = imagePixels * sizeof(gpu::uint),
            .workLists = 2 * imagePixels * sizeof(gpu::uint),
            .cameraHits = sizeof(gpu::CameraHitHead) + (plan.cameraHitsFirst ? tilePixels : 1) * sizeof(gpu::CameraHit)};
}

}  // namespace eclair
