# The command line is a library (the parameter table mapped onto CLI11, exit codes) with a
# one-line main(): the tests run its entry point, vitrail::cli::run(), in forked processes
# (tests/support/vitrail_runner.hpp) as well as the executable itself.
add_library(vitrail_cli STATIC vitrail/cli.cpp)
target_include_directories(vitrail_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/vitrail)
target_link_libraries(vitrail_cli PUBLIC vitrail_lib PRIVATE CLI11::CLI11 vitrail_warnings)

add_executable(vitrail vitrail/main.cpp)
target_link_libraries(vitrail PRIVATE vitrail_cli vitrail_warnings)

add_executable(vitrail-make-window tools/make_window.cpp)
target_link_libraries(vitrail-make-window PRIVATE vitrail_lib opencv_imgproc vitrail_warnings)
