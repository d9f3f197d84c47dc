#include "io/image_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>

#include "io/exr_file.h"
#include "io/hdr_file.h"
#include "io/image_io.h"
#include "io/png_file.h"
#include "io/text_file.h"
#include "scene/display_transfer.h"
#include "scene/errors.h"

namespace eclair {
namespace {

std::vector<std::uint8_t> fileBytes(const std::string& path) {
    const std::string text = readTextFile(path, "image");
    return std::vector<std::uint8_t>(text.begin(), text.end());
}

StoredImage readPng(const std::string& path) { return decodePng(fileBytes(path), path); }

StoredImage readExr(const std::string& path) { return decodeExr(fileBytes(path), path); }

StoredImage readHdr(const std::string& path) { return decodeHdr(fileBytes(path), path); }

StoredImage readPfmFile(const std::string& path) {
    return {.file = {.beauty = readPfm(path)}, .encoding = PixelEncoding::Linear, .bitsPerChannel = 32, .format = "PFM"};
}

const std::map<std::string, std::function<StoredImage(const std::string&)>>& readers() {
    static const std::map<std::string, std::function<StoredImage(const std::string&)>> table{
        {".exr", readExr},
        {".hdr", readHdr},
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

StoredImage readStoredImage(const std::string& path) {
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

ImageFile readImageFile(const std::string& path) {
    StoredImage stored = readStoredImage(path);
    if (stored.encoding == PixelEncoding::Display) {
        for (glm::vec3& p : stored.file.beauty.pixels) {
            for (int c = 0; c < 3; ++c) p[c] = decodeTransfer(p[c], Transfer::Srgb);
        }
    }
    return std::move(stored.file);
}

}  // namespace eclair
