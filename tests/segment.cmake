# Segmentation tests (issue 3): library contracts and quality on the shipped photos, and the
# command line (exit codes, messages, nothing written on failure).  Plus the window-measuring
# tool that scripts/bench_segment.sh uses to score vitrail and G'MIC alike.
add_executable(vitrail_segment_tests
  segment/palette_test.cpp
  segment/tiling_quality_test.cpp
  segment/segment_cli_test.cpp
  segment/glass_character_test.cpp
  support/test_support.cpp
  support/reference_model.cpp
)
target_include_directories(vitrail_segment_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vitrail_segment_tests PRIVATE vitrail_lib GTest::gtest_main vitrail_warnings)
target_compile_definitions(vitrail_segment_tests PRIVATE
  VITRAIL_EXE="$<TARGET_FILE:vitrail>"
  VITRAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VITRAIL_MAKE_WINDOW_EXE="$<TARGET_FILE:vitrail-make-window>")
add_dependencies(vitrail_segment_tests vitrail)
gtest_discover_tests(vitrail_segment_tests DISCOVERY_TIMEOUT 60)

add_executable(vitrail-measure-window segment/measure_window.cpp)
target_link_libraries(vitrail-measure-window PRIVATE vitrail_lib opencv_core opencv_imgproc vitrail_warnings)
