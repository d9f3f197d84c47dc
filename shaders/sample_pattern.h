// sample_pattern.h — where in a pixel each antialiasing sample goes, the one definition that the
// shader (whitted.comp) and the host (host/scene/pixel_sampler.h: the CPU reference) both read:
// Owen-scrambled, index-shuffled Sobol' (0,2) points (Burley, "Practical Hash-based Owen
// Scrambling", JCGT 2020), derived from (pixel, sample index, seed) alone, so an image cannot
// depend on dispatch order or tiling. Any aligned run of 4^k indices is stratified on a
// 2^k x 2^k grid. Offsets are 24-bit fractions (multiples of 2^-24), exact in float and double.
// Read by g++ and glslangValidator alike, like gpu_types.h.
#ifndef ECLAIR_SAMPLE_PATTERN_H
#define ECLAIR_SAMPLE_PATTERN_H

#include "shared_format.h"

ECLAIR_FORMAT_BEGIN

#ifdef __cplusplus
// GLSL's built-in, for the host.
ECLAIR_FUNCTION uint bitfieldReverse(uint x) {
    x = ((x >> 1u) & 0x55555555u) | ((x & 0x55555555u) << 1u);
    x = ((x >> 2u) & 0x33333333u) | ((x & 0x33333333u) << 2u);
    x = ((x >> 4u) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4u);
    x = ((x >> 8u) & 0x00FF00FFu) | ((x & 0x00FF00FFu) << 8u);
    return (x >> 16u) | (x << 16u);
}
#endif

// Laine and Karras' hash, in which each output bit depends only on the input bits at or below it.
ECLAIR_FUNCTION uint laineKarras(uint x, uint seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

// Owen's nested uniform scramble of a 32-bit fraction (bit 31 its most significant digit).
ECLAIR_FUNCTION uint owenScramble(uint x, uint seed) { return bitfieldReverse(laineKarras(bitfieldReverse(x), seed)); }

// Sobol' dimension 1 with its digits reversed (bit 0 the most significant), without a loop. Its
// direction numbers are v_0 = 2^31, v_k = v_(k-1) ^ (v_(k-1) >> 1): v_k holds digit j (bit
// 31 - j) exactly where j's bits are a subset of k's (Lucas: C(k, j) is odd). So reversed digit j
// of the point is the parity of the index's set bits k whose bits include j's, a sum over
// supersets that five shifted XORs compute, one per bit of the 5-bit digit numbers.
ECLAIR_FUNCTION uint sobolSecondReversed(uint index) {
    uint x = index;
    x ^= (x >> 1u) & 0x55555555u;
    x ^= (x >> 2u) & 0x33333333u;
    x ^= (x >> 4u) & 0x0F0F0F0Fu;
    x ^= (x >> 8u) & 0x00FF00FFu;
    x ^= (x >> 16u) & 0x0000FFFFu;
    return x;
}

// A well-mixed 32-bit hash of the pixel, the seed and the dimension (a murmur3-style finaliser).
ECLAIR_FUNCTION uint pixelHash(uint x, uint y, uint seed, uint dimension) {
    uint h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu ^ dimension * 0x165667b1u;
    h ^= h >> 16u;
    h *= 0x85ebca6bu;
    h ^= h >> 13u;
    h *= 0xc2b2ae35u;
    h ^= h >> 16u;
    return h;
}

// Sample `index` of pixel (x, y) shuffled by an Owen scramble: which Sobol' point it takes.
ECLAIR_FUNCTION uint shuffledSampleIndex(uint x, uint y, uint index, uint seed) {
    return owenScramble(index, pixelHash(x, y, seed, 0u));
}

// The offset of the sample that takes Sobol' point `shuffled` in pixel (x, y), from the pixel's
// top-left corner along `axis` (0: x, right; 1: y, down), in units of 2^-24 of a pixel: the
// point (dimension 0, the radical inverse, along x; dimension 1 along y) Owen-scrambled. Each
// scramble reverses the digits around its hash, so the points' reversed digits are hashed as they are.
ECLAIR_FUNCTION uint sampleOffsetBits(uint x, uint y, uint shuffled, uint seed, uint axis) {
    const uint reversed = axis == 0u ? shuffled : sobolSecondReversed(shuffled);
    return bitfieldReverse(laineKarras(reversed, pixelHash(x, y, seed, 1u + axis))) >> 8u;
}

ECLAIR_CONST float kSampleOffsetUnit = 1.0f / 16777216.0f;  // 2^-24

ECLAIR_FORMAT_END

#endif
