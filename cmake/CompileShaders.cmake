# eclair_compile_shader(TARGET target SOURCE file.comp NAME symbol [DEFINES NAME...])
#
# Compiles a GLSL compute shader to SPIR-V at build time with glslangValidator and embeds it as a
# C array `const uint32_t <symbol>[]` in the header <build>/shaders/<symbol>.h; DEFINES names the
# preprocessor symbols of this variant (-DNAME). Every #include'd file is tracked through a
# depfile, so editing gpu_types.h recompiles exactly the shaders using it.
cmake_policy(SET CMP0116 NEW)

function(eclair_compile_shader)
    cmake_parse_arguments(ARG "" "TARGET;SOURCE;NAME" "DEFINES" ${ARGN})
    set(src "${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SOURCE}")
    set(out_dir "${CMAKE_BINARY_DIR}/generated/shaders")
    set(header "${out_dir}/${ARG_NAME}.h")
    set(depfile "${out_dir}/${ARG_NAME}.d")
    list(TRANSFORM ARG_DEFINES PREPEND "-D")
    add_custom_command(
        OUTPUT "${header}"
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${out_dir}"
        COMMAND Vulkan::glslangValidator -V --target-env vulkan1.1 --quiet ${ARG_DEFINES}
                -I"${CMAKE_CURRENT_SOURCE_DIR}"
                --depfile "${depfile}" --vn "${ARG_NAME}" -o "${header}" "${src}"
        MAIN_DEPENDENCY "${src}"
        DEPFILE "${depfile}"
        COMMENT "Compiling shader ${ARG_SOURCE} to SPIR-V"
        VERBATIM)
    target_sources(${ARG_TARGET} PRIVATE "${header}")
    target_include_directories(${ARG_TARGET} PUBLIC "${CMAKE_BINARY_DIR}/generated")
endfunction()
