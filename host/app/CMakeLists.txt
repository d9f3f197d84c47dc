# The product: `eclair render` and `eclair devices`.
add_library(eclair_app STATIC cli_options.cpp)
target_link_libraries(eclair_app PUBLIC eclair_scene PRIVATE CLI11::CLI11 eclair_warnings)

add_executable(eclair main.cpp)
target_link_libraries(eclair PRIVATE eclair_app eclair_io eclair_cpu eclair_vulkan eclair_warnings)
set_target_properties(eclair PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
