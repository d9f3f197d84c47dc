#include "scene/antialiasing.h"

#include <algorithm>

namespace eclair {

std::optional<AaMode> aaModeNamed(const std::string& name) {
    if (name == "none") return AaMode::None;
    if (name == "uniform") return AaMode::Uniform;
    if (name == "adaptive") return AaMode::Adaptive;
    return std::nullopt;
}

const char* aaModeName(AaMode mode) {
    switch (mode) {
    case AaMode::None: return "none";
    case AaMode::Uniform: return "uniform";
    case AaMode::Adaptive: return "adaptive";
    }
    return "?";
}

std::string antialiasingProblem(const Antialiasing& aa) {
    if (aa.spp < 1 || aa.spp > kMaxUniformSpp) return "spp must be in [1, " + std::to_string(kMaxUniformSpp) + "]";
    if (aa.baseSpp != 1 && aa.baseSpp != 2 && aa.baseSpp != 4) return "base_spp must be 1, 2 or 4";
    if (aa.maxSpp <= aa.baseSpp || aa.maxSpp > kMaxAdaptiveSpp) {
        return "max_spp must be above base_spp and at most " + std::to_string(kMaxAdaptiveSpp);
    }
    if ((aa.maxSpp & (aa.maxSpp - 1)) != 0) return "max_spp must be a power of 2 (e.g. 16, 32, 64)";
    if (!(aa.threshold > 0.0 && aa.threshold <= 1.0)) return "threshold must be in (0, 1]";
    if (aa.sweepUps < 0 || aa.sweepUps > kMaxSweepUps) return "sweep_ups must be in [0, " + std::to_string(kMaxSweepUps) + "]";
    return "";
}

int adaptiveLevels(const Antialiasing& aa) {
    int levels = aa.sweepUps;
    for (int n = aa.baseSpp; n < aa.maxSpp; n *= 4) ++levels;
    return levels;
}

int adaptiveTarget(const Antialiasing& aa, int level) {
    int n = aa.baseSpp;
    for (int k = 0; k < level && n < aa.maxSpp; ++k) n *= 4;
    return std::min(n, aa.maxSpp);
}

int adaptiveDenseSpp(const Antialiasing& aa) { return aa.denseBlocks ? std::min(gpu::kDenseSpp, aa.maxSpp) : 0; }

}  // namespace eclair
