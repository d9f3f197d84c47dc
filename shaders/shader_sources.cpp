// shader_sources.cpp — the one translation unit that holds the embedded SPIR-V words.
#include "shader_sources.h"

#include "shaders/adaptive_args_spv.h"
#include "shaders/adaptive_detect_spv.h"
#include "shaders/camera_hit_args_spv.h"
#include "shaders/whitted_chunked_spv.h"
#include "shaders/whitted_spv.h"

namespace eclair {

std::span<const std::uint32_t> whittedShaderSpirv() {
    return {whitted_spv, sizeof(whitted_spv) / sizeof(whitted_spv[0])};
}

std::span<const std::uint32_t> whittedChunkedShaderSpirv() {
    return {whitted_chunked_spv, sizeof(whitted_chunked_spv) / sizeof(whitted_chunked_spv[0])};
}

std::span<const std::uint32_t> adaptiveDetectShaderSpirv() {
    return {adaptive_detect_spv, sizeof(adaptive_detect_spv) / sizeof(adaptive_detect_spv[0])};
}

std::span<const std::uint32_t> adaptiveArgsShaderSpirv() {
    return {adaptive_args_spv, sizeof(adaptive_args_spv) / sizeof(adaptive_args_spv[0])};
}

std::span<const std::uint32_t> cameraHitArgsShaderSpirv() {
    return {camera_hit_args_spv, sizeof(camera_hit_args_spv) / sizeof(camera_hit_args_spv[0])};
}

}  // namespace eclair
