#include "vulkan/compute_pipeline.h"

#include <algorithm>
#include <vector>

#include "gpu_types.h"

#include "scene/errors.h"
#include "vulkan/pipeline_cache.h"
#include "vulkan/specialized_spirv.h"
#include "vulkan/vulkan_check.h"

namespace eclair {

std::vector<VkDescriptorType> kernelBindings(bool texels) {
    std::vector<VkDescriptorType> types(gpu::kBindingCount, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    if (texels) types.resize(gpu::kBindingCount + gpu::kTexelBindingCount, VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER);
    return types;
}

ComputePipeline::ComputePipeline(const VulkanContext& context, const ComputePipelineDesc& desc)
    : device_(context.device()), bindings_(desc.bindings.begin(), desc.bindings.end()) {
    // Descriptor set layout: binding i of type bindings_[i], visible to the compute stage.
    std::vector<VkDescriptorSetLayoutBinding> bindings(bindings_.size());
    for (std::uint32_t i = 0; i < bindings.size(); ++i) {
        bindings[i] = {.binding = i, .descriptorType = bindings_[i], .descriptorCount = 1, .stageFlags = VK_SHADER_STAGE_COMPUTE_BIT};
    }
    VkDescriptorSetLayoutCreateInfo setInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
        .bindingCount = static_cast<std::uint32_t>(bindings.size()),
        .pBindings = bindings.data(),
    };
    setLayout_ = VK_CREATE(DescriptorSetLayoutHandle, vkCreateDescriptorSetLayout, device_, setInfo);
    const VkDescriptorSetLayout setLayout = setLayout_.get();

    VkPushConstantRange push{.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT,
                             .offset = 0,
                             .size = desc.pushConstantBytes};
    ensure(desc.pushConstantBytes <= context.limits().maxPushConstantsSize,
           "push constants exceed maxPushConstantsSize");
    VkPipelineLayoutCreateInfo layoutInfo{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
        .setLayoutCount = 1,
        .pSetLayouts = &setLayout,
        .pushConstantRangeCount = desc.pushConstantBytes ? 1u : 0u,
        .pPushConstantRanges = &push,
    };
    layout_ = VK_CREATE(PipelineLayoutHandle, vkCreatePipelineLayout, device_, layoutInfo);

    SpecializedSpirv module;
    if (desc.freezeSpecialization) {
        module = specializedSpirv(desc.spirv, desc.specialization, desc.pipelineCacheDirectory);
        frozen_ = module.specialized;
        notes_ = module.notes;
    }
    const std::span<const std::uint32_t> code = desc.freezeSpecialization ? std::span<const std::uint32_t>(module.words) : desc.spirv;
    VkShaderModuleCreateInfo moduleInfo{
        .sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
        .codeSize = code.size_bytes(),
        .pCode = code.data(),
    };
    const ShaderModuleHandle shader = VK_CREATE(ShaderModuleHandle, vkCreateShaderModule, device_, moduleInfo);

    // Specialization: constant_id i reads 4 bytes at offset 4 i (VkBool32 or uint). A frozen module
    // has no constant_id left; its entries then name none, which Vulkan allows.
    std::vector<VkSpecializationMapEntry> entries(desc.specialization.size());
    for (std::uint32_t i = 0; i < entries.size(); ++i) {
        entries[i] = {.constantID = i, .offset = 4 * i, .size = 4};
    }
    VkSpecializationInfo specialization{
        .mapEntryCount = static_cast<std::uint32_t>(entries.size()),
        .pMapEntries = entries.data(),
        .dataSize = desc.specialization.size_bytes(),
        .pData = desc.specialization.data(),
    };
    VkComputePipelineCreateInfo pipelineInfo{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = shader.get(),
                  .pName = "main",
                  .pSpecializationInfo = &specialization},
        .layout = layout_.get(),
    };
    PersistentPipelineCache cache(context,
                                  pipelineKeyOf(code, desc.specialization, static_cast<std::uint32_t>(bindings_.size()),
                                                desc.pushConstantBytes),
                                  desc.pipelineCacheDirectory);
    VkPipeline pipeline = VK_NULL_HANDLE;
    VK_CHECK(vkCreateComputePipelines(device_, cache.handle(), 1, &pipelineInfo, nullptr, &pipeline));
    pipeline_ = PipelineHandle(device_, pipeline);
    cache.save();
    warmCache_ = cache.warm();
    notes_.insert(notes_.end(), cache.notes().begin(), cache.notes().end());

    std::vector<VkDescriptorPoolSize> poolSizes;
    for (VkDescriptorType type : bindings_) {
        auto same = std::find_if(poolSizes.begin(), poolSizes.end(), [&](const VkDescriptorPoolSize& p) { return p.type == type; });
        if (same == poolSizes.end()) poolSizes.push_back({.type = type, .descriptorCount = 1});
        else ++same->descriptorCount;
    }
    VkDescriptorPoolCreateInfo poolInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
        .maxSets = 1,
        .poolSizeCount = static_cast<std::uint32_t>(poolSizes.size()),
        .pPoolSizes = poolSizes.data(),
    };
    pool_ = VK_CREATE(DescriptorPoolHandle, vkCreateDescriptorPool, device_, poolInfo);
    VkDescriptorSetAllocateInfo allocInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
        .descriptorPool = pool_.get(),
        .descriptorSetCount = 1,
        .pSetLayouts = &setLayout,
    };
    VK_CHECK(vkAllocateDescriptorSets(device_, &allocInfo, &set_));
}

void ComputePipeline::bindBuffers(std::span<const VkBuffer> buffers) {
    std::vector<VkDescriptorBufferInfo> infos(buffers.size());
    std::vector<VkWriteDescriptorSet> writes(buffers.size());
    for (std::uint32_t i = 0; i < buffers.size(); ++i) {
        ensure(i < bindings_.size() && bindings_[i] != VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, "bindBuffers: a buffer for each buffer binding");
        infos[i] = {.buffer = buffers[i], .offset = 0, .range = VK_WHOLE_SIZE};
        writes[i] = {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                     .dstSet = set_,
                     .dstBinding = i,
                     .descriptorCount = 1,
                     .descriptorType = bindings_[i],
                     .pBufferInfo = &infos[i]};
    }
    ensure(buffers.size() == bindings_.size() || bindings_[buffers.size()] == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER,
           "bindBuffers: a buffer for each buffer binding");
    vkUpdateDescriptorSets(device_, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

void ComputePipeline::bindTexelBuffers(std::span<const VkBufferView> views) {
    std::vector<VkWriteDescriptorSet> writes;
    for (std::uint32_t b = 0; b < bindings_.size(); ++b) {
        if (bindings_[b] != VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER) continue;
        ensure(writes.size() < views.size(), "bindTexelBuffers: a view for each texel binding");
        writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                          .dstSet = set_,
                          .dstBinding = b,
                          .descriptorCount = 1,
                          .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER,
                          .pTexelBufferView = &views[writes.size()]});
    }
    ensure(writes.size() == views.size(), "bindTexelBuffers: a view for each texel binding");
    vkUpdateDescriptorSets(device_, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace eclair
