// shader_sources.cpp — the one translation unit that holds the embedded SPIR-V words.
#include "shader_sources.h"

#include "shaders/whitted_spv.h"

namespace eclair {

std::span<const std::uint32_t> whittedShaderSpirv() {
    return {whitted_spv, sizeof(whitted_spv) / sizeof(whitted_spv[0])};
}

}  // namespace eclair
