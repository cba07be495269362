find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary for the library's contracts and one for the command line (which runs the
# real `vitrail` executable and checks exit codes, messages and files).  Areas (segment, gl,
# sun) add their sources through tests/<area>.cmake.
add_executable(vitrail_unit_tests
  unit/fresnel_test.cpp
  unit/model_test.cpp
  unit/param_table_test.cpp
  unit/encode_test.cpp
  unit/map_source_test.cpp
  unit/config_file_test.cpp
  unit/fuzz_regressions_test.cpp
  support/reference_model.cpp
  support/test_support.cpp
)
add_executable(vitrail_cli_tests
  cli/relight_cli_test.cpp
  cli/sequence_cli_test.cpp
  cli/batch_cli_test.cpp
  cli/determinism_test.cpp
  cli/room_cli_test.cpp
  support/reference_model.cpp
  support/test_support.cpp
)
foreach(t vitrail_unit_tests vitrail_cli_tests)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE vitrail_lib GTest::gtest_main vitrail_warnings)
  target_compile_definitions(${t} PRIVATE
    VITRAIL_EXE="$<TARGET_FILE:vitrail>"
    VITRAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VITRAIL_MAKE_WINDOW_EXE="$<TARGET_FILE:vitrail-make-window>")
endforeach()
add_dependencies(vitrail_cli_tests vitrail vitrail-make-window)

foreach(area segment gl sun hardening fuzz spectral room)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
  endif()
endforeach()

gtest_discover_tests(vitrail_unit_tests DISCOVERY_TIMEOUT 60)
gtest_discover_tests(vitrail_cli_tests DISCOVERY_TIMEOUT 60)

if(VITRAIL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
