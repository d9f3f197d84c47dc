#include "vulkan/pipeline_cache.h"

#include <cstring>

#include "vulkan/cache_file_io.h"
#include "vulkan/vulkan_check.h"

namespace eclair {

PipelineCacheIdentity pipelineCacheIdentity(const VulkanContext& context, std::uint64_t pipelineKey) {
    const VkPhysicalDeviceProperties& p = context.properties();
    PipelineCacheIdentity id{.vendorId = p.vendorID, .deviceId = p.deviceID, .driverVersion = p.driverVersion,
                             .pipelineKey = pipelineKey};
    std::memcpy(id.cacheUuid.data(), p.pipelineCacheUUID, VK_UUID_SIZE);
    return id;
}

PersistentPipelineCache::PersistentPipelineCache(const VulkanContext& context, std::uint64_t pipelineKey,
                                                 const std::string& directory)
    : device_(context.device()), identity_(pipelineCacheIdentity(context, pipelineKey)) {
    std::vector<std::uint8_t> data;
    if (!directory.empty()) {
        path_ = pipelineCacheFileName(directory, identity_);
        std::vector<std::uint8_t> file;
        std::string problem;
        if (readCacheFile(path_, file, problem)) {
            if (problem.empty()) {
                PipelineCacheFileContents contents = decodePipelineCacheFile(file, identity_);
                problem = std::move(contents.problem);
                data = std::move(contents.data);
            }
            if (!problem.empty()) notes_.push_back("pipeline cache " + path_ + ": " + problem + "; ignored and rebuilt");
        }
    }
    VkPipelineCacheCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO,
                                   .initialDataSize = data.size(),
                                   .pInitialData = data.empty() ? nullptr : data.data()};
    VkPipelineCache cache = VK_NULL_HANDLE;
    if (!data.empty() && vkCreatePipelineCache(device_, &info, nullptr, &cache) == VK_SUCCESS) {
        warm_ = true;
        cache_ = PipelineCacheHandle(device_, cache);
        return;
    }
    if (!data.empty()) notes_.push_back("pipeline cache " + path_ + ": the driver refused its data; rebuilt");
    info.initialDataSize = 0;
    info.pInitialData = nullptr;
    cache_ = VK_CREATE(PipelineCacheHandle, vkCreatePipelineCache, device_, info);
}

void PersistentPipelineCache::save() {
    if (path_.empty() || warm_) return;
    std::size_t size = 0;
    VK_CHECK(vkGetPipelineCacheData(device_, cache_.get(), &size, nullptr));
    std::vector<std::uint8_t> data(size);
    VK_CHECK(vkGetPipelineCacheData(device_, cache_.get(), &size, data.data()));
    data.resize(size);
    if (const std::string problem = replaceCacheFile(path_, encodePipelineCacheFile(identity_, data)); !problem.empty()) {
        notes_.push_back("pipeline cache " + path_ + ": " + problem + "; not kept");
    }
}

}  // namespace eclair
