// compute_pipeline.h — a compute pipeline over one descriptor set of storage buffers, with a
// push-constant range and specialization constants, created through a persistent pipeline cache
// (vulkan/pipeline_cache.h) where the description names its folder.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "vulkan/vulkan_context.h"
#include "vulkan/vulkan_handles.h"

namespace eclair {

struct ComputePipelineDesc {
    std::span<const std::uint32_t> spirv;
    std::uint32_t storageBufferCount = 0;           // bindings 0 .. count-1
    std::uint32_t texelBufferCount = 0;             // then uniform texel buffers: bindings count .. count + this - 1
    std::uint32_t pushConstantBytes = 0;
    std::span<const std::uint32_t> specialization;  // value of constant_id i at index i
    std::string pipelineCacheDirectory;             // "": no cache file (pipelineCacheDirectory())
    // Create the module from specializedSpirv(spirv, specialization) (vulkan/specialized_spirv.h,
    // kept in the same folder), not from spirv as built.
    bool freezeSpecialization = false;
};

class ComputePipeline {
public:
    ComputePipeline(const VulkanContext& context, const ComputePipelineDesc& desc);

    // Points binding i at buffers[i] (whole range).
    void bindBuffers(std::span<const VkBuffer> buffers);
    // Points texel buffer binding storageBufferCount + i at views[i].
    void bindTexelBuffers(std::span<const VkBufferView> views);

    VkPipeline pipeline() const { return pipeline_.get(); }
    VkPipelineLayout layout() const { return layout_.get(); }
    VkDescriptorSet descriptorSet() const { return set_; }
    bool warmCache() const { return warmCache_; }  // its cache file held the compiled pipeline
    bool frozen() const { return frozen_; }        // created from frozen, reduced SPIR-V
    const std::vector<std::string>& notes() const { return notes_; }  // about the cache file

private:
    VkDevice device_;
    std::uint32_t bufferCount_;
    std::uint32_t texelBufferCount_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
    DescriptorPoolHandle pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;  // freed with the pool
    bool warmCache_ = false;
    bool frozen_ = false;
    std::vector<std::string> notes_;
};

}  // namespace eclair
