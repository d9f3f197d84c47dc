# The CPU reference renderer: its own intersection and shading code in double precision. It
# never links Vulkan; from shaders/ it reads only the path-signature format.
add_library(eclair_cpu STATIC
    cpu_error_bounds.cpp
    cpu_geometry.cpp
    cpu_pixel_sampling.cpp
    cpu_renderer.cpp)
target_link_libraries(eclair_cpu PUBLIC eclair_scene PRIVATE eclair_gpu_layout Threads::Threads eclair_warnings)
