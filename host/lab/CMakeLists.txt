# The lab, apart from the product: benchmarks, the antialiasing report, the stability suite and
# their plots, built as eclair-lab.
add_library(eclair_lab STATIC
    bench.cpp
    bench_aa.cpp
    bench_aa_povray.cpp
    bench_gpu.cpp
    bench_scenes.cpp
    bench_startup.cpp
    bench_counts.cpp
    bench_spd.cpp
    timed_process.cpp
    povray_statistics.cpp
    lab_options.cpp
    loglog_plot.cpp
    stability_probes.cpp
    stability_spawning.cpp
    stability_suite.cpp)
# Embree 3 (Debian libembree-dev), optional: bench-embree measures against it where found and
# says it was built without it elsewhere.
find_package(embree 3 QUIET)
if(embree_FOUND)
    target_sources(eclair_lab PRIVATE bench_embree.cpp embree_tracer.cpp)
    target_link_libraries(eclair_lab PRIVATE embree)
    target_compile_definitions(eclair_lab PUBLIC ECLAIR_HAVE_EMBREE=1)
    message(STATUS "Embree ${embree_VERSION}: eclair-lab bench-embree measures against it")
else()
    target_sources(eclair_lab PRIVATE bench_embree_missing.cpp)
    message(STATUS "Embree 3 not found: eclair-lab bench-embree only says so")
endif()
target_link_libraries(eclair_lab
    PUBLIC eclair_scene eclair_io eclair_cpu eclair_vulkan
    PRIVATE eclair_cli eclair_gpu_layout Threads::Threads eclair_warnings)

add_executable(eclair-lab lab_main.cpp)
target_link_libraries(eclair-lab PRIVATE eclair_lab eclair_warnings)
set_target_properties(eclair-lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
eclair_help_pages(eclair-lab)
