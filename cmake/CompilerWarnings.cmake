# eclair_warnings: an INTERFACE target every Eclair target links PRIVATE.
add_library(eclair_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(eclair_warnings INTERFACE
        -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
        # Designated initializers of Vulkan structs omit fields on purpose.
        -Wno-missing-field-initializers
        # The reference renderer must keep IEEE semantics: no contraction, no fast-math.
        -ffp-contract=off -fno-fast-math)
endif()
