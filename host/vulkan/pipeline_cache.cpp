#include "vulkan/pipeline_cache.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "vulkan/vulkan_check.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

// Larger files are not ours to read whole: treated as damaged.
constexpr std::uintmax_t kMaxCacheFileBytes = std::uintmax_t(256) << 20;

// The file's bytes; false when it does not exist. Throws nothing: a read problem is `problem`.
bool readCacheFile(const std::string& path, std::vector<std::uint8_t>& bytes, std::string& problem) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) return false;
    if (!fs::is_regular_file(path, ec)) {
        problem = "not a regular file";
        return true;
    }
    if (size > kMaxCacheFileBytes) {
        problem = "larger than " + std::to_string(kMaxCacheFileBytes >> 20) + " MiB";
        return true;
    }
    std::ifstream in(path, std::ios::binary);
    bytes.resize(size);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
        problem = "cannot be read";
        bytes.clear();
    }
    return true;
}

// Writes `bytes` to a temporary file beside `path`, then renames it over `path`. Returns the
// problem, or "".
std::string replaceFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    if (ec) return "cannot create its folder: " + ec.message();
    std::string pattern = path + ".XXXXXX";
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) return std::string("cannot create a temporary file: ") + std::strerror(errno);
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n <= 0) break;
        written += static_cast<std::size_t>(n);
    }
    const bool closed = ::close(fd) == 0;
    if (written != bytes.size() || !closed || std::rename(pattern.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(pattern.c_str());
        return "cannot write: " + reason;
    }
    return "";
}

}  // namespace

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
    if (const std::string problem = replaceFile(path_, encodePipelineCacheFile(identity_, data)); !problem.empty()) {
        notes_.push_back("pipeline cache " + path_ + ": " + problem + "; not kept");
    }
}

}  // namespace eclair
