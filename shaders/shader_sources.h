// shader_sources.h — SPIR-V of the compute shaders, compiled at build time (no run-time paths).
#pragma once

#include <cstdint>
#include <span>

namespace eclair {

// The Whitted ray-tree kernel (whitted.comp).
std::span<const std::uint32_t> whittedShaderSpirv();

}  // namespace eclair
