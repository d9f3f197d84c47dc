// stored_image.h — an image file's values as stored, with what they mean: what `eclair compare`
// compares, and what readImageFile turns into linear radiance.
#pragma once

#include <string>

#include "scene/image_file.h"

namespace eclair {

// How the stored values relate to radiance.
enum class PixelEncoding {
    Display,  // integer codes over their maximum, sRGB-encoded (PNG with an sRGB chunk or none)
    Linear,   // linear values: floats (PFM, EXR, HDR) or codes over their maximum (linear PNG)
};

struct StoredImage {
    ImageFile file;  // beauty: code / (2^bits - 1) for PNG, floats otherwise; layers; metadata
    PixelEncoding encoding = PixelEncoding::Linear;
    int bitsPerChannel = 32;
    std::string format;  // "PNG", "PFM", "EXR"
};

}  // namespace eclair
