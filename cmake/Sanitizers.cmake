# ECLAIR_SANITIZE (GCC or Clang): AddressSanitizer and UndefinedBehaviorSanitizer, aborting on the
# first report, on every target of this tree; scripts/sanitize.sh runs the whole suite so built.
# ECLAIR_FUZZ (Clang): a fuzz tree: sanitizers plus libFuzzer's coverage on the readers, the scene
# model and the CPU reference, and the fuzz targets of tests/fuzz with bounded runs as CTest tests
# labelled `fuzz`. (The Vulkan backend, the executables and the GoogleTest suite are not built
# there: Debian's Clang 14 lacks std::source_location, which the backend uses.)
option(ECLAIR_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(ECLAIR_FUZZ "Build the libFuzzer targets only (needs Clang; turns ECLAIR_SANITIZE on)" OFF)

if(ECLAIR_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "ECLAIR_FUZZ needs Clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                            "(compiler here: ${CMAKE_CXX_COMPILER_ID})")
    endif()
    set(ECLAIR_SANITIZE ON CACHE BOOL "Build everything with -fsanitize=address,undefined" FORCE)
endif()

# float-cast-overflow (a double out of an integer's range, NaN included, converted to it) is
# undefined behaviour that GCC's -fsanitize=undefined leaves out; it is named explicitly.
# The build type scripts/sanitize.sh uses for the suite: -O1 (what ASan recommends) and line
# tables only, which halves the compile time of -O2 -g.
# project() has already made the cache entry (empty) for every build type it sees, so a plain
# CACHE default would never apply: it was -O0 -g until it was forced here.
if(NOT CMAKE_CXX_FLAGS_SANITIZE)
    set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1" CACHE STRING "C++ flags of the Sanitize build type" FORCE)
endif()

if(ECLAIR_SANITIZE)
    # Full debug information except in the Sanitize build type, whose -g1 (line tables) is enough
    # for the reports' stacks.
    add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                        -fno-omit-frame-pointer $<$<NOT:$<CONFIG:Sanitize>>:-g>)
    add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(ECLAIR_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
