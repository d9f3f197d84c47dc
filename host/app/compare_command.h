// compare_command.h — `eclair compare A B`: how far image A is from B (RMSE, PSNR, largest
// difference, pixels off by more than 1/255 and 32/255), an optional heat map of the difference,
// and exit status 1 above --max-rmse, for scripts and CI.
#pragma once

#include <cstdio>

#include "app/cli_options.h"
#include "io/image_reader.h"
#include "scene/image_compare.h"

namespace eclair {

struct ImageDifference {
    ImageComparison comparison;
    double psnr = 0.0;  // dB for a peak of 1; +infinity for equal images
    std::string domain; // what was compared: "as stored (sRGB codes)", ...
};

// A against B in one domain: as stored when both are encoded alike; a linear image against a
// display-encoded one is first clamped to [0, 1] and sRGB-encoded, as the PNG writer does, but
// not quantised. Between two PNG images of the same depth the 1/255 and 32/255 counts count
// differences of more than 1 and 32 steps of 1/255, so that the float rounding of k/255 cannot
// decide them. Throws SceneError when the sizes differ.
// With `asStored`, the stored values are compared whatever the encodings.
ImageDifference differenceOf(const StoredImage& a, const StoredImage& b, const std::string& aName, const std::string& bName,
                             bool asStored = false);

// The heat map: each pixel's largest channel difference over the largest of the image, from
// black through red and yellow to white (linear values; written by writeImage).
Image differenceHeatMap(const StoredImage& a, const StoredImage& b, double largest, bool asStored = false);

// Returns the exit status: 0, or 1 when the RMSE is above --max-rmse (or not a number).
int runCompare(const CompareOptions& options);

}  // namespace eclair
