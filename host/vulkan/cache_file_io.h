// cache_file_io.h — reading and replacing the small files kept under the pipeline cache folder
// (pipeline caches, specialized SPIR-V): a read that never throws and a write by rename, so
// concurrent runs read a whole old file or a whole new one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace eclair {

// The file's bytes; false when it does not exist. Throws nothing: a file that is not regular, is
// over 256 MiB or cannot be read gives `problem`. A file read whole is marked as used now (its
// modification time), which keeps it from trimCacheFolder longest.
bool readCacheFile(const std::string& path, std::vector<std::uint8_t>& bytes, std::string& problem);

// Writes `bytes` to a temporary file beside `path`, then renames it over `path` (creating the
// folder), then trims the folder to cacheFolderLimit() (malformed: the default). Returns the
// problem, or "".
std::string replaceCacheFile(const std::string& path, const std::vector<std::uint8_t>& bytes);

// The most bytes the cache folder's files may hold together, as Mesa bounds its own shader cache:
// $ECLAIR_PIPELINE_CACHE_MAX_SIZE, a number of bytes with an optional K, M or G (powers of 1024),
// else kDefaultCacheFolderBytes. Throws SceneError naming the variable when it is set to
// something else (the renderer asks before it builds anything).
inline constexpr std::uint64_t kDefaultCacheFolderBytes = std::uint64_t(256) << 20;
std::uint64_t cacheFolderLimit();
// "512M" → 512 MiB; none for anything but digits and one optional suffix (or on overflow).
std::optional<std::uint64_t> parseCacheSize(const std::string& text);

// Deletes the folder's cache files (pipeline-*.bin and spirv-*.bin; temporary ones left by a
// write that never finished once they are an hour old), least recently used first, until those
// left hold at most `limit` bytes. Other files are not touched; a file another run deletes first
// is skipped. Throws nothing.
void trimCacheFolder(const std::string& folder, std::uint64_t limit);

}  // namespace eclair
