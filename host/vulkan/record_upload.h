// record_upload.h — copies host records into device buffers through one host-visible staging
// buffer of bounded size, refilled and submitted as often as needed: a scene of any size costs
// at most kUploadStagingBytes of staging memory, and a small one a single submit.
#pragma once

#include <cstdint>

#include "vulkan/gpu_buffer.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

inline constexpr std::uint64_t kUploadStagingBytes = std::uint64_t(32) << 20;

// Staging bytes for an upload of `totalBytes` in all.
inline std::uint64_t uploadStagingBytes(std::uint64_t totalBytes) {
    return totalBytes < kUploadStagingBytes ? totalBytes : kUploadStagingBytes;
}

class RecordUploader {
public:
    RecordUploader(const VulkanContext& context, CommandRunner& runner, std::uint64_t totalBytes);

    // Copies `bytes` from `source` to the start of `target`, in pieces as the staging buffer fills;
    // shader reads of `target` after finish() see them.
    void upload(const void* source, std::uint64_t bytes, const GpuBuffer& target);
    // Submits the copies still pending and waits for them.
    void finish();

private:
    void flush();

    CommandRunner& runner_;
    GpuBuffer staging_;
    std::uint64_t used_ = 0;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // open while copies are pending
};

}  // namespace eclair
