#include "vulkan/record_upload.h"

#include <algorithm>

namespace eclair {

RecordUploader::RecordUploader(const VulkanContext& context, CommandRunner& runner, std::uint64_t totalBytes)
    : runner_(runner),
      staging_(context, std::max<std::uint64_t>(1, uploadStagingBytes(totalBytes)), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
               MemoryUse::Upload) {}

void RecordUploader::upload(const void* source, std::uint64_t bytes, const GpuBuffer& target) {
    ensure(bytes <= target.size(), "RecordUploader::upload past the end of its target");
    for (std::uint64_t done = 0; done < bytes;) {
        if (used_ == staging_.size()) flush();
        const std::uint64_t piece = std::min(bytes - done, staging_.size() - used_);
        staging_.write(static_cast<const char*>(source) + done, piece, used_);
        if (cmd_ == VK_NULL_HANDLE) cmd_ = runner_.begin();
        VkBufferCopy region{.srcOffset = used_, .dstOffset = done, .size = piece};
        vkCmdCopyBuffer(cmd_, staging_.handle(), target.handle(), 1, &region);
        // Barrier to ensure the copy lands before any dispatch reads the records.
        bufferBarrier(cmd_, target.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
        used_ += piece;
        done += piece;
    }
}

void RecordUploader::flush() {
    if (cmd_ != VK_NULL_HANDLE) runner_.submitAndWait();
    cmd_ = VK_NULL_HANDLE;
    used_ = 0;
}

void RecordUploader::finish() { flush(); }

}  // namespace eclair
