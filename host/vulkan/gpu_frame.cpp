#include "vulkan/gpu_frame.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <span>

#include "scene/errors.h"
#include "shader_sources.h"
#include "vulkan/kernel_dispatch.h"
#include "vulkan/kernel_specialization.h"
#include "vulkan/record_upload.h"

namespace eclair {
namespace {

constexpr VkBufferUsageFlags kStorage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

GpuBuffer storageBuffer(const VulkanContext& context, VkDeviceSize bytes, VkBufferUsageFlags extraUsage = 0) {
    return GpuBuffer(context, bytes, kStorage | extraUsage, MemoryUse::DeviceLocal);
}

GpuBuffer readbackBuffer(const VulkanContext& context, VkDeviceSize bytes) {
    return GpuBuffer(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
}

constexpr VkBufferUsageFlags kRecordUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// One copy of host records into a device buffer.
struct RecordCopy {
    const void* source;
    std::uint64_t bytes;
    const GpuBuffer* target;
};

// The scene's records in device buffers as the layout places them, uploaded: the frame
// uniforms (with the layout's chunk shift and whether the plan lists thin-feature pixels), then each record array, whole or in chunks.
void makeScene(const VulkanContext& context, CommandRunner& runner, const GpuSceneData& data, GpuFrame& f) {
    static constexpr std::array<std::byte, 128> zeros{};  // the one record of an empty array
    const std::vector<RecordArray> arrays = recordArraysOf(data, f.plan.probe || f.plan.recordTree);
    gpu::FrameUniforms uniforms = data.frame;
    uniforms.recordChunkShift = f.layout.chunkShift;
    uniforms.aaThinFeatures = f.plan.thinPixels.empty() ? 0u : 1u;  // clearOutputs writes them into pixelLevels
    std::vector<std::vector<gpu::uvec2>> addresses(arrays.size());  // (low, high) of each chunk
    std::uint64_t chunkCount = 0;
    for (const RecordArray& a : arrays) chunkCount += f.layout.chunked && a.chunkable ? f.layout.chunksOf(a) : 0;
    f.scene.reserve(1 + arrays.size());  // the copies point into both vectors
    f.chunks.reserve(chunkCount);
    std::vector<RecordCopy> copies;
    auto bind = [&](gpu::uint binding, const void* source, std::uint64_t bytes) {
        const bool texels = std::find(kTexelRecordArrays.begin(), kTexelRecordArrays.end(), binding) !=
                            kTexelRecordArrays.end();
        const VkBufferUsageFlags texelUsage = texels ? VkBufferUsageFlags{VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT} : 0u;
        f.scene.emplace_back(context, bytes, kRecordUsage | texelUsage,
                             MemoryUse::DeviceLocal);
        f.sceneBindings.push_back(binding);
        copies.push_back({source, bytes, &f.scene.back()});
    };
    bind(gpu::kBindingFrame, &uniforms, sizeof uniforms);
    for (std::size_t i = 0; i < arrays.size(); ++i) {
        const RecordArray& a = arrays[i];
        ensure(a.recordBytes <= zeros.size(), "records fit the zero record");
        const auto* source = static_cast<const std::byte*>(a.count != 0 ? a.records : zeros.data());
        if (!f.layout.chunked || !a.chunkable) {
            bind(a.binding, source, a.bytes());
            continue;
        }
        for (std::uint64_t c = 0; c < f.layout.chunksOf(a); ++c) {
            const std::uint64_t bytes = f.layout.chunkRecords(a, c) * a.recordBytes;
            f.chunks.emplace_back(context, bytes, kRecordUsage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                                  MemoryUse::DeviceLocal);
            const VkDeviceAddress address = f.chunks.back().deviceAddress();
            addresses[i].push_back({gpu::uint(address), gpu::uint(address >> 32)});
            copies.push_back({source + ((c << f.layout.chunkShift) * a.recordBytes), bytes, &f.chunks.back()});
        }
        bind(a.binding, addresses[i].data(), addresses[i].size() * sizeof(gpu::uvec2));
    }
    std::uint64_t total = 0;
    for (const RecordCopy& c : copies) total += c.bytes;
    RecordUploader uploader(context, runner, total);
    for (const RecordCopy& c : copies) uploader.upload(c.source, c.bytes, *c.target);
    uploader.finish();
}

// The unchunked record arrays of kTexelRecordArrays as RGBA32UI texels (kBindingBvhNodeTexels
// and on), as many as one view holds: kSpecRecordTexels is off where that is not all of them
// (kernel_specialization.h, recordTexelsFor).
void makeRecordTexels(const VulkanContext& context, GpuFrame& f) {
    if (f.layout.chunked) return;
    for (gpu::uint binding : kTexelRecordArrays) {
        const auto at = std::find(f.sceneBindings.begin(), f.sceneBindings.end(), binding);
        ensure(at != f.sceneBindings.end(), "every texel record array has a buffer");
        const GpuBuffer& records = f.scene[std::size_t(at - f.sceneBindings.begin())];
        constexpr VkDeviceSize kTexelBytes = 16;
        const VkDeviceSize texels = std::min<VkDeviceSize>(records.size() / kTexelBytes, context.limits().maxTexelBufferElements);
        VkBufferViewCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO,
                                    .buffer = records.handle(),
                                    .format = VK_FORMAT_R32G32B32A32_UINT,
                                    .offset = 0,
                                    .range = texels * kTexelBytes};
        f.recordTexels.push_back(VK_CREATE(BufferViewHandle, vkCreateBufferView, context.device(), info));
    }
}

// The radiance of one tile (no AA, uniform) or the whole image's pixel samples and work lists
// (adaptive), the probes of one tile, the ray counters, and their readback copies.
void makeOutputs(const VulkanContext& context, GpuFrame& f) {
    const FrameOutputBytes bytes = outputBytesOf(f.plan);
    f.radiance = storageBuffer(context, bytes.radiance);
    f.radianceReadback = readbackBuffer(context, bytes.radiance);
    f.probes = storageBuffer(context, bytes.probes);
    if (f.plan.probe || f.plan.recordTree) f.probesReadback = readbackBuffer(context, bytes.probes);
    f.counters = storageBuffer(context, sizeof(gpu::RayCounters));
    f.countersReadback = readbackBuffer(context, sizeof(gpu::RayCounters));
    f.pixelSamples = storageBuffer(context, bytes.pixelSamples);
    f.pixelLevels = storageBuffer(context, bytes.pixelLevels);
    f.workLists = storageBuffer(context, bytes.workLists);
    f.adaptive = storageBuffer(context, sizeof(gpu::AdaptiveControl), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    f.cameraHits = storageBuffer(context, bytes.cameraHits, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    if (f.plan.adaptive) {
        f.pixelsReadback = readbackBuffer(context, bytes.pixelSamples);
        f.adaptiveReadback = readbackBuffer(context, sizeof(gpu::AdaptiveControl));
    }
}

// The buffer of every binding, by binding number.
std::vector<VkBuffer> bindingsOf(const GpuFrame& f) {
    std::vector<VkBuffer> bindings(gpu::kBindingCount, VK_NULL_HANDLE);
    for (std::size_t i = 0; i < f.scene.size(); ++i) bindings[f.sceneBindings[i]] = f.scene[i].handle();
    bindings[gpu::kBindingImage] = f.radiance.handle();
    bindings[gpu::kBindingCounters] = f.counters.handle();
    bindings[gpu::kBindingPixelSamples] = f.pixelSamples.handle();
    bindings[gpu::kBindingPixelLevels] = f.pixelLevels.handle();
    bindings[gpu::kBindingWorkLists] = f.workLists.handle();
    bindings[gpu::kBindingAdaptive] = f.adaptive.handle();
    bindings[gpu::kBindingProbes] = f.probes.handle();
    bindings[gpu::kBindingCameraHits] = f.cameraHits.handle();
    ensure(std::none_of(bindings.begin(), bindings.end(), [](VkBuffer b) { return b == VK_NULL_HANDLE; }),
           "every binding has a buffer");
    return bindings;
}

// Takes the frame's pipelines and points every binding of each at its buffer.
void bindPipelines(FramePipelines& created, GpuFrame& f) {
    const std::vector<VkBuffer> bindings = bindingsOf(f);
    std::vector<VkBufferView> views;
    for (const BufferViewHandle& v : f.recordTexels) views.push_back(v.get());
    for (auto& [role, pipeline] : created.take()) {
        pipeline->bindBuffers(bindings);
        if (!f.layout.chunked) pipeline->bindTexelBuffers(views);
        ComputePipeline* p = pipeline.get();
        f.pipelines.push_back(std::move(pipeline));
        switch (role) {
        case PipelineRole::Tracer: f.tracer = p; break;
        case PipelineRole::CameraTracer: f.cameraTracer = p; break;
        case PipelineRole::HitShader: f.hitShader = p; break;
        case PipelineRole::HitArguments: f.hitArguments = p; break;
        case PipelineRole::Refiner: f.refiner = p; break;
        case PipelineRole::Detector: f.detector = p; break;
        case PipelineRole::Propagator: f.propagator = p; break;
        case PipelineRole::Arguments: f.arguments = p; break;
        }
    }
}

}  // namespace

GpuFrame::GpuFrame(const VulkanContext& context, CommandRunner& runner, const GpuSceneData& data,
                   const FramePlan& framePlan, const RecordLayout& recordLayout, FramePipelines&& created)
    : plan(framePlan), layout(recordLayout) {
    ensure(created.chunked() == layout.chunked, "the frame's pipelines are made for its record layout");
    makeOutputs(context, *this);  // first: all the frame's buffers are alive at the scene's upload
    makeScene(context, runner, data, *this);
    makeRecordTexels(context, *this);
    bindPipelines(created, *this);
    sampleLanes = created.sampleLanes();
}

void clearOutputs(CommandRunner& runner, const GpuFrame& frame) {
    VkCommandBuffer cmd = runner.begin();
    for (const GpuBuffer* b : {&frame.counters, &frame.pixelLevels, &frame.adaptive, &frame.probes, &frame.cameraHits}) {
        if (b == &frame.probes && !frame.plan.recordTree) continue;  // the recorded tree's count starts at 0
        // The camera hit list's head: its count starts at 0.
        const VkDeviceSize bytes = b == &frame.cameraHits ? sizeof(gpu::CameraHitHead) : VK_WHOLE_SIZE;
        vkCmdFillBuffer(cmd, b->handle(), 0, bytes, 0);
        if (b == &frame.pixelLevels && !frame.plan.thinPixels.empty()) {
            // Barrier to ensure the zeros are written before the thin features' spans over them.
            bufferBarrier(cmd, b->handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
            constexpr VkDeviceSize kLevel = sizeof(gpu::uint);
            for (const PixelSpan& s : frame.plan.thinPixels) {
                const VkDeviceSize first = VkDeviceSize(s.y) * frame.plan.width + VkDeviceSize(s.x0);
                vkCmdFillBuffer(cmd, b->handle(), first * kLevel, VkDeviceSize(s.x1 - s.x0) * kLevel, gpu::kLevelThinFeature);
            }
        }
        // Barrier to ensure the zeros are in place before any shader adds to them.
        bufferBarrier(cmd, b->handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    }
    runner.submitAndWait();
}

void warmUpPipelines(CommandRunner& runner, const GpuFrame& frame) {
    VkCommandBuffer cmd = runner.begin();
    for (const auto& p : frame.pipelines) {
        // Barrier to ensure each pipeline's accesses (none take place: the tile is empty, but the
        // kernels declare them) are ordered after the one before.
        if (p != frame.pipelines.front()) computeMemoryBarrier(cmd);
        dispatch(cmd, *p, gpu::TilePush{}, 1, 1);
    }
    runner.submitAndWait();
}

}  // namespace eclair
