#include "scene/pixel_sampler.h"

namespace eclair {
namespace {

std::uint32_t reverseBits(std::uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4);
    x = ((x >> 8) & 0x00FF00FFu) | ((x & 0x00FF00FFu) << 8);
    return (x >> 16) | (x << 16);
}

// Laine and Karras' hash, in which each output bit depends only on the input bits at or below it.
std::uint32_t laineKarras(std::uint32_t x, std::uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

// Owen's nested uniform scramble of a 32-bit fraction.
std::uint32_t scramble(std::uint32_t x, std::uint32_t seed) { return reverseBits(laineKarras(reverseBits(x), seed)); }

// Sobol' dimension 1: direction numbers v0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1).
std::uint32_t sobolSecond(std::uint32_t index) {
    std::uint32_t result = 0, v = 0x80000000u;
    for (; index != 0; index >>= 1, v ^= v >> 1) {
        if (index & 1u) result ^= v;
    }
    return result;
}

// A well-mixed 32-bit hash of the pixel, the seed and the dimension (a murmur3-style finaliser).
std::uint32_t pixelHash(std::uint32_t x, std::uint32_t y, std::uint32_t seed, std::uint32_t dimension) {
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu ^ dimension * 0x165667b1u;
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

double toUnit(std::uint32_t bits) { return double(bits >> 8) * (1.0 / 16777216.0); }

}  // namespace

glm::dvec2 sampleOffset(std::uint32_t x, std::uint32_t y, std::uint32_t index, std::uint32_t seed) {
    const std::uint32_t shuffled = scramble(index, pixelHash(x, y, seed, 0));
    return {toUnit(scramble(reverseBits(shuffled), pixelHash(x, y, seed, 1))),
            toUnit(scramble(sobolSecond(shuffled), pixelHash(x, y, seed, 2)))};
}

}  // namespace eclair
