// image_encoding.h — how writeImageFile turns linear radiance into a file's values: the exposure
// (all formats), the transfer and bit depth of PNG, and EXR's half or float pixels.
#pragma once

#include "scene/display_transfer.h"

namespace eclair {

enum class ExrPixels { Half, Float };

struct ImageEncoding {
    int pngBits = 8;                     // 8 or 16
    ExrPixels exrPixels = ExrPixels::Half;
    double exposure = 0.0;               // EV: the beauty image is multiplied by 2^exposure
    Transfer transfer = Transfer::Srgb;  // PNG only: float formats store linear values
};

}  // namespace eclair
