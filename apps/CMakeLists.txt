# The command line is a library (the parameter table mapped onto CLI11, exit codes) with a
# one-line main(): the tests run its entry point, vitrail::cli::run(), in forked processes
# (tests/support/vitrail_runner.hpp) as well as the executable itself.
add_library(vitrail_cli STATIC vitrail/cli.cpp)
target_include_directories(vitrail_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/vitrail)
target_link_libraries(vitrail_cli PUBLIC vitrail_lib PRIVATE CLI11::CLI11 vitrail_warnings)
target_compile_options(vitrail_cli PRIVATE ${VITRAIL_OUTER_COMPILE_OPTIONS})

add_executable(vitrail vitrail/main.cpp)
target_link_libraries(vitrail PRIVATE vitrail_cli vitrail_warnings)

add_executable(vitrail-make-window tools/make_window.cpp)
target_link_libraries(vitrail-make-window PRIVATE vitrail_lib opencv_imgproc vitrail_warnings)

# The man page and the bash completion, generated from the command and parameter tables
# (lib/params/) by vitrail-docgen, so that they say what --help says.
add_executable(vitrail-docgen tools/vitrail_docgen.cpp)
target_link_libraries(vitrail-docgen PRIVATE vitrail_lib vitrail_warnings)
set(VITRAIL_MAN_PAGE ${PROJECT_BINARY_DIR}/share/man/man1/vitrail.1 PARENT_SCOPE)
set(VITRAIL_BASH_COMPLETION ${PROJECT_BINARY_DIR}/share/bash-completion/completions/vitrail PARENT_SCOPE)
set(_vt_man ${PROJECT_BINARY_DIR}/share/man/man1/vitrail.1)
set(_vt_completion ${PROJECT_BINARY_DIR}/share/bash-completion/completions/vitrail)
add_custom_command(
  OUTPUT ${_vt_man} ${_vt_completion}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share/man/man1
          ${PROJECT_BINARY_DIR}/share/bash-completion/completions
  COMMAND vitrail-docgen --man ${_vt_man} --bash-completion ${_vt_completion}
  DEPENDS vitrail-docgen
  COMMENT "Generating the man page and the bash completion from the parameter table")
add_custom_target(vitrail_docs ALL DEPENDS ${_vt_man} ${_vt_completion})

include(GNUInstallDirs)
install(TARGETS vitrail RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${_vt_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${_vt_completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
