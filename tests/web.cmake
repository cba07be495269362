# The browser window (relight/render -o FILE.html, issue 15): its textures, its assembly from
# lib/model/*.glsl, its command-line contract, and the page itself in headless Chromium
# against the CPU back end.
#
# The browser test needs Debian's chromium (scripts/setup.sh installs it).  Without one the
# test fails and says so: a browser test that passed without a browser would prove nothing.
find_program(VITRAIL_CHROMIUM NAMES chromium chromium-browser google-chrome)
if(NOT VITRAIL_CHROMIUM)
  set(VITRAIL_CHROMIUM "")
  message(STATUS "vitrail: no chromium found: the browser test (Browser.*) will fail until scripts/setup.sh installs it")
endif()
vitrail_add_test_binary(vitrail_web_tests LABELS web SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/web/page_textures_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/web/window_page_cli_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/web/browser_test.cpp)
target_compile_definitions(vitrail_web_tests PRIVATE VITRAIL_CHROMIUM="${VITRAIL_CHROMIUM}")
