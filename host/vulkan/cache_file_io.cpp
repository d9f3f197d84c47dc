#include "vulkan/cache_file_io.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace eclair {

namespace fs = std::filesystem;

namespace {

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
    }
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
    return "";
}

}  // namespace eclair
