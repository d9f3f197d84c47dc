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
    // The descriptor type of binding i: storage and uniform buffers (bindBuffers), then uniform
    // texel buffers (bindTexelBuffers); kernelBindings() for the kernels' set.
    std::span<const VkDescriptorType> bindings;
    std::uint32_t pushConstantBytes = 0;
    std::span<const std::uint32_t> specialization;  // value of constant_id i at index i
    std::string pipelineCacheDirectory;             // "": no cache file (pipelineCacheDirectory())
    // Create the module from specializedSpirv(spirv, specialization) (vulkan/specialized_spirv.h,
    // kept in the same folder), not from spirv as built.
    bool freezeSpecialization = false;
};

// The descriptor types of the kernels' one set (the kBinding* of shaders/gpu_types.h): every record
// array and output a storage buffer, then, for an unchunked layout (`texels`), the
// kTexelBindingCount record texel views. (The frame uniforms as a uniform buffer, tried: one load
// per member on lavapipe, but adaptive renders took 17-21 % longer, docs/performance.md.)
std::vector<VkDescriptorType> kernelBindings(bool texels);

class ComputePipeline {
public:
    ComputePipeline(const VulkanContext& context, const ComputePipelineDesc& desc);

    // Points buffer binding i at buffers[i] (whole range), one buffer per buffer binding.
    void bindBuffers(std::span<const VkBuffer> buffers);
    // Points the i-th texel buffer binding at views[i].
    void bindTexelBuffers(std::span<const VkBufferView> views);

    VkPipeline pipeline() const { return pipeline_.get(); }
    VkPipelineLayout layout() const { return layout_.get(); }
    VkDescriptorSet descriptorSet() const { return set_; }
    bool warmCache() const { return warmCache_; }  // its cache file held the compiled pipeline
    bool frozen() const { return frozen_; }        // created from frozen, reduced SPIR-V
    const std::vector<std::string>& notes() const { return notes_; }  // about the cache file

private:
    VkDevice device_;
    std::vector<VkDescriptorType> bindings_;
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
