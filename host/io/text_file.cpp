#include "io/text_file.h"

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

std::string readTextFile(const std::string& path, const std::string& what) {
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
            text.append(more, std::size_t(n));
        }
        size += static_cast<std::size_t>(n);
    }
    text.resize(size);
    return text;
}

void forEachLine(std::string_view text, const std::function<void(std::string_view, int)>& line) {
    // One test per byte: find_first_of("\r\n") searches the set for every character.
    const char* const end = text.data() + text.size();
    const char* p = text.data();
    int number = 0;
    while (p < end) {
        const char* stop = p;
        while (stop < end && *stop != '\n' && *stop != '\r') ++stop;
        line(std::string_view(p, std::size_t(stop - p)), ++number);
        p = stop + 1;
        if (stop < end && *stop == '\r' && p < end && *p == '\n') ++p;
    }
}

namespace {
// std::isspace in the C locale, without the call: space, \t, \n, \v, \f, \r.
bool isSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
}  // namespace

std::vector<std::string_view> splitWords(std::string_view line) {
    std::vector<std::string_view> words;
    splitWords(line, words);
    return words;
}

void splitWords(std::string_view line, std::vector<std::string_view>& words) {
    words.clear();
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i])) ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
}

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
    while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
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
