# The scene model: scene data, its validation and overrides, the camera basis, BVH construction,
# feature sets, sampling rules and images. No files, no Vulkan, no renderer.
add_library(eclair_scene STATIC
    antialiasing.cpp
    bounded_primitives.cpp
    bvh_references.cpp
    bvh_builder.cpp
    camera_basis.cpp
    camera_relative.cpp
    image_compare.cpp
    pixel_sampler.cpp
    pixel_window.cpp
    piece_position.cpp
    ray_tree.cpp
    ray_tree_comparison.cpp
    render_layers.cpp
    polygon_triangulation.cpp
    scene_features.cpp
    scene_merge.cpp
    scene_overrides.cpp
    scene_validation.cpp
    screen_bounds.cpp
    thin_features.cpp
    transform.cpp)
target_include_directories(eclair_scene PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(eclair_scene PUBLIC glm::glm eclair_gpu_layout PRIVATE eclair_warnings)
