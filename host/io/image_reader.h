// image_reader.h — reading images back by extension, for `eclair compare`: .png (8 or 16 bit,
// grey or colour, alpha dropped) through stb_image and .pfm through the PFM decoder. Each
// format is one entry of a table, so that readers of other formats are added by extension.
#pragma once

#include <string>
#include <vector>

#include "scene/image.h"

namespace eclair {

// How the stored values relate to radiance.
enum class PixelEncoding {
    Display,  // integer codes over their maximum, sRGB-encoded (PNG)
    Linear,   // linear floats, unclamped (PFM)
};

struct ImageFile {
    Image image;            // the stored values: code / (2^bits - 1) for PNG, floats for PFM
    PixelEncoding encoding = PixelEncoding::Linear;
    int bitsPerChannel = 32;
    std::string format;     // "PNG", "PFM"
};

// Reads `path` by its extension (case-insensitive); throws SceneError naming the file for an
// unknown extension, a file that cannot be read or one that does not decode.
ImageFile readImageFile(const std::string& path);

// The extensions readImageFile knows: ".pfm", ".png".
std::vector<std::string> readableImageExtensions();

}  // namespace eclair
