# libFuzzer targets (configured with ECLAIR_FUZZ=ON, Clang): the JSON, NFF and OBJ/MTL readers,
# and scene validation with the BVH build. Each starts from its corpus/ folder (seeds from
# scenes/, and every input that once crashed). `ctest -L fuzz` runs each for
# ECLAIR_FUZZ_SECONDS; new inputs go to the build tree, crashes to artifacts/ there.
set(ECLAIR_FUZZ_SECONDS 30 CACHE STRING "Seconds each bounded fuzz run of `ctest -L fuzz` takes")

add_library(eclair_fuzz_oracle STATIC fuzz_oracle.cpp ../bvh_invariants.cpp)
target_include_directories(eclair_fuzz_oracle PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(eclair_fuzz_oracle PUBLIC eclair_io eclair_cpu eclair_scene PRIVATE eclair_warnings)
target_compile_definitions(eclair_fuzz_oracle PRIVATE ECLAIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(target json nff obj scene)
    add_executable(fuzz_${target} ${target}_fuzz.cpp)
    target_link_libraries(fuzz_${target} PRIVATE eclair_fuzz_oracle eclair_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(found "${CMAKE_CURRENT_BINARY_DIR}/corpus/${target}")
    set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts")
    file(MAKE_DIRECTORY "${found}" "${artifacts}")
    add_test(NAME fuzz.${target}
             COMMAND fuzz_${target} -max_total_time=${ECLAIR_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -print_final_stats=1 -artifact_prefix=${artifacts}/${target}-
                     "${found}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
    # Every accepted scene must render finite pixels: the readers refuse values outside the
    # numeric ranges of scene/scene_validation.h (the regression-nonfinite-* inputs of corpus/
    # rendered Inf before they did).
    set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
