find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(eclair_tests
    antialiasing_test.cpp
    bench_spd_test.cpp
    binary_runner.cpp
    bvh_invariants.cpp
    bvh_references_test.cpp
    bvh_test.cpp
    camera_basis_test.cpp
    thin_features_test.cpp
    cli_test.cpp
    command_line_test.cpp
    compare_test.cpp
    decimal_number_test.cpp
    frame_footprint_test.cpp
    gpu_bench_test.cpp
    gpu_layout_test.cpp
    illumination_test.cpp
    lavapipe_threads_test.cpp
    layering_test.cpp
    image_compare_test.cpp
    image_file_test.cpp
    image_io_test.cpp
    image_reader_test.cpp
    install_test.cpp
    kernel_specialization_test.cpp
    multi_device_test.cpp
    name_suggestion_test.cpp
    nff_reader_test.cpp
    numeric_flag_test.cpp
    limits_test.cpp
    obj_reader_test.cpp
    pipeline_cache_test.cpp
    pixel_probe_test.cpp
    polygon_triangulation_test.cpp
    primitive_test.cpp
    ray_counts_test.cpp
    ray_tree_test.cpp
    record_chunks_test.cpp
    render_layers_test.cpp
    render_parity_test.cpp
    render_farm_test.cpp
    render_output_test.cpp
    render_progress_test.cpp
    render_window_test.cpp
    resumable_render_test.cpp
    scene_features_test.cpp
    scene_merge_test.cpp
    scene_parity_test.cpp
    scene_validation_test.cpp
    specialized_spirv_test.cpp
    stability_test.cpp
    exact_oracle_test.cpp
    stats_json_test.cpp
    text_file_test.cpp
    traversal_counts_test.cpp
    embree_bench_test.cpp
    ray_coherence_test.cpp
    loop_limit_test.cpp
    record_texels_test.cpp
    camera_hits_test.cpp
    screen_bounds_test.cpp
    scene_loader_test.cpp
    surface_id_test.cpp
    test_support.cpp
    vulkan_context_test.cpp)
target_link_libraries(eclair_tests PRIVATE eclair_app eclair_cli eclair_lab eclair_io eclair_cpu eclair_vulkan eclair_shaders eclair_scene eclair_gpu_layout
                                           GTest::gtest_main eclair_warnings)
target_compile_definitions(eclair_tests PRIVATE
    ECLAIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ECLAIR_BINARY="$<TARGET_FILE:eclair>"
    ECLAIR_LAB_BINARY="$<TARGET_FILE:eclair-lab>"
    ECLAIR_BUILD_DIR="${PROJECT_BINARY_DIR}"
    ECLAIR_VERSION="${PROJECT_VERSION}"
    CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(eclair_tests eclair eclair-lab eclair_help_pages eclair-lab_help_pages)
if(ECLAIR_SANITIZE)
    target_sources(eclair_tests PRIVATE keep_drivers_loaded.cpp)  # LeakSanitizer names lavapipe's frames
endif()

# Each TEST is its own CTest entry. GPU tests run on lavapipe unless ECLAIR_TEST_DEVICE says
# otherwise; ECLAIR_REQUIRE_VULKAN=1 (set by .ci/run) turns "no Vulkan device" from a skip
# into a failure.
gtest_discover_tests(eclair_tests
    DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2;ECLAIR_PIPELINE_CACHE_DIR=${CMAKE_BINARY_DIR}/pipeline-cache"
    DISCOVERY_TIMEOUT 30)
