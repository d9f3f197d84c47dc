#include "scene/pixel_sampler.h"

#include "sample_pattern.h"

namespace eclair {

glm::dvec2 sampleOffset(std::uint32_t x, std::uint32_t y, std::uint32_t index, std::uint32_t seed) {
    const std::uint32_t shuffled = gpu::shuffledSampleIndex(x, y, index, seed);
    return glm::dvec2(double(gpu::sampleOffsetBits(x, y, shuffled, seed, 0)),
                      double(gpu::sampleOffsetBits(x, y, shuffled, seed, 1))) * double(gpu::kSampleOffsetUnit);
}

}  // namespace eclair
