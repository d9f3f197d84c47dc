#include "scene/piece_position.h"

#include <charconv>
#include <cstdint>
#include <cstdio>

#include "scene/errors.h"

namespace eclair {

void setPiecePosition(ImageMetadata& metadata, const PiecePosition& p) {
    metadata.set(kPieceFullSizeKey, std::to_string(p.fullWidth) + "," + std::to_string(p.fullHeight));
    metadata.set(kPieceWindowKey, formatWindow(p.window));
}

PiecePosition piecePositionOf(const ImageMetadata& metadata, const std::string& file) {
    auto value = [&](const char* key) {
        std::optional<std::string> v = metadata.get(key);
        if (!v) throw SceneError(file + ": metadata has no " + key + " (not a piece written by --crop or --tile K/N)");
        return *v;
    };
    const std::string size = value(kPieceFullSizeKey);
    PiecePosition p;
    const std::size_t comma = size.find(',');
    const char* end = size.data() + size.size();
    const auto w = std::from_chars(size.data(), size.data() + std::min(comma, size.size()), p.fullWidth);
    const auto h = comma == std::string::npos ? std::from_chars_result{size.data(), std::errc::invalid_argument}
                                              : std::from_chars(size.data() + comma + 1, end, p.fullHeight);
    if (w.ec != std::errc() || h.ec != std::errc() || h.ptr != end || p.fullWidth < 1 || p.fullHeight < 1) {
        throw SceneError(file + ": metadata " + kPieceFullSizeKey + ": expected W,H (got '" + size + "')");
    }
    p.window = parseCropWindow(value(kPieceWindowKey), p.fullWidth, p.fullHeight, file + ": metadata " + kPieceWindowKey);
    return p;
}

std::string fnv1aHex(const std::string& bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : bytes) {
        h ^= std::uint8_t(c);
        h *= 1099511628211ull;
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

}  // namespace eclair
