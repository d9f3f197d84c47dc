// record_layout.h — how the scene's records lie in device buffers. Each record array normally
// fills one buffer that its binding shows the shader whole. A binding shows at most
// maxStorageBufferRange bytes (128 MiB on lavapipe: 2.8 M primitives), so when a chunkable array
// (primitives, vertex normals, BVH nodes, primitive ids) exceeds it, every chunkable array is
// split into chunks of 2^chunkShift records, each chunk a buffer of its own that the chunked
// kernel reaches through its device address (scene_buffers.glsl); the array's binding then holds
// the chunks' addresses. Pure C++: no Vulkan calls.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu_types.h"
#include "scene/scene.h"
#include "vulkan/gpu_scene.h"

namespace eclair {

// What the device allows one buffer and one binding.
struct BufferLimits {
    std::uint64_t bindingRange = 0;  // maxStorageBufferRange: the most bytes one binding shows
    std::uint64_t bufferBytes = 0;   // the most bytes of one buffer (maxBufferSize, maxMemoryAllocationSize)
    std::uint64_t chunkBytes = 0;    // the most bytes of one record buffer: bufferBytes, lower in tests
    bool deviceAddresses = false;    // bufferDeviceAddress is enabled: arrays can be chunked
};

// One of the scene's record arrays (the frame uniforms aside).
struct RecordArray {
    gpu::uint binding = 0;
    const char* name = "";
    std::uint64_t count = 0;        // records; none still takes one zero record (no empty buffers)
    std::uint64_t recordBytes = 0;
    bool chunkable = false;         // marked [chunkable] in gpu_types.h
    bool atLeast = false;           // `count` is a lower bound (counted before the BVH is built)
    const void* records = nullptr;  // the packed records; null when only counted

    std::uint64_t bytes() const { return (count == 0 ? 1 : count) * recordBytes; }
};

// The scene's record arrays from its counts alone, before the BVH is built: n bounded primitives
// in leaves of at most BvhSettings::maxLeafSize need at least max(1, leaves - 1) BVH nodes (so a
// refusal from these counts is never wrong; the exact check follows packing). Primitive ids are
// uploaded only for probes.
std::vector<RecordArray> recordArraysOf(const Scene& scene, bool probe);
// The same arrays at most as long as packing can make them (each of a scene's cones split into
// at most maxConePieces BVH references, a BVH node per reference but one): a layout that is not
// chunked for these is not chunked for the packed ones (layoutRecords only grows with the counts).
std::vector<RecordArray> recordArraysAtMost(const Scene& scene, bool probe, std::uint32_t maxConePieces);
// The same arrays with their packed records, exact.
std::vector<RecordArray> recordArraysOf(const GpuSceneData& data, bool probe);

struct RecordLayout {
    bool chunked = false;
    std::uint32_t chunkShift = 0;  // chunked: 2^chunkShift records per chunk, in every chunkable array

    std::uint64_t chunksOf(const RecordArray& a) const;                          // 1 unless chunked
    std::uint64_t chunkRecords(const RecordArray& a, std::uint64_t chunk) const;  // records in that chunk
};

// Chunked when a chunkable array exceeds limits.bindingRange or limits.chunkBytes and the device
// has device addresses (otherwise the footprint check refuses the scene), with the largest chunks
// of a power-of-two record count that limits.chunkBytes allows for the largest chunkable record.
RecordLayout layoutRecords(const std::vector<RecordArray>& arrays, const BufferLimits& limits);

}  // namespace eclair
