#include "io/text_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/decimal_number.h"
#include "scene/errors.h"

namespace eclair {
namespace {

// Closes the descriptor on every way out of readTextFile.
struct FileDescriptor {
    int fd;
    ~FileDescriptor() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::string readTextFile(const std::string& path, const std::string& what, ReadBudget* budget) {
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
    FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0) throw SceneError(path + ": cannot open " + what + ": " + std::strerror(errno));
    struct stat info {};
    if (::fstat(file.fd, &info) != 0) throw SceneError(path + ": cannot read " + what + ": " + std::strerror(errno));
    if (S_ISDIR(info.st_mode)) throw SceneError(path + ": cannot read " + what + ": is a directory");
    if (!S_ISREG(info.st_mode)) throw SceneError(path + ": cannot read " + what + ": is not a regular file");
    const auto tooLarge = [&] {
        return SceneError(path + ": " + what + " is larger than the limit of " + std::to_string(kMaxInputFileBytes) +
                          " bytes (1 GiB)");
    };
    if (std::uint64_t(info.st_size) > kMaxInputFileBytes) throw tooLarge();
    // The load's total: what it has read before this file plus `size` bytes of it.
    const auto withinBudget = [&](std::uint64_t size) {
        if (!budget || size <= budget->limit - std::min(budget->used, budget->limit)) return;
        throw SceneError(path + ": " + what + " of " + std::to_string(size) + " bytes takes the load past its limit of " +
                         std::to_string(budget->limit) + " bytes read in all (" + std::to_string(budget->used) +
                         " read before it from the scene, its includes, meshes and material files)");
    };
    withinBudget(std::uint64_t(info.st_size));
    std::string text(static_cast<std::size_t>(info.st_size), '\0');
    std::size_t size = 0;
    char more[65536];
    for (;;) {
        // Past the size fstat reported (files under /proc report 0), read on in chunks up to the
        // limit: the file may have grown.
        const bool within = size < text.size();
        char* into = within ? text.data() + size : more;
        const ssize_t n = ::read(file.fd, into, within ? text.size() - size : sizeof more);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw SceneError(path + ": read error in " + what + ": " + std::strerror(errno));
        if (n == 0) break;
        if (!within) {
            if (size + std::size_t(n) > kMaxInputFileBytes) throw tooLarge();
            withinBudget(size + std::size_t(n));
            text.append(more, std::size_t(n));
        }
        size += static_cast<std::size_t>(n);
    }
    text.resize(size);
    if (budget) budget->used += size;
    return text;
}

void forEachLine(std::string_view text, const std::function<void(std::string_view, int)>& line) {
    // The next "\n" and the next "\r" are each found by memchr and searched again only once
    // passed: a file without "\r" is searched for it once.
    const char* const end = text.data() + text.size();
    const auto next = [end](const char* from, char c) {
        const void* found = from < end ? std::memchr(from, c, std::size_t(end - from)) : nullptr;
        return found ? static_cast<const char*>(found) : end;
    };
    const char* p = text.data();
    const char* newline = next(p, '\n');
    const char* carriageReturn = next(p, '\r');
    int number = 0;
    while (p < end) {
        if (newline < p) newline = next(p, '\n');
        if (carriageReturn < p) carriageReturn = next(p, '\r');
        const char* stop = std::min(newline, carriageReturn);
        line(std::string_view(p, std::size_t(stop - p)), ++number);
        p = stop + 1;
        if (stop < end && *stop == '\r' && p < end && *p == '\n') ++p;
    }
}

std::vector<std::string_view> splitWords(std::string_view line) {
    std::vector<std::string_view> words;
    splitWords(line, words);
    return words;
}

void splitWords(std::string_view line, std::vector<std::string_view>& words) {
    words.clear();
    const char* p = line.data();
    const char* const end = p + line.size();
    while (p != end) {
        while (p != end && isWordSpace(*p)) ++p;
        const char* const start = p;
        while (p != end && !isWordSpace(*p)) ++p;
        if (p != start) words.emplace_back(start, std::size_t(p - start));
    }
}

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && isWordSpace(text.front())) text.remove_prefix(1);
    while (!text.empty() && isWordSpace(text.back())) text.remove_suffix(1);
    return text;
}

bool parseNumber(std::string_view token, double& value) {
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;
    if (parseShortDecimal(std::string_view(first, std::size_t(last - first)), value)) return true;
    auto [end, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && end == last;
}

std::string formatNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace eclair
