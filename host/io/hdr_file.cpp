#include "io/hdr_file.h"

#include <climits>
#include <cmath>
#include <memory>

#include <stb_image.h>  // Debian's libstb holds the implementations
#include <stb_image_write.h>

#include "scene/errors.h"

namespace eclair {
namespace {

constexpr std::uint64_t kMaxHdrPixels = std::uint64_t(1) << 28;

// stb_image reads past the end of a Radiance file as zeros: this walks the scanlines (stb's
// layout: new-style run-length lines, else flat RGBE from the first other line on) and says
// whether the bytes hold them all.
bool holdsEveryScanline(const std::vector<std::uint8_t>& bytes, int width, int height) {
    const std::string text(bytes.begin(), bytes.end());
    std::size_t at = text.find("\n\n");
    if (at == std::string::npos) return false;
    at = text.find('\n', at + 2);  // the resolution line
    if (at == std::string::npos) return false;
    ++at;
    const std::size_t w = std::size_t(width), end = bytes.size();
    for (int y = 0; y < height; ++y) {
        const bool runLength = width >= 8 && width < 32768 && end - at >= 4 && bytes[at] == 2 && bytes[at + 1] == 2 &&
                               ((std::size_t(bytes[at + 2]) << 8) | bytes[at + 3]) == w;
        if (!runLength) return (end - at) / 4 / w >= std::size_t(height - y);  // flat from here on
        at += 4;
        for (int component = 0; component < 4; ++component) {
            for (std::size_t x = 0; x < w;) {
                if (at >= end) return false;
                const std::size_t count = bytes[at++];
                const bool run = count > 128;
                const std::size_t n = run ? count - 128 : count;
                const std::size_t data = run ? 1 : n;
                if (n == 0 || x + n > w || end - at < data) return false;
                at += data;
                x += n;
            }
        }
    }
    return true;
}

}  // namespace

std::vector<std::uint8_t> encodeHdr(const Image& image, const std::string& path) {
    std::vector<float> values(image.pixels.size() * 3);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const float v = image.pixels[i][c];
            values[3 * i + std::size_t(c)] = std::isfinite(v) && v > 0.0f ? v : 0.0f;
        }
    }
    std::vector<std::uint8_t> bytes;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(context);
        auto* begin = static_cast<std::uint8_t*>(data);
        out->insert(out->end(), begin, begin + size);
    };
    if (stbi_write_hdr_to_func(append, &bytes, image.width, image.height, 3, values.data()) == 0) {
        throw SceneError(path + ": HDR encoding failed");
    }
    return bytes;
}

StoredImage decodeHdr(const std::vector<std::uint8_t>& bytes, const std::string& sourceName) {
    if (bytes.size() > std::size_t(INT_MAX)) throw SceneError(sourceName + ": HDR file too large");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = int(bytes.size());
    int width = 0, height = 0, channels = 0;
    if (!stbi_is_hdr_from_memory(data, length) || !stbi_info_from_memory(data, length, &width, &height, &channels)) {
        throw SceneError(sourceName + ": not a readable Radiance HDR file");
    }
    if (std::uint64_t(width) * std::uint64_t(height) > kMaxHdrPixels) {
        throw SceneError(sourceName + ": HDR image of " + std::to_string(width) + "x" + std::to_string(height) +
                         " pixels (expected at most 2^28 pixels)");
    }
    if (!holdsEveryScanline(bytes, width, height)) throw SceneError(sourceName + ": not a readable Radiance HDR file (truncated pixel data)");
    std::unique_ptr<float, void (*)(void*)> values(stbi_loadf_from_memory(data, length, &width, &height, &channels, 3),
                                                   stbi_image_free);
    if (!values) throw SceneError(sourceName + ": not a readable Radiance HDR file (" + stbi_failure_reason() + ")");
    StoredImage stored{.encoding = PixelEncoding::Linear, .bitsPerChannel = 32, .format = "HDR"};
    Image& image = stored.file.beauty;
    image = Image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) image.pixels[i][c] = values.get()[3 * i + std::size_t(c)];
    }
    return stored;
}

}  // namespace eclair
