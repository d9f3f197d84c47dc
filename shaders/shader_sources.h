// shader_sources.h — SPIR-V of the compute shaders, compiled at build time (no run-time paths).
#pragma once

#include <cstdint>
#include <span>

namespace eclair {

// The Whitted ray-tree kernel (whitted.comp): every pass that traces rays.
std::span<const std::uint32_t> whittedShaderSpirv();
// The same kernel built with ECLAIR_RECORD_CHUNKS: records in chunks reached through device
// addresses (scene_buffers.glsl), for scenes whose records exceed one binding.
std::span<const std::uint32_t> whittedChunkedShaderSpirv();
// Adaptive antialiasing: which pixels to refine (adaptive_detect.comp), and the indirect
// dispatch over the list built (adaptive_args.comp).
std::span<const std::uint32_t> adaptiveDetectShaderSpirv();
std::span<const std::uint32_t> adaptiveArgsShaderSpirv();
// The split image pass (kPassCameraHits, kPassShadeHits): the indirect dispatch over the camera
// hits listed (camera_hit_args.comp).
std::span<const std::uint32_t> cameraHitArgsShaderSpirv();

}  // namespace eclair
