// pipeline_cache_file.h — the file a persistent VkPipelineCache is kept in: a 64-byte header that
// names the driver (vendor, device, driver version, pipelineCacheUUID) and the pipeline (a hash of
// its SPIR-V, specialization and layout), then the driver's cache data with its checksum. No
// Vulkan calls: the format is testable anywhere.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace eclair {

// What a cache file must have been made for.
struct PipelineCacheIdentity {
    std::uint32_t vendorId = 0;
    std::uint32_t deviceId = 0;
    std::uint32_t driverVersion = 0;
    std::array<std::uint8_t, 16> cacheUuid{};  // VkPhysicalDeviceProperties::pipelineCacheUUID
    std::uint64_t pipelineKey = 0;             // pipelineKeyOf
};

// The header as it lies at the start of the file (host byte order; another byte order fails
// the magic check).
struct PipelineCacheFileHeader {
    std::array<char, 8> magic;
    std::uint32_t headerBytes;
    std::uint32_t vendorId;
    std::uint32_t deviceId;
    std::uint32_t driverVersion;
    std::array<std::uint8_t, 16> cacheUuid;
    std::uint64_t pipelineKey;
    std::uint64_t dataBytes;
    std::uint64_t dataChecksum;  // fnv1a64 of the data
};
static_assert(sizeof(PipelineCacheFileHeader) == 64, "the cache file header is 64 bytes, no padding");

inline constexpr std::array<char, 8> kPipelineCacheMagic{'E', 'C', 'L', 'P', 'C', 'A', 'C', '1'};

// FNV-1a, 64 bits, continuing from `hash`.
std::uint64_t fnv1a64(std::span<const std::uint8_t> bytes, std::uint64_t hash = 0xcbf29ce484222325ull);

// The key of one pipeline: its SPIR-V words, specialization values and layout sizes.
std::uint64_t pipelineKeyOf(std::span<const std::uint32_t> spirv, std::span<const std::uint32_t> specialization,
                            std::uint32_t storageBufferCount, std::uint32_t pushConstantBytes);

std::vector<std::uint8_t> encodePipelineCacheFile(const PipelineCacheIdentity& identity,
                                                  std::span<const std::uint8_t> data);

// The driver data of a file made for `identity`; when the file is short, damaged or made for
// another driver or pipeline, no data and `problem` says why.
struct PipelineCacheFileContents {
    std::vector<std::uint8_t> data;
    std::string problem;  // empty when the file is good
};
PipelineCacheFileContents decodePipelineCacheFile(std::span<const std::uint8_t> file,
                                                  const PipelineCacheIdentity& identity);

// Where cache files go: $ECLAIR_PIPELINE_CACHE_DIR, else $XDG_CACHE_HOME/eclair, else
// $HOME/.cache/eclair; "" when ECLAIR_PIPELINE_CACHE=0 or no folder can be named.
std::string pipelineCacheDirectory();

// "<directory>/pipeline-<16 hex digits of the key>-<8 of the driver>.bin".
std::string pipelineCacheFileName(const std::string& directory, const PipelineCacheIdentity& identity);

}  // namespace eclair
