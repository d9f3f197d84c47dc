// render_limits.h — limits every part of Eclair shares: the scene loaders and the command line
// check them, the CPU reference honours them, the shaders' records are sized by them. Read by
// g++ (namespace gpu, as int so that host code compares without casts) and glslangValidator.
#ifndef ECLAIR_RENDER_LIMITS_H
#define ECLAIR_RENDER_LIMITS_H

#ifdef __cplusplus
namespace gpu {
#define ECLAIR_LIMIT inline constexpr int
#else
#define ECLAIR_LIMIT const int
#endif

// Largest image width or height. Adaptive work lists pack a pixel as y << 16 | x (16 bits each);
// 2^14 keeps a whole image's adaptive buffers addressable in 32 bits.
ECLAIR_LIMIT kMaxImageSide = 16384;

// Most adaptive refinement levels (AdaptiveControl::levelPixels): base_spp 1 to max_spp 1024 is
// 5 levels, plus at most 2 sweep-ups (antialiasing.h).
ECLAIR_LIMIT kMaxAdaptiveLevels = 8;

// Dense blocks (adaptive antialiasing, both backends): after the base pass, the pixels listed
// for refinement are counted in each kDenseBlock x kDenseBlock block of the image grid (one
// detection workgroup). A block with at least kDenseBlockListed of them is dense: all its pixels
// are listed and refined as any listed pixel (to level 1's target, on while uncertain) but to
// min(kDenseSpp, max_spp) samples at most, which costs less than refining most of them to max_spp.
ECLAIR_LIMIT kDenseBlock = 8;
ECLAIR_LIMIT kDenseBlockListed = 32;
ECLAIR_LIMIT kDenseSpp = 16;

// Stepped refinement (adaptive antialiasing, both backends): a pixel listed again by propagation
// after a level of its own (a neighbour that holds a feature disagrees with it) whose samples
// agree — one ray tree, the standard error of their sRGB mean at most threshold / kStepDivisor
// in every channel — is refined to twice its samples in that level, not to the level's target.
// Samples that find the feature make it uncertain, and it goes on in the next level as any
// uncertain pixel; a pixel beside a feature that it does not hold stops at twice its samples.
ECLAIR_LIMIT kStepDivisor = 16;

// Thin features (adaptive antialiasing, both backends; host/scene/thin_features.h): a pixel that
// may show a primitive narrower than the base samples' spacing is listed after the base pass as
// if its samples disagreed, and listed again after each level until it has kThinFeatureSpp
// samples (uniform 16's chance of finding such a feature), stepped when its samples agree.
ECLAIR_LIMIT kThinFeatureSpp = 16;

#undef ECLAIR_LIMIT
#ifdef __cplusplus
}  // namespace gpu
#endif

#endif  // ECLAIR_RENDER_LIMITS_H
