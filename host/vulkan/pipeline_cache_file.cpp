#include "vulkan/pipeline_cache_file.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace eclair {

std::uint64_t fnv1a64(std::span<const std::uint8_t> bytes, std::uint64_t hash) {
    for (std::uint8_t b : bytes) {
        hash ^= b;
        hash *= 0x100000001b3ull;
    }
    return hash;
}

std::uint64_t pipelineKeyOf(std::span<const std::uint32_t> spirv, std::span<const std::uint32_t> specialization,
                            std::uint32_t storageBufferCount, std::uint32_t pushConstantBytes) {
    auto bytesOf = [](std::span<const std::uint32_t> words) {
        return std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(words.data()), words.size_bytes());
    };
    const std::array<std::uint32_t, 4> sizes{static_cast<std::uint32_t>(spirv.size()),
                                             static_cast<std::uint32_t>(specialization.size()), storageBufferCount,
                                             pushConstantBytes};
    std::uint64_t hash = fnv1a64(bytesOf(sizes));
    hash = fnv1a64(bytesOf(spirv), hash);
    return fnv1a64(bytesOf(specialization), hash);
}

std::vector<std::uint8_t> encodePipelineCacheFile(const PipelineCacheIdentity& identity,
                                                  std::span<const std::uint8_t> data) {
    const PipelineCacheFileHeader header{.magic = kPipelineCacheMagic,
                                         .headerBytes = sizeof(PipelineCacheFileHeader),
                                         .vendorId = identity.vendorId,
                                         .deviceId = identity.deviceId,
                                         .driverVersion = identity.driverVersion,
                                         .cacheUuid = identity.cacheUuid,
                                         .pipelineKey = identity.pipelineKey,
                                         .dataBytes = data.size(),
                                         .dataChecksum = fnv1a64(data)};
    std::vector<std::uint8_t> file(sizeof header + data.size());
    std::memcpy(file.data(), &header, sizeof header);
    if (!data.empty()) std::memcpy(file.data() + sizeof header, data.data(), data.size());
    return file;
}

PipelineCacheFileContents decodePipelineCacheFile(std::span<const std::uint8_t> file,
                                                  const PipelineCacheIdentity& identity) {
    PipelineCacheFileHeader h{};
    if (file.size() < sizeof h) return {{}, "shorter than its header (" + std::to_string(file.size()) + " bytes)"};
    std::memcpy(&h, file.data(), sizeof h);
    if (h.magic != kPipelineCacheMagic || h.headerBytes != sizeof h) return {{}, "not an Eclair pipeline cache file"};
    if (h.vendorId != identity.vendorId || h.deviceId != identity.deviceId ||
        h.driverVersion != identity.driverVersion || h.cacheUuid != identity.cacheUuid) {
        return {{}, "made by another device or driver"};
    }
    if (h.pipelineKey != identity.pipelineKey) return {{}, "made for another pipeline"};
    const std::span<const std::uint8_t> data = file.subspan(sizeof h);
    if (h.dataBytes != data.size()) {
        return {{}, "truncated or padded: " + std::to_string(data.size()) + " data bytes where the header says " +
                        std::to_string(h.dataBytes)};
    }
    if (fnv1a64(data) != h.dataChecksum) return {{}, "its data does not match its checksum"};
    return {{data.begin(), data.end()}, ""};
}

std::string pipelineCacheDirectory() {
    const char* enabled = std::getenv("ECLAIR_PIPELINE_CACHE");
    if (enabled && std::strcmp(enabled, "0") == 0) return "";
    namespace fs = std::filesystem;
    if (const char* dir = std::getenv("ECLAIR_PIPELINE_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/') return (fs::path(xdg) / "eclair").string();
    if (const char* home = std::getenv("HOME"); home && *home == '/') {
        return (fs::path(home) / ".cache" / "eclair").string();
    }
    return "";
}

std::string pipelineCacheFileName(const std::string& directory, const PipelineCacheIdentity& identity) {
    const std::span<const std::uint8_t> uuid(identity.cacheUuid);
    const std::array<std::uint32_t, 3> ids{identity.vendorId, identity.deviceId, identity.driverVersion};
    const std::uint64_t driver =
        fnv1a64(uuid, fnv1a64({reinterpret_cast<const std::uint8_t*>(ids.data()), sizeof ids}));
    char name[64];
    std::snprintf(name, sizeof name, "pipeline-%016llx-%08llx.bin",
                  static_cast<unsigned long long>(identity.pipelineKey),
                  static_cast<unsigned long long>(driver & 0xffffffffull));
    return (std::filesystem::path(directory) / name).string();
}

}  // namespace eclair
