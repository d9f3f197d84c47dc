// antialiasing.h — the antialiasing settings' names, limits and levels, shared by the scene
// loader, the command line and both backends.
#pragma once

#include <optional>
#include <string>

#include "render_limits.h"
#include "scene/scene.h"

namespace eclair {

inline constexpr int kMaxUniformSpp = 4096;
inline constexpr int kMaxAdaptiveSpp = 1024;

std::optional<AaMode> aaModeNamed(const std::string& name);  // "none", "uniform", "adaptive"
const char* aaModeName(AaMode mode);

// "" when valid, else what is wrong, naming the setting ("max_spp must be ...").
std::string antialiasingProblem(const Antialiasing& aa);

// Adaptive levels: the base pass is level 0 with baseSpp samples; level k (1 <= k <= levels)
// brings a pixel to min(baseSpp * 4^k, maxSpp) samples. The last sweepUps levels sweep up at
// maxSpp: they refine what propagation finds after the level that reached maxSpp (base 2, max
// 32, 2 sweep-ups: 8, 32, 32, 32). Every target is a power of 2, so each level's samples are a
// stratified Sobol' prefix. At most kMaxAdaptiveLevels levels (base 1, max 1024: 5 + 2).
inline constexpr int kMaxSweepUps = 2;
using gpu::kMaxAdaptiveLevels;  // shaders/render_limits.h
int adaptiveLevels(const Antialiasing& aa);
int adaptiveTarget(const Antialiasing& aa, int level);

// Dense blocks (render_limits.h): the most samples a pixel of a dense block gets,
// min(kDenseSpp, maxSpp); 0 when aa.denseBlocks is off. Always above baseSpp.
using gpu::kDenseBlock;
using gpu::kDenseBlockListed;
int adaptiveDenseSpp(const Antialiasing& aa);

}  // namespace eclair
