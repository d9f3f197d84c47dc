#include "vulkan/gpu_renderer.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "scene/antialiasing.h"
#include "scene/errors.h"
#include "shader_sources.h"
#include "vulkan/compute_pipeline.h"
#include "vulkan/gpu_buffer.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_scene.h"
#include "vulkan/vulkan_check.h"

namespace eclair {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr VkBufferUsageFlags kStorage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// Shader writes done before later passes read them (compute to compute).
void computeBarrier(VkCommandBuffer cmd, VkBuffer buffer) {
    bufferBarrier(cmd, buffer, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
}

// Everything one frame needs on the device: the scene, the outputs, and the pipelines.
struct Frame {
    std::vector<StagedBuffer> scene;  // with their bindings in sceneBindings
    std::vector<gpu::uint> sceneBindings;
    GpuBuffer radiance, radianceReadback;  // kPassImage: one tile of averaged samples
    GpuBuffer probes, probesReadback;      // GpuRenderOptions::probe: one tile of PixelProbes
    GpuBuffer counters, countersReadback;
    GpuBuffer pixelSamples, pixelLevels, workLists, adaptive, pixelsReadback, adaptiveReadback;
    std::vector<std::unique_ptr<ComputePipeline>> pipelines;  // by role, see below
    ComputePipeline* tracer = nullptr;    // kPassImage or kPassAdaptiveBase
    ComputePipeline* refiner = nullptr;   // kPassAdaptiveRefine
    ComputePipeline* detector = nullptr;  // adaptive_detect.comp
    ComputePipeline* arguments = nullptr; // adaptive_args.comp
};

// Binds the pipeline, its buffers and the push constants for the dispatch that follows.
void bindForDispatch(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline());
    VkDescriptorSet set = p.descriptorSet();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout(), 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
}

void dispatch(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, std::uint32_t x,
              std::uint32_t y) {
    bindForDispatch(cmd, p, push);
    vkCmdDispatch(cmd, x, y, 1);
}

// Over the work list just built: the arguments adaptive_args.comp wrote into AdaptiveControl.
void dispatchIndirect(VkCommandBuffer cmd, const ComputePipeline& p, const gpu::TilePush& push, VkBuffer args) {
    bindForDispatch(cmd, p, push);
    vkCmdDispatchIndirect(cmd, args, offsetof(gpu::AdaptiveControl, dispatchX));
}

std::uint32_t groupsFor(std::uint32_t n) { return (n + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize; }

// Traces tile after tile, one submit each holding one dispatch per sample index, calling
// `done(push)` after each submit.
// With `readTile`, the tile's output (radiance, or probes) is copied to its readback buffer.
template <typename Done>
void traceTiles(CommandRunner& runner, Frame& f, std::uint32_t tile, std::uint32_t width, std::uint32_t height,
                std::uint32_t samples, bool readTile, bool probing, Done&& done) {
    const VkBuffer accumulated = readTile ? f.radiance.handle() : f.pixelSamples.handle();
    const GpuBuffer& output = probing ? f.probes : f.radiance;
    const GpuBuffer& readback = probing ? f.probesReadback : f.radianceReadback;
    const VkDeviceSize recordBytes = probing ? sizeof(gpu::PixelProbe) : sizeof(gpu::vec4);
    for (std::uint32_t y0 = 0; y0 < height; y0 += tile) {
        for (std::uint32_t x0 = 0; x0 < width; x0 += tile) {
            gpu::TilePush push{.origin = {x0, y0}, .extent = {std::min(tile, width - x0), std::min(tile, height - y0)}};
            VkCommandBuffer cmd = runner.begin();
            for (std::uint32_t s = 0; s < samples; ++s) {
                // Barrier to ensure the previous sample's sums are written before this one adds.
                if (s > 0) computeBarrier(cmd, accumulated);
                push.sampleIndex = s;
                dispatch(cmd, *f.tracer, push, groupsFor(push.extent.x), groupsFor(push.extent.y));
            }
            if (readTile) {
                // Barrier to ensure the shader's writes are done before they are copied out.
                bufferBarrier(cmd, output.handle(), VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                              VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
                const VkDeviceSize usedBytes = VkDeviceSize(push.extent.x) * push.extent.y * recordBytes;
                VkBufferCopy region{.srcOffset = 0, .dstOffset = 0, .size = usedBytes};
                vkCmdCopyBuffer(cmd, output.handle(), readback.handle(), 1, &region);
                // Barrier to ensure the copy is visible to the host once the fence signals.
                bufferBarrier(cmd, readback.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT,
                              VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT);
            }
            runner.submitAndWait();
            done(push);
        }
    }
}

// Copies `from` into the host-visible `to` at the end of `cmd`.
void readBack(VkCommandBuffer cmd, const GpuBuffer& from, const GpuBuffer& to) {
    // Barrier to ensure every shader write has landed before the copy.
    bufferBarrier(cmd, from.handle(), VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferCopy region{.srcOffset = 0, .dstOffset = 0, .size = from.size()};
    vkCmdCopyBuffer(cmd, from.handle(), to.handle(), 1, &region);
    // Barrier to ensure the copy is visible to the host once the fence signals.
    bufferBarrier(cmd, to.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT);
}

}  // namespace

RenderResult GpuRenderer::render(const Scene& scene, const GpuRenderOptions& options) {
    const std::uint32_t tile =
        options.tileSize != 0 ? options.tileSize
                              : (context_.info().type == VK_PHYSICAL_DEVICE_TYPE_CPU ? 128u : 512u);
    ensure(tile >= gpu::kWorkgroupSize, "tile size smaller than a workgroup");
    const Antialiasing& aa = scene.render.aa;
    const bool adaptive = aa.mode == AaMode::Adaptive;
    if (options.probe && aa.mode != AaMode::None) {
        throw UnsupportedError("probing pixels needs render.aa mode \"none\"");
    }
    const auto setupStart = Clock::now();
    const SceneFeatures features = options.specialise ? deriveFeatures(scene) : SceneFeatures::all();
    auto specialization = specializationFor(features, scene.render.maxDepth);
    specialization[gpu::kSpecSubgroupCounters] = context_.info().subgroupAdd ? 1u : 0u;
    specialization[gpu::kSpecSampling] = aa.mode != AaMode::None ? 1u : 0u;
    specialization[gpu::kSpecNaive] = options.naive;
    specialization[gpu::kSpecCountNodes] = options.countNodes ? 1u : 0u;
    specialization[gpu::kSpecProbe] = options.probe ? 1u : 0u;
    specialization[gpu::kSpecLoopGuard] = context_.info().type == VK_PHYSICAL_DEVICE_TYPE_CPU ? 1u : 0u;
    GpuSceneData data = packScene(scene);
    data.frame.samplesPerPixel = static_cast<gpu::uint>(
        aa.mode == AaMode::Uniform ? aa.spp : adaptive ? aa.baseSpp : 1);
    data.frame.sampleSeed = aa.seed;
    data.frame.aaThreshold = static_cast<float>(aa.threshold);
    const VulkanContext& context = context_;
    const auto width = static_cast<std::uint32_t>(scene.width);
    const auto height = static_cast<std::uint32_t>(scene.height);
    const VkDeviceSize pixels = VkDeviceSize(width) * height;

    Frame f;
    auto stage = [&](gpu::uint binding, const auto& records) {
        f.scene.push_back(stageRecords(context, records));
        f.sceneBindings.push_back(binding);
    };
    stage(gpu::kBindingFrame, std::vector<gpu::FrameUniforms>{data.frame});
    stage(gpu::kBindingMaterials, data.materials);
    stage(gpu::kBindingPrimitives, data.primitives);
    stage(gpu::kBindingPlanes, data.planes);
    stage(gpu::kBindingPointLights, data.pointLights);
    stage(gpu::kBindingAreaLights, data.areaLights);
    stage(gpu::kBindingBvhNodes, data.bvhNodes);
    stage(gpu::kBindingVertexNormals, data.vertexNormals);
    stage(gpu::kBindingPrimitiveIds, options.probe ? data.primitiveIds : std::vector<gpu::uint>{});

    // Outputs: the radiance of one tile (no AA, uniform) or the whole image's pixel samples and
    // work lists (adaptive), the ray counters, and their readback copies. Unused ones get a
    // minimal buffer (every binding must have one).
    const VkDeviceSize tileBytes = adaptive ? 16 : VkDeviceSize(tile) * tile * sizeof(gpu::vec4);
    const VkDeviceSize imagePixels = adaptive ? pixels : 1;
    f.radiance = GpuBuffer(context, tileBytes, kStorage, MemoryUse::DeviceLocal);
    f.radianceReadback = GpuBuffer(context, tileBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    const VkDeviceSize probeBytes = options.probe ? VkDeviceSize(tile) * tile * sizeof(gpu::PixelProbe)
                                                  : sizeof(gpu::PixelProbe);
    f.probes = GpuBuffer(context, probeBytes, kStorage, MemoryUse::DeviceLocal);
    if (options.probe) {
        f.probesReadback = GpuBuffer(context, probeBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    }
    f.counters = GpuBuffer(context, sizeof(gpu::RayCounters), kStorage, MemoryUse::DeviceLocal);
    f.countersReadback = GpuBuffer(context, sizeof(gpu::RayCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    f.pixelSamples = GpuBuffer(context, imagePixels * sizeof(gpu::PixelSamples), kStorage, MemoryUse::DeviceLocal);
    f.pixelLevels = GpuBuffer(context, imagePixels * sizeof(gpu::uint), kStorage, MemoryUse::DeviceLocal);
    f.workLists = GpuBuffer(context, 2 * imagePixels * sizeof(gpu::uint), kStorage, MemoryUse::DeviceLocal);
    f.adaptive = GpuBuffer(context, sizeof(gpu::AdaptiveControl), kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                           MemoryUse::DeviceLocal);
    if (adaptive) {
        f.pixelsReadback = GpuBuffer(context, f.pixelSamples.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
        f.adaptiveReadback = GpuBuffer(context, sizeof(gpu::AdaptiveControl), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       MemoryUse::Readback);
    }
    if (f.pixelSamples.size() > context.limits().maxStorageBufferRange) {
        throw UnsupportedError("adaptive antialiasing at " + std::to_string(width) + "x" + std::to_string(height) +
                               " needs a pixel buffer beyond the device's maxStorageBufferRange");
    }

    std::vector<VkBuffer> bindings(gpu::kBindingCount, VK_NULL_HANDLE);
    for (std::size_t i = 0; i < f.scene.size(); ++i) bindings[f.sceneBindings[i]] = f.scene[i].device.handle();
    bindings[gpu::kBindingImage] = f.radiance.handle();
    bindings[gpu::kBindingCounters] = f.counters.handle();
    bindings[gpu::kBindingPixelSamples] = f.pixelSamples.handle();
    bindings[gpu::kBindingPixelLevels] = f.pixelLevels.handle();
    bindings[gpu::kBindingWorkLists] = f.workLists.handle();
    bindings[gpu::kBindingAdaptive] = f.adaptive.handle();
    bindings[gpu::kBindingProbes] = f.probes.handle();
    ensure(std::none_of(bindings.begin(), bindings.end(), [](VkBuffer b) { return b == VK_NULL_HANDLE; }),
           "every binding has a buffer");
    auto pipeline = [&](std::span<const std::uint32_t> spirv, gpu::uint pass) {
        auto values = specialization;
        values[gpu::kSpecPass] = pass;
        f.pipelines.push_back(std::make_unique<ComputePipeline>(
            context, ComputePipelineDesc{.spirv = spirv,
                                         .storageBufferCount = gpu::kBindingCount,
                                         .pushConstantBytes = sizeof(gpu::TilePush),
                                         .specialization = values}));
        f.pipelines.back()->bindBuffers(bindings);
        return f.pipelines.back().get();
    };
    f.tracer = pipeline(whittedShaderSpirv(), adaptive ? gpu::kPassAdaptiveBase : gpu::kPassImage);
    if (adaptive) {
        f.refiner = pipeline(whittedShaderSpirv(), gpu::kPassAdaptiveRefine);
        f.detector = pipeline(adaptiveDetectShaderSpirv(), gpu::kPassImage);
        f.arguments = pipeline(adaptiveArgsShaderSpirv(), gpu::kPassImage);
    }

    // Upload: copy every staging buffer to its device buffer; zero the counters and lists.
    CommandRunner runner(context);
    VkCommandBuffer cmd = runner.begin();
    for (StagedBuffer& b : f.scene) {
        VkBufferCopy region{.srcOffset = 0, .dstOffset = 0, .size = b.device.size()};
        vkCmdCopyBuffer(cmd, b.staging.handle(), b.device.handle(), 1, &region);
        // Barrier to ensure the copies land before any dispatch reads the scene.
        bufferBarrier(cmd, b.device.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    }
    for (const GpuBuffer* b : {&f.counters, &f.pixelLevels, &f.adaptive}) {
        vkCmdFillBuffer(cmd, b->handle(), 0, VK_WHOLE_SIZE, 0);
        // Barrier to ensure the zeros are in place before any shader adds to them.
        bufferBarrier(cmd, b->handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    }
    runner.submitAndWait();

    // One empty dispatch per pipeline (a zero-sized tile: every invocation returns at once) so
    // that a driver that compiles pipelines lazily (lavapipe JITs at first dispatch) does it
    // during setup. The list passes see list counts of zero (detection in its list mode).
    cmd = runner.begin();
    for (const auto& p : f.pipelines) dispatch(cmd, *p, gpu::TilePush{.mode = gpu::kDetectPropagate}, 1, 1);
    runner.submitAndWait();

    RenderResult result;
    result.device = context.info().name;
    result.bvh = data.bvhStats;
    result.image = Image(scene.width, scene.height);
    result.setupSeconds = secondsSince(setupStart);
    const auto renderStart = Clock::now();

    if (options.probe) {
        result.probes.resize(std::size_t(pixels));
        std::vector<gpu::PixelProbe> tileProbes(std::size_t(tile) * tile);
        traceTiles(runner, f, tile, width, height, 1, true, true, [&](const gpu::TilePush& push) {
            f.probesReadback.read(tileProbes.data(), std::size_t(push.extent.x) * push.extent.y * sizeof(gpu::PixelProbe));
            for (std::uint32_t y = 0; y < push.extent.y; ++y) {
                for (std::uint32_t x = 0; x < push.extent.x; ++x) {
                    const gpu::PixelProbe& p = tileProbes[std::size_t(y) * push.extent.x + x];
                    result.probes[std::size_t(push.origin.y + y) * width + push.origin.x + x] =
                        PixelProbe{p.direction, p.t, p.point, p.signature};
                }
            }
        });
    } else if (!adaptive) {
        std::vector<gpu::vec4> tilePixels(std::size_t(tile) * tile);
        traceTiles(runner, f, tile, width, height, data.frame.samplesPerPixel, true, false, [&](const gpu::TilePush& push) {
            f.radianceReadback.read(tilePixels.data(), std::size_t(push.extent.x) * push.extent.y * sizeof(gpu::vec4));
            for (std::uint32_t y = 0; y < push.extent.y; ++y) {
                for (std::uint32_t x = 0; x < push.extent.x; ++x) {
                    const gpu::vec4& p = tilePixels[std::size_t(y) * push.extent.x + x];  // (sum, count)
                    result.image.at(int(push.origin.x + x), int(push.origin.y + y)) = glm::vec3(p) / p.w;
                }
            }
        });
    } else {
        // Base pass, tile by tile, into the whole image's pixel samples.
        traceTiles(runner, f, tile, width, height, data.frame.samplesPerPixel, false, false, [](const gpu::TilePush&) {});
        // Detection, list building and refinement, all on the device in one submit. Timestamps
        // bracket each detection + list-building step (the refinement's overhead).
        const int levels = adaptiveLevels(aa);
        ensure(levels <= kMaxAdaptiveLevels, "adaptive levels fit AdaptiveControl::levelPixels");
        const bool timed = context.limits().timestampComputeAndGraphics && context.limits().timestampPeriod > 0.0f;
        const std::uint32_t queries = 2u * std::uint32_t(levels);
        QueryPoolHandle queryPool;
        if (timed) {
            VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                       .queryType = VK_QUERY_TYPE_TIMESTAMP,
                                       .queryCount = queries};
            VkQueryPool pool = VK_NULL_HANDLE;
            VK_CHECK(vkCreateQueryPool(context.device(), &info, nullptr, &pool));
            queryPool = QueryPoolHandle(context.device(), pool);
        }
        auto stamp = [&](VkCommandBuffer c, std::uint32_t query) {
            if (timed) vkCmdWriteTimestamp(c, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queryPool.get(), query);
        };
        cmd = runner.begin();
        if (timed) vkCmdResetQueryPool(cmd, queryPool.get(), 0, queries);
        stamp(cmd, 0);
        for (const GpuBuffer* b : {&f.pixelSamples, &f.pixelLevels, &f.workLists, &f.adaptive}) computeBarrier(cmd, b->handle());
        dispatch(cmd, *f.detector, gpu::TilePush{.level = 0, .mode = gpu::kDetectBase}, groupsFor(width), groupsFor(height));
        for (int k = 1; k <= levels; ++k) {
            const gpu::uint built = gpu::uint((k - 1) % 2);  // detection after level k-1 built it
            // Barrier to ensure the list and its count are written before the arguments are made.
            computeBarrier(cmd, f.workLists.handle());
            computeBarrier(cmd, f.adaptive.handle());
            computeBarrier(cmd, f.pixelLevels.handle());
            dispatch(cmd, *f.arguments, gpu::TilePush{.listIn = built, .level = gpu::uint(k)}, 1, 1);
            // Barrier to ensure the indirect arguments are written before the dispatches read them.
            bufferBarrier(cmd, f.adaptive.handle(), VK_ACCESS_SHADER_WRITE_BIT,
                          VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                          VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                          VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
            stamp(cmd, 2u * std::uint32_t(k - 1) + 1u);
            gpu::TilePush refine{.listIn = built, .level = gpu::uint(k)};
            // One dispatch per sample index: a listed pixel traces index s when it has s samples.
            const int target = adaptiveTarget(aa, k);
            for (int s = aa.baseSpp; s < target; ++s) {
                // Barrier to ensure the previous sample's sums are written before this one adds.
                if (s > aa.baseSpp) computeBarrier(cmd, f.pixelSamples.handle());
                refine.sampleIndex = gpu::uint(s);
                dispatchIndirect(cmd, *f.refiner, refine, f.adaptive.handle());
            }
            if (k == levels) break;
            // Barrier to ensure the refined samples are written before detection reads them.
            computeBarrier(cmd, f.pixelSamples.handle());
            stamp(cmd, 2u * std::uint32_t(k));
            gpu::TilePush detect = refine;
            detect.mode = gpu::kDetectPropagate;
            detect.nextTarget = gpu::uint(adaptiveTarget(aa, k + 1));
            dispatchIndirect(cmd, *f.detector, detect, f.adaptive.handle());
        }
        readBack(cmd, f.pixelSamples, f.pixelsReadback);
        readBack(cmd, f.adaptive, f.adaptiveReadback);
        runner.submitAndWait();

        std::vector<gpu::PixelSamples> samples(pixels);
        f.pixelsReadback.read(samples.data(), samples.size() * sizeof(gpu::PixelSamples));
        for (std::uint32_t y = 0; y < height; ++y) {
            for (std::uint32_t x = 0; x < width; ++x) {
                const gpu::PixelSamples& p = samples[std::size_t(y) * width + x];
                result.image.at(int(x), int(y)) = p.sum / float(std::max(p.count, 1u));
            }
        }
        gpu::AdaptiveControl control{};
        f.adaptiveReadback.read(&control, sizeof control);
        for (int k = 0; k < levels; ++k) result.adaptiveLevelPixels.push_back(control.levelPixels[k]);
        if (timed) {
            std::vector<std::uint64_t> ticks(queries);
            VK_CHECK(vkGetQueryPoolResults(context.device(), queryPool.get(), 0, queries, ticks.size() * sizeof(std::uint64_t),
                                           ticks.data(), sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
            double sum = 0.0;
            for (std::uint32_t q = 0; q + 1 < queries; q += 2) sum += double(ticks[q + 1] - ticks[q]);
            result.adaptiveDetectSeconds = sum * double(context.limits().timestampPeriod) * 1e-9;
        }
    }

    cmd = runner.begin();
    bufferBarrier(cmd, f.counters.handle(), VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    readBack(cmd, f.counters, f.countersReadback);
    runner.submitAndWait();
    gpu::RayCounters c{};
    f.countersReadback.read(&c, sizeof c);
    result.rays = RayCounts{c.camera, c.shadow, c.reflected, c.refracted};
    result.bvhNodeVisits = c.nodes;
    if (c.loopLimit > 0) {
        throw UnsupportedError(std::to_string(c.loopLimit) + " subgroup(s) of shader invocations came near " + context.info().name +
                               "'s limit of 65,535 loop iterations, past which it cuts loops short: "
                               "the image would be wrong. Use --backend cpu, fewer area-light samples, or a smaller "
                               "max_depth");
    }
    result.renderSeconds = secondsSince(renderStart);
    return result;
}

}  // namespace eclair
