#include "vulkan/cache_file_io.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "scene/errors.h"

namespace eclair {

namespace fs = std::filesystem;

namespace {

constexpr const char* kCacheLimitVariable = "ECLAIR_PIPELINE_CACHE_MAX_SIZE";

// The folder's limit as the environment sets it: the default where the variable is unset, none
// where it is malformed.
std::optional<std::uint64_t> configuredLimit() {
    const char* text = std::getenv(kCacheLimitVariable);
    return text ? parseCacheSize(text) : std::optional<std::uint64_t>(kDefaultCacheFolderBytes);
}

// Larger files are not ours to read whole: treated as damaged.
constexpr std::uintmax_t kMaxCacheFileBytes = std::uintmax_t(256) << 20;

}  // namespace

bool readCacheFile(const std::string& path, std::vector<std::uint8_t>& bytes, std::string& problem) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) return false;
    if (!fs::is_regular_file(status)) {
        problem = "not a regular file";
        return true;
    }
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) {
        problem = "cannot be read: " + ec.message();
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
        return true;
    }
    fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // used now (trimCacheFolder)
    return true;
}

std::string replaceCacheFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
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
    trimCacheFolder(fs::path(path).parent_path().string(), configuredLimit().value_or(kDefaultCacheFolderBytes));
    return "";
}

std::optional<std::uint64_t> parseCacheSize(const std::string& text) {
    std::size_t digits = 0;
    std::uint64_t value = 0;
    for (; digits < text.size() && text[digits] >= '0' && text[digits] <= '9'; ++digits) {
        if (value > (std::numeric_limits<std::uint64_t>::max() - 9) / 10) return std::nullopt;
        value = value * 10 + std::uint64_t(text[digits] - '0');
    }
    if (digits == 0 || text.size() > digits + 1) return std::nullopt;
    int shift = 0;
    if (text.size() == digits + 1) {
        const char unit = text[digits];
        shift = unit == 'K' || unit == 'k' ? 10 : unit == 'M' || unit == 'm' ? 20 : unit == 'G' || unit == 'g' ? 30 : -1;
        if (shift < 0) return std::nullopt;
    }
    if (value > (std::numeric_limits<std::uint64_t>::max() >> shift)) return std::nullopt;
    return value << shift;
}

std::uint64_t cacheFolderLimit() {
    if (const std::optional<std::uint64_t> limit = configuredLimit()) return *limit;
    throw SceneError(std::string(kCacheLimitVariable) + "=" + std::getenv(kCacheLimitVariable) +
                     ": not a size (bytes, or a number with K, M or G, e.g. 512M)");
}

void trimCacheFolder(const std::string& folder, std::uint64_t limit) {
    struct Entry {
        fs::path path;
        std::uint64_t bytes;
        fs::file_time_type used;
    };
    std::vector<Entry> files;
    std::uint64_t total = 0;
    const fs::file_time_type now = fs::file_time_type::clock::now();
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const bool ours = name.rfind("pipeline-", 0) == 0 || name.rfind("spirv-", 0) == 0;
        if (!ours) continue;
        std::error_code e;
        if (!it->is_regular_file(e) || e) continue;
        const std::uint64_t bytes = it->file_size(e);
        const fs::file_time_type used = it->last_write_time(e);
        if (e) continue;
        const bool finished = name.size() > 4 && name.compare(name.size() - 4, 4, ".bin") == 0;
        if (!finished) {  // a temporary file (replaceCacheFile's pattern) of a write that never ended
            if (now - used > std::chrono::hours(1)) fs::remove(it->path(), e);
            continue;
        }
        files.push_back({it->path(), bytes, used});
        total += bytes;
    }
    if (total <= limit) return;
    std::sort(files.begin(), files.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
    for (const Entry& f : files) {
        if (total <= limit) break;
        std::error_code e;
        fs::remove(f.path, e);  // another run may have removed it first: counted gone either way
        total -= f.bytes;
    }
}

}  // namespace eclair
