# Tests of the GL back end (issue 4): parity with the CPU on random maps, golden values,
# tiling, one upload for many frames, flat memory, error reporting, fallback, selection.
# Without an OpenGL context they skip, with the reason; with VITRAIL_REQUIRE_GL set (CI) they
# fail instead.
# The shader cache is off for the tests: they must not write under $HOME, and every run then
# exercises the full compile path.
vitrail_add_test_binary(vitrail_gl_tests ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" SOURCES
  gl/gl_test_support.cpp
  gl/gl_parity_test.cpp
  gl/gl_golden_test.cpp
  gl/gl_tiling_test.cpp
  gl/gl_frames_test.cpp
  gl/gl_errors_test.cpp
  gl/gl_select_test.cpp
)
