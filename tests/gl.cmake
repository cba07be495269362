# Tests of the GL back end (issue 4): parity with the CPU on random maps, golden values,
# tiling, one upload for many frames, flat memory, error reporting, fallback, selection.
# They skip (GTEST_SKIP, with the reason) only when no OpenGL context can be made.
add_executable(vitrail_gl_tests
  gl/gl_test_support.cpp
  gl/gl_parity_test.cpp
  gl/gl_golden_test.cpp
  gl/gl_tiling_test.cpp
  gl/gl_frames_test.cpp
  gl/gl_errors_test.cpp
  gl/gl_select_test.cpp
  support/reference_model.cpp
  support/test_support.cpp
)
target_include_directories(vitrail_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vitrail_gl_tests PRIVATE vitrail_lib GTest::gtest_main vitrail_warnings)
target_compile_definitions(vitrail_gl_tests PRIVATE
  VITRAIL_EXE="$<TARGET_FILE:vitrail>"
  VITRAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VITRAIL_MAKE_WINDOW_EXE="$<TARGET_FILE:vitrail-make-window>")
# The shader cache is off for the tests: they must not write under $HOME, and every run then
# exercises the full compile path.
gtest_discover_tests(vitrail_gl_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
