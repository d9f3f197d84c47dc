#include "vulkan/frame_footprint.h"

#include <cstdio>

#include "gpu_types.h"
#include "vulkan/record_upload.h"

namespace eclair {
namespace {

std::string withCommas(std::uint64_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string counted(std::size_t n, const char* one, const char* many) {
    return withCommas(n) + " " + (n == 1 ? one : many);
}

}  // namespace

FrameFootprint frameFootprint(const std::vector<RecordArray>& arrays, const FramePlan& plan,
                              const BufferLimits& limits) {
    FrameFootprint f;
    f.layout = layoutRecords(arrays, limits);
    auto need = [&](std::string name, std::uint64_t bytes, MemoryUse use, bool bound) {
        f.buffers.push_back({.name = std::move(name), .bytes = bytes, .use = use, .bound = bound});
    };
    need("frame uniforms", sizeof(gpu::FrameUniforms), MemoryUse::DeviceLocal, true);
    f.uploadBytes = sizeof(gpu::FrameUniforms);
    for (const RecordArray& a : arrays) {
        const bool chunked = f.layout.chunked && a.chunkable;
        f.buffers.push_back({.name = a.name, .bytes = a.bytes(), .use = MemoryUse::DeviceLocal, .bound = !chunked,
                             .atLeast = a.atLeast, .chunkable = a.chunkable, .chunked = chunked});
        f.hostRecordBytes += a.count * a.recordBytes;
        f.uploadBytes += a.bytes();
        if (chunked) {
            const std::uint64_t addressBytes = f.layout.chunksOf(a) * sizeof(gpu::uvec2);
            need(std::string(a.name) + " chunk addresses", addressBytes, MemoryUse::DeviceLocal, true);
            f.uploadBytes += addressBytes;
        }
    }
    need("upload staging", uploadStagingBytes(f.uploadBytes), MemoryUse::Upload, false);

    const FrameOutputBytes out = outputBytesOf(plan);
    need("tile radiance", out.radiance, MemoryUse::DeviceLocal, true);
    need("tile radiance readback", out.radiance, MemoryUse::Readback, false);
    need("tile probes", out.probes, MemoryUse::DeviceLocal, true);
    if (plan.probe || plan.recordTree) need("tile probes readback", out.probes, MemoryUse::Readback, false);
    need("tile camera hits", out.cameraHits, MemoryUse::DeviceLocal, true);
    need("ray counters", sizeof(gpu::RayCounters), MemoryUse::DeviceLocal, true);
    need("ray counters readback", sizeof(gpu::RayCounters), MemoryUse::Readback, false);
    need("adaptive pixel samples", out.pixelSamples, MemoryUse::DeviceLocal, true);
    need("adaptive pixel levels", out.pixelLevels, MemoryUse::DeviceLocal, true);
    need("adaptive work lists", out.workLists, MemoryUse::DeviceLocal, true);
    need("adaptive control", sizeof(gpu::AdaptiveControl), MemoryUse::DeviceLocal, true);
    if (plan.adaptive) {
        need("adaptive pixel samples readback", out.pixelSamples, MemoryUse::Readback, false);
        need("adaptive control readback", sizeof(gpu::AdaptiveControl), MemoryUse::Readback, false);
    }
    return f;
}

std::string sceneSizeOf(const Scene& scene) {
    return counted(scene.spheres.size(), "sphere", "spheres") + ", " +
           counted(scene.triangles.size(), "triangle", "triangles") + ", " +
           counted(scene.cones.size(), "cone", "cones") + ", " + counted(scene.planes.size(), "plane", "planes") +
           " at " + std::to_string(scene.width) + "x" + std::to_string(scene.height);
}

std::string formatBytes(std::uint64_t bytes) {
    if (bytes < 1024) return withCommas(bytes) + " bytes";
    const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
    double value = double(bytes) / 1024.0;
    int unit = 0;
    while (value >= 1024.0 && unit < 3) value /= 1024.0, ++unit;
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
    return std::string(text) + " (" + withCommas(bytes) + " bytes)";
}

}  // namespace eclair
