# BuildVersion.cmake — run at every build (host/cli/CMakeLists.txt): writes OUTPUT from TEMPLATE
# with the project VERSION and the git revision of SOURCE_DIR ("-dirty" with uncommitted changes
# to tracked files, "unknown" without git). configure_file rewrites OUTPUT only when it changes,
# so an unchanged revision rebuilds nothing.
set(ECLAIR_VERSION "${VERSION}")
set(ECLAIR_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                    OUTPUT_VARIABLE revision RESULT_VARIABLE failed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NOT failed AND revision)
        set(ECLAIR_REVISION "${revision}")
        execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                        OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
        if(changes)
            string(APPEND ECLAIR_REVISION "-dirty")
        endif()
    endif()
endif()
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
