# The sanitized subset (ECLAIR_FUZZ trees only): the tests of the readers, scene validation, the
# BVH, polygon triangulation, the CPU reference, thin features, the numeric limits and the frozen
# specialization of the kernel (SPIRV-Tools and its cache files), with their lavapipe
# renders (Illumination/Vulkan, SceneAtTheBounds/Vulkan, ExactOracle), compiled with Clang against
# the fuzz tree's ASan/UBSan libraries, so CI pays for these test files and the Vulkan backend
# only. .ci/run runs it by default; scripts/sanitize.sh suite runs every test under GCC's
# sanitizers. The files are the suite's own (tests/), not copies.
set(sources
    antialiasing_test.cpp
    bvh_invariants.cpp
    bvh_references_test.cpp
    bvh_test.cpp
    camera_basis_test.cpp
    decimal_number_test.cpp
    exact_oracle_test.cpp
    illumination_test.cpp
    image_file_test.cpp
    image_io_test.cpp
    keep_drivers_loaded.cpp
    limits_test.cpp
    nff_reader_test.cpp
    obj_reader_test.cpp
    polygon_triangulation_test.cpp
    record_chunks_test.cpp
    scene_features_test.cpp
    scene_loader_test.cpp
    scene_merge_test.cpp
    scene_validation_test.cpp
    specialized_spirv_test.cpp
    test_support.cpp
    text_file_test.cpp
    thin_features_test.cpp)
list(TRANSFORM sources PREPEND "${PROJECT_SOURCE_DIR}/tests/")

find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(eclair_sanitized_tests ${sources})
target_include_directories(eclair_sanitized_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(eclair_sanitized_tests PRIVATE eclair_io eclair_cpu eclair_vulkan eclair_shaders eclair_scene eclair_gpu_layout
                                                     GTest::gtest_main eclair_warnings)
target_compile_definitions(eclair_sanitized_tests PRIVATE ECLAIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(eclair_sanitized_tests
    DISCOVERY_MODE PRE_TEST
    TEST_PREFIX "sanitized."
    PROPERTIES LABELS sanitized
               ENVIRONMENT "LP_NUM_THREADS=2;ECLAIR_PIPELINE_CACHE_DIR=${CMAKE_BINARY_DIR}/pipeline-cache"
    DISCOVERY_TIMEOUT 60)
