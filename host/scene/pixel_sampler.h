// pixel_sampler.h — where in a pixel each antialiasing sample goes: Owen-scrambled, index-shuffled
// Sobol' (0,2) points (Burley, "Practical Hash-based Owen Scrambling", JCGT 2020), derived from
// (pixel, sample index, seed) alone, so an image cannot depend on dispatch order or tiling. Any
// aligned run of 4^k indices is stratified on a 2^k x 2^k grid, so adaptive levels 4 -> 16 -> 64
// lose nothing. The shader has its own copy (shaders/pixel_sampler.glsl); every offset is a
// multiple of 2^-24, exact in float and double, and a test pins the two together.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

namespace eclair {

// Offset in [0, 1)^2 from the pixel's top-left corner (x right, y down).
glm::dvec2 sampleOffset(std::uint32_t x, std::uint32_t y, std::uint32_t index, std::uint32_t seed);

}  // namespace eclair
