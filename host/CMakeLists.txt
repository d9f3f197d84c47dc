# eclair_core: everything but main(), so the tests link the same code the binary runs.
add_library(eclair_core STATIC
    aa_bench.cpp
    antialiasing.cpp
    bench.cpp
    bounded_primitives.cpp
    bvh_builder.cpp
    compute_pipeline.cpp
    cpu_geometry.cpp
    cpu_pixel_sampling.cpp
    cpu_renderer.cpp
    gpu_commands.cpp
    gpu_renderer.cpp
    gpu_scene.cpp
    image_compare.cpp
    image_io.cpp
    json_reader.cpp
    loglog_plot.cpp
    nff_reader.cpp
    obj_reader.cpp
    pixel_sampler.cpp
    polygon_triangulation.cpp
    scene_bench.cpp
    scene_merge.cpp
    stability_probes.cpp
    stability_suite.cpp
    text_file.cpp
    transform.cpp
    scene_features.cpp
    scene_loader.cpp
    vulkan_buffer.cpp
    vulkan_check.cpp
    vulkan_context.cpp
    cli_options.cpp)
target_include_directories(eclair_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/shaders"
                                       PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(eclair_core
    PUBLIC Vulkan::Vulkan glm::glm nlohmann_json::nlohmann_json Threads::Threads
    PRIVATE CLI11::CLI11 PkgConfig::STB tinyobjloader::tinyobjloader_double eclair_warnings)
target_link_libraries(eclair_core PUBLIC eclair_shaders)

add_executable(eclair main.cpp)
target_link_libraries(eclair PRIVATE eclair_core eclair_warnings)
set_target_properties(eclair PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
