# The Vulkan backend: instance and device, checked calls, buffers, pipelines, command
# submission, packing the scene into the std430 records of shaders/gpu_types.h, the
# specialization constants, the record layout (whole or chunked) and the frame's footprint
# checked against the device, and the renderer in its steps (frame, tiles, adaptive refinement).
add_library(eclair_vulkan STATIC
    adaptive_refinement.cpp
    cache_file_io.cpp
    compute_pipeline.cpp
    device_description.cpp
    device_memory.cpp
    frame_footprint.cpp
    frame_pipelines.cpp
    frame_plan.cpp
    gpu_buffer.cpp
    gpu_commands.cpp
    gpu_frame.cpp
    gpu_layers.cpp
    gpu_renderer.cpp
    gpu_scene.cpp
    kernel_dispatch.cpp
    kernel_specialization.cpp
    lavapipe_threads.cpp
    multi_device_renderer.cpp
    pipeline_cache.cpp
    pipeline_cache_file.cpp
    record_layout.cpp
    recorded_ray_tree.cpp
    record_upload.cpp
    specialized_spirv.cpp
    tile_tracer.cpp
    vulkan_check.cpp
    vulkan_context.cpp)
target_link_libraries(eclair_vulkan
    PUBLIC eclair_scene eclair_gpu_layout Vulkan::Vulkan
    PRIVATE eclair_shaders eclair_warnings SPIRV-Tools-opt)
