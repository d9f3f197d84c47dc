# The shared layouts and formats (gpu_types.h, bvh_layout.h, path_signature.h, render_limits.h,
# sample_pattern.h), read by g++ and glslang alike.
add_library(eclair_gpu_layout INTERFACE)
target_include_directories(eclair_gpu_layout INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(eclair_gpu_layout INTERFACE glm::glm)

# The compute shaders, compiled to SPIR-V at build time and embedded in eclair_shaders.
add_library(eclair_shaders STATIC shader_sources.cpp)
eclair_compile_shader(TARGET eclair_shaders SOURCE whitted.comp NAME whitted_spv)
# Scenes whose records exceed one binding: the same kernel reading them through device addresses.
eclair_compile_shader(TARGET eclair_shaders SOURCE whitted.comp NAME whitted_chunked_spv DEFINES ECLAIR_RECORD_CHUNKS)
eclair_compile_shader(TARGET eclair_shaders SOURCE adaptive_detect.comp NAME adaptive_detect_spv)
eclair_compile_shader(TARGET eclair_shaders SOURCE adaptive_args.comp NAME adaptive_args_spv)
eclair_compile_shader(TARGET eclair_shaders SOURCE camera_hit_args.comp NAME camera_hit_args_spv)
target_include_directories(eclair_shaders PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(eclair_shaders PRIVATE eclair_warnings)
