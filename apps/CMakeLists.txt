add_executable(vitrail vitrail/main.cpp vitrail/cli.cpp)
target_link_libraries(vitrail PRIVATE vitrail_lib CLI11::CLI11 vitrail_warnings)

add_executable(vitrail-make-window tools/make_window.cpp)
target_link_libraries(vitrail-make-window PRIVATE vitrail_lib opencv_imgproc vitrail_warnings)
