# The Vulkan backend: instance and device, checked calls, buffers, pipelines, command
# submission, packing the scene into the std430 records of shaders/gpu_types.h, the renderer.
add_library(eclair_vulkan STATIC
    compute_pipeline.cpp
    gpu_buffer.cpp
    gpu_commands.cpp
    gpu_renderer.cpp
    gpu_scene.cpp
    vulkan_check.cpp
    vulkan_context.cpp)
target_link_libraries(eclair_vulkan
    PUBLIC eclair_scene eclair_gpu_layout Vulkan::Vulkan
    PRIVATE eclair_shaders eclair_warnings)
