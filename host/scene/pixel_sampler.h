// pixel_sampler.h — where in a pixel each antialiasing sample goes, for the host (the CPU
// reference and the tests): Owen-scrambled, index-shuffled Sobol' (0,2) points, from (pixel,
// sample index, seed) alone. One definition serves both backends: shaders/sample_pattern.h, which
// the shader reads too, so the two sample the same positions. Every offset is a multiple of
// 2^-24, exact in float and double.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

namespace eclair {

// Offset in [0, 1)^2 from the pixel's top-left corner (x right, y down).
glm::dvec2 sampleOffset(std::uint32_t x, std::uint32_t y, std::uint32_t index, std::uint32_t seed);

}  // namespace eclair
