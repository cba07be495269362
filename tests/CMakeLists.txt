find_package(GTest REQUIRED)
include(GoogleTest)

# What every test binary shares (tests/support): the one runner of vitrail (in-process forks
# of the CLI's entry point, or the executable), temporary folders and image comparison, the
# independent double-precision references of the models, a JSON reader and the measures of a
# window against its photo.  Built once, linked by all, and by the tools that measure windows.
add_library(vitrail_test_support STATIC
  support/vitrail_runner.cpp
  support/test_support.cpp
  support/reference_model.cpp
  support/physical_reference.cpp
  support/json_reader.cpp
  support/window_measures.cpp
  support/synthetic_photos.cpp
  support/default_window.cpp
)
target_include_directories(vitrail_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vitrail_test_support PUBLIC vitrail_lib vitrail_cli GTest::gtest opencv_core opencv_imgproc
  PRIVATE vitrail_warnings)
target_compile_options(vitrail_test_support PUBLIC ${VITRAIL_OUTER_COMPILE_OPTIONS})
target_compile_definitions(vitrail_test_support PUBLIC
  VITRAIL_EXE="$<TARGET_FILE:vitrail>"
  VITRAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VITRAIL_MAKE_WINDOW_EXE="$<TARGET_FILE:vitrail-make-window>")

# main() of the test binaries (it starts the runner's zygote), compiled once; apart from the
# support library so that a tool linking that library keeps its own main().
add_library(vitrail_test_main OBJECT support/test_main.cpp)
target_link_libraries(vitrail_test_main PRIVATE vitrail_test_support vitrail_warnings)

# With VITRAIL_TEST_SHARDS, each binary is also registered as SHARDS ctest tests labelled
# "shard", each running its share of the binary's tests in one process (GoogleTest's own
# sharding; GTEST_FILTER narrows them).  The sanitizer build runs those: a test process there
# takes about a second to start (the 270 libraries OpenImageIO brings, under ASan) and to
# check for leaks at its end, a third of that suite's time when every test had its own.
option(VITRAIL_TEST_SHARDS "also register each test binary as shards, ctest label 'shard'" OFF)

# vitrail_add_test_binary(NAME SOURCES... [LABELS l] [TIMEOUT s] [ENVIRONMENT e] [COST c] [FIXTURES f] [SHARDS n]): a GoogleTest
# binary over the support library, one ctest test per gtest test (so that ctest -j spreads
# them over the cores).  Binaries that run vitrail depend on the executable: the runner
# compares with it and falls back to it.
function(vitrail_add_test_binary name)
  cmake_parse_arguments(T "" "LABELS;TIMEOUT;ENVIRONMENT;COST;FIXTURES;SHARDS" "SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  # A unity build (8 sources a unit) parses GoogleTest's, OpenCV's and OIIO's headers once per
  # batch instead of once per test file, in this build and the sanitizer build alike.  Small
  # batches, so that the largest test binary is not one long compile at the end of the build.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_link_libraries(${name} PRIVATE vitrail_test_main vitrail_test_support vitrail_warnings)
  add_dependencies(${name} vitrail vitrail-make-window)
  set(props)
  if(T_LABELS)
    list(APPEND props LABELS ${T_LABELS})
  endif()
  if(T_TIMEOUT)
    list(APPEND props TIMEOUT ${T_TIMEOUT})
  endif()
  if(T_ENVIRONMENT)
    list(APPEND props ENVIRONMENT ${T_ENVIRONMENT})
  endif()
  if(T_COST)
    list(APPEND props COST ${T_COST})
  endif()
  if(T_FIXTURES)
    list(APPEND props FIXTURES_REQUIRED ${T_FIXTURES})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
  if(VITRAIL_TEST_SHARDS)
    if(NOT T_SHARDS)
      set(T_SHARDS 2)
    endif()
    math(EXPR last "${T_SHARDS} - 1")
    foreach(i RANGE ${last})
      set(shard ${name}/shard-${i})
      add_test(NAME ${shard} COMMAND ${name})
      set(env "GTEST_SHARD_INDEX=${i}" "GTEST_TOTAL_SHARDS=${T_SHARDS}")
      if(T_ENVIRONMENT)
        list(APPEND env ${T_ENVIRONMENT})
      endif()
      set_tests_properties(${shard} PROPERTIES LABELS "shard;${T_LABELS}" ENVIRONMENT "${env}" TIMEOUT 1800)
      # The binaries with the most work have the most shards: theirs start first.
      math(EXPR cost "10 * ${T_SHARDS}")
      if(T_COST)
        set(cost ${T_COST})
      endif()
      set_tests_properties(${shard} PROPERTIES COST ${cost})
      if(T_FIXTURES)
        set_tests_properties(${shard} PROPERTIES FIXTURES_REQUIRED ${T_FIXTURES})
      endif()
    endforeach()
  endif()
endfunction()

# The library's contracts (the models, parameters, encoding, map sources, configs, the
# spectral model, the room, the sun) and the command line (the real program's behaviour:
# exit codes, messages, files).  Areas add their binaries or sources in tests/<area>.cmake.
# The shader cache is off where a binary runs the GL pass: tests must not write under $HOME,
# and every run then exercises the full compile path.
vitrail_add_test_binary(vitrail_unit_tests ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" SHARDS 4 SOURCES
  unit/fresnel_test.cpp
  unit/model_test.cpp
  unit/param_table_test.cpp
  unit/encode_test.cpp
  unit/map_source_test.cpp
  unit/config_file_test.cpp
  unit/fuzz_regressions_test.cpp
  unit/image_input_test.cpp
  unit/atomic_file_test.cpp
)
vitrail_add_test_binary(vitrail_cli_tests SHARDS 8 SOURCES
  cli/runner_test.cpp
  cli/relight_cli_test.cpp
  cli/sequence_cli_test.cpp
  cli/batch_cli_test.cpp
  cli/determinism_test.cpp
  cli/room_cli_test.cpp
  cli/install_test.cpp
)
target_compile_definitions(vitrail_cli_tests PRIVATE VITRAIL_MAN_PAGE="${VITRAIL_MAN_PAGE}"
  VITRAIL_BASH_COMPLETION="${VITRAIL_BASH_COMPLETION}" VITRAIL_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(vitrail_cli_tests vitrail_docs)

foreach(area segment gl sun hardening fuzz spectral room web)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
  endif()
endforeach()

if(VITRAIL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
