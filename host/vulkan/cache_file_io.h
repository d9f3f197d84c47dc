// cache_file_io.h — reading and replacing the small files kept under the pipeline cache folder
// (pipeline caches, specialized SPIR-V): a read that never throws and a write by rename, so
// concurrent runs read a whole old file or a whole new one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eclair {

// The file's bytes; false when it does not exist. Throws nothing: a file that is not regular, is
// over 256 MiB or cannot be read gives `problem`.
bool readCacheFile(const std::string& path, std::vector<std::uint8_t>& bytes, std::string& problem);

// Writes `bytes` to a temporary file beside `path`, then renames it over `path` (creating the
// folder). Returns the problem, or "".
std::string replaceCacheFile(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace eclair
