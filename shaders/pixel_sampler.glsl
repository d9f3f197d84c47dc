// pixel_sampler.glsl — sample offsets in a pixel for the shader, from the format both backends
// read (sample_pattern.h).
#ifndef ECLAIR_PIXEL_SAMPLER_GLSL
#define ECLAIR_PIXEL_SAMPLER_GLSL

#include "sample_pattern.h"

// Offset in [0, 1)^2 from the pixel's top-left corner (x right, y down).
vec2 sampleOffset(uvec2 pixel, uint index, uint seed) {
    const uint shuffled = shuffledSampleIndex(pixel.x, pixel.y, index, seed);
    return vec2(sampleOffsetBits(pixel.x, pixel.y, shuffled, seed, 0u),
                sampleOffsetBits(pixel.x, pixel.y, shuffled, seed, 1u)) * kSampleOffsetUnit;
}

#endif
