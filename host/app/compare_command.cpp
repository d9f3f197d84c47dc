#include "app/compare_command.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/image_io.h"
#include "scene/errors.h"
#include "scene/srgb.h"

namespace eclair {
namespace {

// The image in the display domain: clamped to [0, 1] and sRGB-encoded, unquantised.
Image displayEncoded(const StoredImage& file) {
    if (file.encoding == PixelEncoding::Display) return file.file.beauty;
    Image out = file.file.beauty;
    for (glm::vec3& p : out.pixels) {
        for (int c = 0; c < 3; ++c) p[c] = std::isfinite(p[c]) ? linearToSrgb(std::clamp(p[c], 0.0f, 1.0f)) : p[c];
    }
    return out;
}

std::string describeFile(const StoredImage& f) {
    const bool integer = f.format == "PNG";
    const std::string encoding = f.encoding == PixelEncoding::Display ? "sRGB" : integer ? "linear" : "linear float";
    return f.format + " " + std::to_string(f.bitsPerChannel) + "-bit " + encoding;
}

// The count levels for integer images of `bits` per channel: halfway between the steps.
DifferenceLevels levelsBetweenSteps(int bits) {
    const double maximum = std::ldexp(1.0, bits) - 1.0;
    const double per255 = std::floor(maximum / 255.0);  // steps in 1/255: 1 (8-bit), 257 (16-bit)
    return {.small = (per255 + 0.5) / maximum, .large = (32.0 * per255 + 0.5) / maximum};
}

}  // namespace

ImageDifference differenceOf(const StoredImage& a, const StoredImage& b, const std::string& aName, const std::string& bName,
                             bool asStored) {
    if (a.file.beauty.width != b.file.beauty.width || a.file.beauty.height != b.file.beauty.height) {
        throw SceneError(aName + " is " + std::to_string(a.file.beauty.width) + "x" + std::to_string(a.file.beauty.height) + " but " +
                         bName + " is " + std::to_string(b.file.beauty.width) + "x" + std::to_string(b.file.beauty.height) +
                         ": images must have the same size");
    }
    ImageDifference d;
    const bool alike = a.encoding == b.encoding || asStored;
    const bool steps = alike && a.format == "PNG" && b.format == "PNG" && a.bitsPerChannel == b.bitsPerChannel;
    const DifferenceLevels levels = steps ? levelsBetweenSteps(a.bitsPerChannel) : DifferenceLevels{};
    if (alike) {
        d.comparison = compareImages(a.file.beauty, b.file.beauty, levels);
        d.domain = a.encoding != b.encoding                   ? "as stored (--as-stored: the transfers differ)"
                   : a.encoding == PixelEncoding::Display ? "as stored (sRGB-encoded values)"
                                                          : "as stored (linear values)";
    } else {
        d.comparison = compareImages(displayEncoded(a), displayEncoded(b), levels);
        d.domain = "sRGB-encoded (the linear image clamped and encoded, not quantised)";
    }
    const double rmse = d.comparison.rmse;
    d.psnr = rmse > 0.0 ? 20.0 * std::log10(1.0 / rmse) : std::numeric_limits<double>::infinity();
    if (std::isnan(rmse)) d.psnr = rmse;
    return d;
}

Image differenceHeatMap(const StoredImage& a, const StoredImage& b, double largest, bool asStored) {
    const bool alike = a.encoding == b.encoding || asStored;
    const Image first = alike ? a.file.beauty : displayEncoded(a);
    const Image second = alike ? b.file.beauty : displayEncoded(b);
    Image map(first.width, first.height);
    for (std::size_t i = 0; i < map.pixels.size(); ++i) {
        const glm::vec3 difference = glm::abs(first.pixels[i] - second.pixels[i]);
        const float worst = std::max({difference.x, difference.y, difference.z});
        // Not a number: drawn as the largest difference.
        const double t = !std::isfinite(worst) ? 1.0 : largest > 0.0 ? std::min(1.0, double(worst) / largest) : 0.0;
        map.pixels[i] = glm::vec3(float(std::min(1.0, 3.0 * t)), float(std::clamp(3.0 * t - 1.0, 0.0, 1.0)),
                                  float(std::clamp(3.0 * t - 2.0, 0.0, 1.0)));
    }
    return map;
}

int runCompare(const CompareOptions& o) {
    if (!o.diffPath.empty()) imageFormatFor(o.diffPath);  // refuse an unknown extension before reading
    const StoredImage a = readStoredImage(o.testedPath);
    const StoredImage b = readStoredImage(o.referencePath);
    const ImageDifference d = differenceOf(a, b, o.testedPath, o.referencePath, o.asStored);
    const ImageComparison& c = d.comparison;
    std::printf("eclair: compare %s with %s\n", o.testedPath.c_str(), o.referencePath.c_str());
    std::printf("  images      %dx%d, %s vs %s, compared %s\n", a.file.beauty.width, a.file.beauty.height, describeFile(a).c_str(),
                describeFile(b).c_str(), d.domain.c_str());
    std::printf("  rmse        %.6g\n", c.rmse);
    std::printf("  psnr        %.6g dB (peak 1)\n", d.psnr);
    std::printf("  max error   %.6g (%.4g/255)\n", c.maxAbsDiff, c.maxAbsDiff * 255.0);
    std::printf("  > 1/255     %.4f %% of pixels (%ld of %ld)\n", 100.0 * c.fractionOver1(), c.over1, c.pixels);
    std::printf("  > 32/255    %.4f %% of pixels (%ld of %ld)\n", 100.0 * c.fractionOver32(), c.over32, c.pixels);
    if (c.nonFinite) std::printf("  non-finite  %ld pixels of %s hold NaN or Inf\n", c.nonFinite, o.testedPath.c_str());
    if (!o.diffPath.empty()) {
        writeImage(o.diffPath, differenceHeatMap(a, b, c.maxAbsDiff, o.asStored));
        std::printf("  heat map    %s (black: equal, white: %.6g)\n", o.diffPath.c_str(), c.maxAbsDiff);
    }
    if (!o.maxRmse) return 0;
    const bool within = c.rmse <= *o.maxRmse;  // false for NaN
    std::printf("  verdict     RMSE %.6g %s --max-rmse %.6g\n", c.rmse, within ? "<=" : "is above", *o.maxRmse);
    return within ? 0 : 1;
}

}  // namespace eclair
