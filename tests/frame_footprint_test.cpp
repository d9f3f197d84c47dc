// frame_footprint_test.cpp — the Vulkan frame's buffers computed from record counts and checked
// against a device before any long work: record layouts (whole or chunked), the refusals for a
// heap, a binding or a buffer too small (fake devices), and tile sides clamped to the device.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/errors.h"
#include "test_support.h"
#include "vulkan/device_memory.h"
#include "vulkan/frame_footprint.h"
#include "vulkan/frame_plan.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_frame.h"
#include "vulkan/gpu_renderer.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/kernel_specialization.h"
#include "vulkan/record_layout.h"

namespace eclair {
namespace {

constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;

// One heap for every memory use, lavapipe's limits.
DeviceMemory fakeDevice(std::uint64_t heapBytes, bool deviceAddresses = true) {
    return {.device = "fake device",
            .limits = {.bindingRange = 128 * kMiB, .bufferBytes = 2048 * kMiB, .chunkBytes = 2048 * kMiB,
                       .deviceAddresses = deviceAddresses},
            .heapBytes = {heapBytes},
            .heapAvailable = {heapBytes},
            .heapOf = {0, 0, 0}};
}

Scene sphereField(int count, int width = 48, int height = 40) {
    Scene s;
    s.width = width;
    s.height = height;
    s.materials.resize(1);
    for (int i = 0; i < count; ++i) s.spheres.push_back({Vec3(i % 100, i / 100, 10.0), 0.4, 0});
    return s;
}

// The record arrays of `n` spheres as counted before the BVH is built, without making them.
std::vector<RecordArray> sphereArrays(std::uint64_t n) {
    std::vector<RecordArray> arrays = recordArraysOf(sphereField(1), false);
    for (RecordArray& a : arrays) {
        if (a.binding == gpu::kBindingPrimitives) a.count = n;
        if (a.binding == gpu::kBindingBvhNodes) a.count = n / 8;
    }
    return arrays;
}

FramePlan planOf(const Scene& s) { return {.width = std::uint32_t(s.width), .height = std::uint32_t(s.height), .tile = 48}; }

std::uint64_t totalBytes(const FrameFootprint& f) {
    std::uint64_t total = 0;
    for (const BufferNeed& b : f.buffers) total += b.bytes;
    return total;
}

std::string refusal(const FrameFootprint& f, const DeviceMemory& m, const Scene& s) {
    try {
        checkFootprint(f, m, sceneSizeOf(s));
    } catch (const UnsupportedError& e) {
        return e.what();
    }
    return "";
}

TEST(FrameFootprint, CountsBeforeTheBvhNeverExceedThePackedRecords) {
    Scene s = sphereField(5000);
    s.triangles.push_back({.vertex = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, .smooth = true});
    const std::vector<RecordArray> counted = recordArraysOf(s, true);
    const GpuSceneData data = packScene(s);
    const std::vector<RecordArray> packed = recordArraysOf(data, true);
    ASSERT_EQ(counted.size(), packed.size());
    for (std::size_t i = 0; i < counted.size(); ++i) {
        EXPECT_EQ(counted[i].binding, packed[i].binding);
        EXPECT_EQ(counted[i].recordBytes, packed[i].recordBytes) << counted[i].name;
        if (counted[i].atLeast) {
            EXPECT_LE(counted[i].count, packed[i].count) << counted[i].name;
        } else {
            EXPECT_EQ(counted[i].count, packed[i].count) << counted[i].name;
        }
    }
    EXPECT_EQ(packed[1].count, 5001u);  // primitives
    EXPECT_EQ(packed[6].count, 5001u);  // vertex normals: the scene has a smooth triangle
}

// The pipelines compile while the BVH is built only where these bounds leave the layout
// unchunked (gpu_renderer.cpp): every array as packed, slanted cones split into pieces, smooth
// triangles' normals and probes' ids included, is at most as long as recordArraysAtMost says.
TEST(FrameFootprint, CountsAtMostBoundThePackedRecords) {
    for (const std::uint32_t pieces : {1u, 8u}) {
        for (const bool probe : {false, true}) {
            Scene s = sphereField(700);
            s.triangles.push_back({.vertex = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, .smooth = true});
            for (int i = 0; i < 40; ++i) {  // slanted thin cylinders, as the SPD rings' segments
                const double x = 0.3 * i;
                s.cones.push_back({Vec3(x, 2.6, 0), 0.07, Vec3(x + 0.64, 1.7, 0.3), 0.07, 0});
            }
            const std::vector<RecordArray> bound = recordArraysAtMost(s, probe, pieces);
            const GpuSceneData data = packScene(s, true, pieces);
            const std::vector<RecordArray> packed = recordArraysOf(data, probe);
            ASSERT_EQ(bound.size(), packed.size());
            for (std::size_t i = 0; i < bound.size(); ++i) {
                EXPECT_EQ(bound[i].binding, packed[i].binding);
                EXPECT_GE(bound[i].count, packed[i].count) << bound[i].name << ", " << pieces << " pieces";
                EXPECT_FALSE(bound[i].atLeast);
            }
            EXPECT_GE(largestRecordTexels(bound), largestRecordTexels(data));
            if (pieces == 8) {
                EXPECT_GT(data.primitives.size(), 741u) << "the cones were split";
            }
        }
    }
}

TEST(FrameFootprint, RefusesFromCountsWhatTheHeapCannotHold) {
    const Scene s = sphereField(100000);  // 4.6 MiB of primitives alone; no BVH is built here
    const FrameFootprint f = frameFootprint(recordArraysOf(s, false), planOf(s), fakeDevice(4 * kMiB).limits);
    const std::string message = refusal(f, fakeDevice(4 * kMiB), s);
    EXPECT_NE(message.find("scene of 100,000 spheres, 0 triangles, 0 cones, 0 planes at 48x40 needs at least"),
              std::string::npos) << message;
    EXPECT_NE(message.find("primitives 4.6 MiB (4,800,000 bytes)"), std::string::npos) << message;
    EXPECT_NE(message.find("fake device's heap 0 has 4.0 MiB"), std::string::npos) << message;
    // The whole footprint fits a heap of exactly its size, and not one byte less.
    EXPECT_EQ(refusal(f, fakeDevice(totalBytes(f)), s), "");
    EXPECT_NE(refusal(f, fakeDevice(totalBytes(f) - 1), s), "");
}

TEST(FrameFootprint, CountsStagingAndReadbackInTheirOwnHeap) {
    const Scene s = sphereField(1000);
    DeviceMemory m = fakeDevice(64 * kMiB);
    m.heapBytes.push_back(1024);  // a tiny host-visible heap for staging and readback
    m.heapAvailable.push_back(1024);
    m.heapOf[std::size_t(MemoryUse::Upload)] = 1;
    m.heapOf[std::size_t(MemoryUse::Readback)] = 1;
    const FrameFootprint f = frameFootprint(recordArraysOf(s, false), planOf(s), m.limits);
    const std::string message = refusal(f, m, s);
    EXPECT_NE(message.find("of memory heap 1 (upload staging"), std::string::npos) << message;
}

TEST(RecordLayout, SplitsArraysBeyondABindingIntoChunksWithDeviceAddresses) {
    // 3 M spheres: 137 MiB of primitives, beyond a 128 MiB binding.
    const Scene s = sphereField(1);
    const DeviceMemory m = fakeDevice(2048 * kMiB);
    const std::vector<RecordArray> arrays = sphereArrays(3000000);
    const FrameFootprint f = frameFootprint(arrays, planOf(s), m.limits);
    EXPECT_TRUE(f.layout.chunked);
    EXPECT_EQ(f.layout.chunkShift, 25u);  // 2^25 BVH nodes of 64 bytes fill a 2 GiB buffer
    EXPECT_EQ(refusal(f, m, s), "");
    // The chunks of each array hold its records once, each within the chunk limit.
    for (const RecordArray& a : arrays) {
        std::uint64_t records = 0;
        for (std::uint64_t c = 0; c < f.layout.chunksOf(a); ++c) {
            records += f.layout.chunkRecords(a, c);
            EXPECT_LE(f.layout.chunkRecords(a, c) * a.recordBytes, m.limits.chunkBytes);
        }
        EXPECT_EQ(records, std::max<std::uint64_t>(1, a.count)) << a.name;
    }
}

TEST(RecordLayout, ChunksOfALoweredLimitHoldAPowerOfTwoRecords) {
    const Scene s = sphereField(3000);
    BufferLimits limits = fakeDevice(64 * kMiB).limits;
    limits.chunkBytes = 64 * 1024;
    const std::vector<RecordArray> arrays = recordArraysOf(s, false);
    const RecordLayout layout = layoutRecords(arrays, limits);
    ASSERT_TRUE(layout.chunked);
    EXPECT_EQ(layout.chunkShift, 10u);  // 1024 BVH nodes of 64 bytes in 64 KiB
    const RecordArray& primitives = arrays[1];
    EXPECT_EQ(layout.chunksOf(primitives), 3u);
    EXPECT_EQ(layout.chunkRecords(primitives, 2), 3000u - 2048u);
    limits.chunkBytes = 2048 * kMiB;
    EXPECT_FALSE(layoutRecords(arrays, limits).chunked);
}

TEST(FrameFootprint, RefusesABindingBeyondTheRangeWithoutDeviceAddresses) {
    const Scene s = sphereField(1);
    const DeviceMemory m = fakeDevice(2048 * kMiB, false);
    const FrameFootprint f = frameFootprint(sphereArrays(3000000), planOf(s), m.limits);
    EXPECT_FALSE(f.layout.chunked);
    const std::string message = refusal(f, m, s);
    EXPECT_NE(message.find("the primitives buffer needs 137.3 MiB (144,000,000 bytes), beyond fake device's "
                           "maxStorageBufferRange of 128.0 MiB"), std::string::npos) << message;
    EXPECT_NE(message.find("lacks bufferDeviceAddress"), std::string::npos) << message;
}

TEST(FrameFootprint, RefusesAdaptivePixelSamplesBeyondTheRange) {
    const Scene s = sphereField(1, 16384, 16384);
    const FramePlan plan{.width = 16384, .height = 16384, .tile = 128, .adaptive = true};
    const DeviceMemory m = fakeDevice(64 * 1024 * kMiB);
    const std::string message = refusal(frameFootprint(recordArraysOf(s, false), plan, m.limits), m, s);
    EXPECT_NE(message.find("the adaptive pixel samples buffer needs 12.0 GiB"), std::string::npos) << message;
}

// lavapipe hands each of its T threads one contiguous run of a dispatch's workgroups. With the
// rows in groupRowStride's order, every run of every thread count up to 16 must draw its rows from
// each half and each quarter of the tile in proportion, within 4 rows plus 1/32 of the run (the
// golden-ratio stride's discrepancy, worst at 56 rows: stride 37, 10 of 28 in a half). Rows in
// order (stride 1) give a run one quarter only and fail this on every size.
TEST(FramePlan, GroupRowStrideSpreadsEveryThreadsRunOverTheTile) {
    for (std::uint32_t rows = 1; rows <= 512; ++rows) {
        const std::uint32_t stride = groupRowStride(rows);
        ASSERT_LT(stride, std::max(rows, 2u)) << rows;
        std::vector<std::uint32_t> order(rows);
        std::vector<bool> seen(rows, false);
        for (std::uint32_t r = 0; r < rows; ++r) {
            order[r] = std::uint32_t(std::uint64_t(r) * stride % rows);
            ASSERT_FALSE(seen[order[r]]) << rows << " rows, stride " << stride << ": row " << order[r] << " twice";
            seen[order[r]] = true;
        }
        for (std::uint32_t threads : {2u, 3u, 4u, 8u, 16u}) {
            if (rows < 4 * threads) continue;
            for (std::uint32_t t = 0; t < threads; ++t) {
                const std::uint32_t begin = t * rows / threads, end = (t + 1) * rows / threads, n = end - begin;
                for (std::uint32_t parts : {2u, 4u}) {
                    for (std::uint32_t q = 0; q < parts; ++q) {
                        long inPart = 0;
                        for (std::uint32_t r = begin; r < end; ++r) {
                            inPart += order[r] * parts >= q * rows && order[r] * parts < (q + 1) * rows ? 1 : 0;
                        }
                        EXPECT_LE(std::abs(double(inPart) - double(n) / parts), 4.0 + n / 32.0)
                            << rows << " rows, stride " << stride << ", thread " << t << " of " << threads << ": "
                            << inPart << " of its " << n << " rows in part " << q << " of " << parts;
                    }
                }
            }
        }
    }
}

TEST(FramePlan, GroupRowStrideForFollowsThePlan) {
    FramePlan plan;
    EXPECT_EQ(groupRowStrideFor(plan, 512), 0u);  // rows in order
    plan.spreadGroupRows = true;
    EXPECT_EQ(groupRowStrideFor(plan, 512), groupRowStride(64));
    EXPECT_EQ(groupRowStrideFor(plan, 505), groupRowStride(64));  // a partial row of workgroups counts
    EXPECT_EQ(groupRowStrideFor(plan, 8), 1u);
}

TEST(FramePlan, TileSideFitsTheImageAndTheBindingRange) {
    const std::uint64_t range = 128 * kMiB, radiance = 16, probe = 32;
    EXPECT_EQ(tileSideFor(4096, 48, 40, radiance, range), 48u);
    EXPECT_EQ(tileSideFor(4096, 45, 40, radiance, range), 48u);  // whole workgroups
    EXPECT_EQ(tileSideFor(0, 48, 40, radiance, range), 48u);
    EXPECT_EQ(tileSideFor(0, 4000, 3000, radiance, range), 512u);
    EXPECT_EQ(tileSideFor(16, 4000, 3000, radiance, range), 16u);
    // 2896^2 vec4 records fit 128 MiB (2896 = 8 * 362, 2904^2 * 16 > 2^27); probes are 32 bytes.
    EXPECT_EQ(tileSideFor(4096, 16384, 16384, radiance, range), 2896u);
    EXPECT_EQ(tileSideFor(4096, 16384, 16384, probe, range), 2048u);
    EXPECT_EQ(tileSideFor(4096, 16384, 16384, 0, range), 4096u);  // adaptive: nothing per tile
}

// The bytes of every buffer a GpuFrame allocates, by its members.
std::uint64_t allocatedBytes(const GpuFrame& f) {
    std::uint64_t total = 0;
    for (const std::vector<GpuBuffer>* list : {&f.scene, &f.chunks}) {
        for (const GpuBuffer& b : *list) total += b.size();
    }
    for (const GpuBuffer* b : {&f.radiance, &f.radianceReadback, &f.probes, &f.probesReadback, &f.counters,
                               &f.countersReadback, &f.pixelSamples, &f.pixelLevels, &f.workLists, &f.adaptive,
                               &f.pixelsReadback, &f.adaptiveReadback, &f.cameraHits}) {
        total += b->size();
    }
    return total;
}

TEST(FrameFootprint, CountsEveryBufferTheFrameAllocates) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    VulkanContext& context = *test::vulkanContext();
    for (const char* mode : {"adaptive", "probe", "image in two passes"}) {
        const bool probe = mode == std::string("probe");
        Scene s = sphereField(3000);
        s.triangles.push_back({.vertex = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, .smooth = true});
        if (mode == std::string("adaptive")) s.render.aa.mode = AaMode::Adaptive;
        const GpuRenderOptions options{.probe = probe, .cameraHitsFirst = CameraHitSplit::Always, .testRecordBufferBytes = 64 * 1024};
        const DeviceMemory memory = deviceMemoryOf(context, options);
        const FramePlan plan = planFrame(s, options, context.info(), memory.limits.bindingRange);
        const GpuSceneData data = packScene(s);
        const FrameFootprint footprint = frameFootprint(recordArraysOf(data, probe), plan, memory.limits);
        ASSERT_TRUE(footprint.layout.chunked);
        CommandRunner runner(context);
        const GpuFrame frame(context, runner, data, plan, footprint.layout,
                             FramePipelines(context, pipelineSpecializations(s, options, context.info()), "", plan, footprint.layout.chunked));
        std::uint64_t staging = 0;  // freed once the records are uploaded
        for (const BufferNeed& b : footprint.buffers) staging += b.use == MemoryUse::Upload ? b.bytes : 0;
        EXPECT_EQ(plan.cameraHitsFirst, mode == std::string("image in two passes"));
        EXPECT_EQ(allocatedBytes(frame) + staging, totalBytes(footprint)) << mode;
        EXPECT_EQ(staging, footprint.uploadBytes);  // a small scene stages all of it at once
    }
    for (const std::string& m : context.takeValidationMessages()) ADD_FAILURE() << m;
}

TEST(GpuRenderer, RefusesAScenePastTheHeapBeforeBuildingItsBvh) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    // A BVH too deep for the shader's stack is refused while packing (GpuLayout test): the
    // memory refusal comes first, from the counts.
    Scene s = sphereField(0);
    for (int k = 0; k < 300; ++k) s.spheres.push_back({Vec3(std::ldexp(1.0, -k), 0, 0), std::ldexp(0.1, -k), 0});
    GpuRenderer gpu(*test::vulkanContext());
    try {
        gpu.render(s, {.testHeapBytes = 4096});
        FAIL() << "no error";
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find("scene of 300 spheres, 0 triangles, 0 cones, 0 planes at 48x40 needs at least"),
                  std::string::npos) << e.what();
    }
    EXPECT_THROW(gpu.render(s), UnsupportedError);  // the stack depth, without the lowered heap
}

}  // namespace
}  // namespace eclair
