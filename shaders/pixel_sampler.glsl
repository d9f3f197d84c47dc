// pixel_sampler.glsl — the shader's copy of host/scene/pixel_sampler.cpp: Owen-scrambled,
// index-shuffled Sobol' (0,2) sample offsets in a pixel (Burley 2020), from (pixel, index, seed)
// only. Offsets are multiples of 2^-24, exact in float; a test pins this to the host's copy.
#ifndef ECLAIR_PIXEL_SAMPLER_GLSL
#define ECLAIR_PIXEL_SAMPLER_GLSL

#include "instruments.glsl"

uint laineKarras(uint x, uint seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

uint owenScramble(uint x, uint seed) { return bitfieldReverse(laineKarras(bitfieldReverse(x), seed)); }

uint sobolSecond(uint index) {
    uint result = 0u, v = 0x80000000u;
    for (; index != 0u; index >>= 1u, v ^= v >> 1u) {
        countLoopIteration();
        if ((index & 1u) != 0u) result ^= v;
    }
    return result;
}

uint pixelHash(uvec2 pixel, uint seed, uint dimension) {
    uint h = pixel.x * 0x8da6b343u ^ pixel.y * 0xd8163841u ^ seed * 0xcb1ab31fu ^ dimension * 0x165667b1u;
    h ^= h >> 16u;
    h *= 0x85ebca6bu;
    h ^= h >> 13u;
    h *= 0xc2b2ae35u;
    h ^= h >> 16u;
    return h;
}

// Offset in [0, 1)^2 from the pixel's top-left corner (x right, y down).
vec2 sampleOffset(uvec2 pixel, uint index, uint seed) {
    uint shuffled = owenScramble(index, pixelHash(pixel, seed, 0u));
    uvec2 bits = uvec2(owenScramble(bitfieldReverse(shuffled), pixelHash(pixel, seed, 1u)),
                       owenScramble(sobolSecond(shuffled), pixelHash(pixel, seed, 2u)));
    return vec2(bits >> 8u) * (1.0f / 16777216.0f);
}

#endif
