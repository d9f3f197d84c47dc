# What the two executables' command lines share: CLI11 with Eclair's help, errors, suggestions
# and --version, and the options both take.
set(ECLAIR_BUILD_VERSION_CPP "${CMAKE_CURRENT_BINARY_DIR}/build_version.cpp")
add_custom_target(eclair_build_version
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
            -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/build_version.cpp.in -DOUTPUT=${ECLAIR_BUILD_VERSION_CPP}
            -P ${PROJECT_SOURCE_DIR}/cmake/BuildVersion.cmake
    BYPRODUCTS ${ECLAIR_BUILD_VERSION_CPP}
    COMMENT "Recording the git revision"
    VERBATIM)

add_library(eclair_cli STATIC
    help_formatter.cpp
    help_pages.cpp
    name_suggestion.cpp
    number_check.cpp
    program_command_line.cpp
    ${ECLAIR_BUILD_VERSION_CPP})
add_dependencies(eclair_cli eclair_build_version)
target_link_libraries(eclair_cli PUBLIC eclair_scene CLI11::CLI11 PRIVATE eclair_warnings)
