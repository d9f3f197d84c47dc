# The product: `eclair render`, `eclair compare`, `eclair merge`, `eclair explain` and `eclair devices`.
add_library(eclair_app STATIC
    cli_options.cpp
    compare_command.cpp
    merge_command.cpp
    explain_command.cpp
    output_encoding.cpp
    progress_bar.cpp
    ray_tree_json.cpp
    ray_tree_svg.cpp
    ray_tree_text.cpp
    render_command.cpp
    resumable_render.cpp
    render_layer_files.cpp
    render_metadata.cpp
    render_stats_json.cpp
    render_summary.cpp)
target_link_libraries(eclair_app
    PUBLIC eclair_scene eclair_io eclair_cpu eclair_vulkan
    PRIVATE eclair_cli nlohmann_json::nlohmann_json eclair_warnings)

add_executable(eclair main.cpp)
target_link_libraries(eclair PRIVATE eclair_app eclair_warnings)
set_target_properties(eclair PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
eclair_help_pages(eclair)
