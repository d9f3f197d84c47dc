#include "scene/image_compare.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace eclair {

bool ImageComparison::passes(const ImageTolerance& t) const {
    return nonFinite == 0 && fractionOver1() <= t.maxFractionOver1 &&
           fractionOver32() <= t.maxFractionOver32;
}

std::string ImageComparison::summary() const {
    std::ostringstream out;
    out << pixels << " px: " << outsideTolerance << " outside atol+rtol, " << over1
        << " > 1/255 (" << 100.0 * fractionOver1() << " %), " << over32 << " > 32/255 ("
        << 100.0 * fractionOver32() << " %), " << nonFinite << " NaN/Inf, max |diff| "
        << maxAbsDiff << ", RMSE " << rmse;
    return out.str();
}

ImageComparison compareImages(const Image& tested, const Image& reference, const DifferenceLevels& levels) {
    if (tested.width != reference.width || tested.height != reference.height) {
        throw std::invalid_argument("compareImages: images differ in size");
    }
    const ImageTolerance t;
    ImageComparison c;
    c.pixels = static_cast<long>(tested.pixels.size());
    double sumSquares = 0.0;
    for (std::size_t i = 0; i < tested.pixels.size(); ++i) {
        const glm::vec3 g = tested.pixels[i];
        const glm::vec3 r = reference.pixels[i];
        bool finite = true, outside = false;
        double worst = 0.0;
        for (int k = 0; k < 3; ++k) {
            if (!std::isfinite(g[k])) {
                finite = false;
                continue;
            }
            double diff = std::abs(double(g[k]) - double(r[k]));
            worst = std::max(worst, diff);
            sumSquares += diff * diff;
            if (diff > t.atol + t.rtol * std::abs(double(r[k]))) outside = true;
        }
        if (!finite) {
            ++c.nonFinite;
            continue;
        }
        c.outsideTolerance += outside;
        c.over1 += worst > levels.small;
        c.over32 += worst > levels.large;
        c.maxAbsDiff = std::max(c.maxAbsDiff, worst);
    }
    c.rmse = c.pixels ? std::sqrt(sumSquares / (3.0 * double(c.pixels))) : 0.0;
    return c;
}

}  // namespace eclair
