// antialiasing.h — the antialiasing settings' names, limits and levels, shared by the scene
// loader, the command line and both backends.
#pragma once

#include <optional>
#include <string>

#include "scene.h"

namespace eclair {

inline constexpr int kMaxUniformSpp = 4096;
inline constexpr int kMaxAdaptiveSpp = 1024;

std::optional<AaMode> aaModeNamed(const std::string& name);  // "none", "uniform", "adaptive"
const char* aaModeName(AaMode mode);

// "" when valid, else what is wrong, naming the setting ("max_spp must be ...").
std::string antialiasingProblem(const Antialiasing& aa);

// Adaptive levels: the base pass is level 0 with baseSpp samples; level k (1 <= k <= levels)
// brings a pixel to baseSpp * 4^k samples.
int adaptiveLevels(const Antialiasing& aa);
int adaptiveTarget(const Antialiasing& aa, int level);

}  // namespace eclair
