# HelpPages.cmake — eclair_help_pages(TARGET): once TARGET is built, run it with --man-page and
# --bash-completion (cmake/WriteHelpPages.cmake) into build/share/, and install the executable,
# its man page and its bash completion.
include(GNUInstallDirs)

function(eclair_help_pages target)
    set(man "${PROJECT_BINARY_DIR}/share/man/man1/${target}.1")
    set(completion "${PROJECT_BINARY_DIR}/share/bash-completion/completions/${target}")
    add_custom_command(
        OUTPUT "${man}" "${completion}"
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${target}> -DMAN=${man} -DCOMPLETION=${completion}
                -P ${PROJECT_SOURCE_DIR}/cmake/WriteHelpPages.cmake
        DEPENDS ${target} ${PROJECT_SOURCE_DIR}/cmake/WriteHelpPages.cmake
        COMMENT "Writing the man page and bash completion of ${target}"
        VERBATIM)
    add_custom_target(${target}_help_pages ALL DEPENDS "${man}" "${completion}")
    install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    install(FILES "${man}" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
    install(FILES "${completion}" DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
endfunction()
