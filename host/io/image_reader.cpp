#include "io/image_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>

#include <stb_image.h>  // Debian's libstb holds the implementation

#include "io/image_io.h"
#include "io/text_file.h"
#include "scene/errors.h"

namespace eclair {
namespace {

ImageFile readPng(const std::string& path) {
    const std::string text = readTextFile(path, "image");
    if (text.size() > std::size_t(INT32_MAX)) throw SceneError(path + ": PNG file too large");
    const auto* bytes = reinterpret_cast<const stbi_uc*>(text.data());
    const int length = int(text.size());
    const bool sixteen = stbi_is_16_bit_from_memory(bytes, length) != 0;
    int width = 0, height = 0, channels = 0;
    ImageFile file{.encoding = PixelEncoding::Display, .bitsPerChannel = sixteen ? 16 : 8, .format = "PNG"};
    auto store = [&](const auto* codes, float maximum) {
        file.image = Image(width, height);
        for (std::size_t i = 0; i < file.image.pixels.size(); ++i) {
            for (int c = 0; c < 3; ++c) file.image.pixels[i][c] = float(codes[3 * i + std::size_t(c)]) / maximum;
        }
    };
    if (sixteen) {
        std::unique_ptr<stbi_us, void (*)(void*)> codes(
            stbi_load_16_from_memory(bytes, length, &width, &height, &channels, 3), stbi_image_free);
        if (!codes) throw SceneError(path + ": not a readable PNG file (" + stbi_failure_reason() + ")");
        store(codes.get(), 65535.0f);
    } else {
        std::unique_ptr<stbi_uc, void (*)(void*)> codes(
            stbi_load_from_memory(bytes, length, &width, &height, &channels, 3), stbi_image_free);
        if (!codes) throw SceneError(path + ": not a readable PNG file (" + stbi_failure_reason() + ")");
        store(codes.get(), 255.0f);
    }
    return file;
}

ImageFile readPfmFile(const std::string& path) {
    return {.image = readPfm(path), .encoding = PixelEncoding::Linear, .bitsPerChannel = 32, .format = "PFM"};
}

const std::map<std::string, std::function<ImageFile(const std::string&)>>& readers() {
    static const std::map<std::string, std::function<ImageFile(const std::string&)>> table{
        {".pfm", readPfmFile},
        {".png", readPng},
    };
    return table;
}

}  // namespace

std::vector<std::string> readableImageExtensions() {
    std::vector<std::string> out;
    for (const auto& entry : readers()) out.push_back(entry.first);
    return out;
}

ImageFile readImageFile(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const auto reader = readers().find(ext);
    if (reader == readers().end()) {
        std::string known;
        for (const std::string& e : readableImageExtensions()) known += (known.empty() ? "" : " or ") + e;
        throw SceneError(path + ": cannot read images of type \"" + ext + "\" (expected " + known + ")");
    }
    return reader->second(path);
}

}  // namespace eclair
