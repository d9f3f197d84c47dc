// png_file.h — PNG through libpng: 8 or 16 bits per channel, RGB (or grey for one-channel
// layers), the sRGB chunk for sRGB files and gAMA 1.0 with sRGB's cHRM primaries for linear ones,
// metadata as tEXt chunks (iTXt where a value is not ASCII).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/stored_image.h"
#include "scene/display_transfer.h"
#include "scene/image_file.h"

namespace eclair {

// Values are clamped to [0, 1], encoded with `transfer` and rounded to `bits` (8 or 16); NaN is 0.
// `channels` is 3 (RGB from `image`) or 1 (grey from its red channel). Throws SceneError naming
// `path` for a metadata key that cannot be a PNG keyword or a value holding a NUL.
std::vector<std::uint8_t> encodePng(const Image& image, int channels, const ImageMetadata& metadata, int bits,
                                    Transfer transfer, const std::string& path);

// Any PNG (palette, grey, alpha dropped, interlaced); beauty holds code / (2^bits - 1). Text
// chunks become metadata in file order. Throws SceneError naming `sourceName` if it does not decode.
StoredImage decodePng(const std::vector<std::uint8_t>& bytes, const std::string& sourceName);

}  // namespace eclair
