// pipeline_cache.h — a VkPipelineCache kept between runs in one file per pipeline and driver
// (vulkan/pipeline_cache_file.h), so a warm start skips the driver's shader compile. A missing
// file is a cold start; a damaged or mismatched one is ignored with a note and replaced; the file
// is replaced by rename, so concurrent runs read a whole old file or a whole new one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vulkan/pipeline_cache_file.h"
#include "vulkan/vulkan_context.h"
#include "vulkan/vulkan_handles.h"

namespace eclair {

// The identity a cache file of `pipelineKey` must carry on this context's device and driver.
PipelineCacheIdentity pipelineCacheIdentity(const VulkanContext& context, std::uint64_t pipelineKey);

class PersistentPipelineCache {
public:
    // Reads the pipeline's file under `directory`; "" keeps the cache in memory only.
    PersistentPipelineCache(const VulkanContext& context, std::uint64_t pipelineKey, const std::string& directory);

    VkPipelineCache handle() const { return cache_.get(); }
    bool warm() const { return warm_; }  // started from a good file
    // Writes the driver's data to the file unless it came from there; a failure is a note.
    void save();
    const std::vector<std::string>& notes() const { return notes_; }

private:
    VkDevice device_;
    PipelineCacheIdentity identity_;
    std::string path_;  // "" : not persistent
    bool warm_ = false;
    PipelineCacheHandle cache_;
    std::vector<std::string> notes_;
};

}  // namespace eclair
