// image_compare.h — GPU-vs-CPU image agreement on linear float buffers: |g - c| <= atol + rtol |c|
// per channel, plus counts of pixels off by more than 1/255 and 32/255, and of NaN/Inf pixels.
#pragma once

#include <string>

#include "scene/image.h"

namespace eclair {

struct ImageTolerance {
    double atol = 1.0 / 4096.0;
    double rtol = 1.0e-3;
    double maxFractionOver1 = 0.001;   // pixels with a channel off by > 1/255
    double maxFractionOver32 = 0.0002; // pixels with a channel off by > 32/255
};

struct ImageComparison {
    long pixels = 0;
    long outsideTolerance = 0;  // |g - c| > atol + rtol |c| in some channel
    long over1 = 0;             // > 1/255 (DifferenceLevels::small)
    long over32 = 0;            // > 32/255 (DifferenceLevels::large)
    long nonFinite = 0;         // NaN or Inf in the tested image
    double maxAbsDiff = 0.0;
    double rmse = 0.0;

    double fractionOver1() const { return pixels ? double(over1) / double(pixels) : 0.0; }
    double fractionOver32() const { return pixels ? double(over32) / double(pixels) : 0.0; }
    bool passes(const ImageTolerance& t) const;
    std::string summary() const;
};

// The channel differences ImageComparison::over1 and over32 count pixels above.
struct DifferenceLevels {
    double small = 1.0 / 255.0;
    double large = 32.0 / 255.0;
};

// Compares `tested` against `reference`; both must have the same size.
ImageComparison compareImages(const Image& tested, const Image& reference, const DifferenceLevels& levels = {});

}  // namespace eclair
