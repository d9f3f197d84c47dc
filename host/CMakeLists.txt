# One static library per folder; a target lists only the layers it may use, so the dependency
# direction is the build's:  scene <- io, cpu, vulkan, cli;  all of them <- app and lab (cli: what
# the two executables' command lines share).
# (tests/layering_test.cpp checks that every #include respects the same table.)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(cpu)
# A fuzz tree (ECLAIR_FUZZ, Clang) needs the readers, the scene model, the CPU reference and, for
# the sanitized test subset's lavapipe renders (tests/sanitized), the Vulkan backend.
add_subdirectory(vulkan)
if(NOT ECLAIR_FUZZ)
    add_subdirectory(cli)
    add_subdirectory(app)
    add_subdirectory(lab)
endif()
