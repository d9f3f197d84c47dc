# ECLAIR_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer (aborting on the first report)
# on every target of this tree. ECLAIR_FUZZ: Clang only; also libFuzzer's coverage on every target
# and the fuzz targets of tests/fuzz, with bounded runs as CTest tests labelled `fuzz`.
option(ECLAIR_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(ECLAIR_FUZZ "Build the libFuzzer targets (needs Clang; turns ECLAIR_SANITIZE on)" OFF)

if(ECLAIR_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "ECLAIR_FUZZ needs Clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                            "(compiler here: ${CMAKE_CXX_COMPILER_ID})")
    endif()
    set(ECLAIR_SANITIZE ON CACHE BOOL "Build everything with -fsanitize=address,undefined" FORCE)
endif()

if(ECLAIR_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
    add_link_options(-fsanitize=address,undefined)
endif()
if(ECLAIR_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
