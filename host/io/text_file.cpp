#include "io/text_file.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "scene/errors.h"

namespace eclair {

std::string readTextFile(const std::string& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw SceneError(path + ": cannot open " + what + ": " + std::strerror(errno));
    const std::streamoff size = in.tellg();
    if (size < 0) throw SceneError(path + ": cannot read " + what + ": not a regular file");
    std::string text(static_cast<std::size_t>(size), '\0');
    in.seekg(0);
    in.read(text.data(), size);  // one copy, straight into the string
    if (in.gcount() != size) throw SceneError(path + ": read error: " + std::strerror(errno));
    return text;
}

bool parseNumber(std::string_view token, double& value) {
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;
    auto [end, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && end == last;
}

std::string formatNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace eclair
