# libFuzzer targets (issue 6), built only in a separate clang configuration:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DVITRAIL_FUZZ=ON
#   cmake --build build-fuzz --target vitrail_fuzzers
# scripts/fuzz.sh does this and runs them.  The code under test (map-source decoding, the
# parameter table, the config file reader, and the date/time checks the table calls) is
# compiled again here with coverage instrumentation and ASan + UBSan; the rest of vitrail_lib
# is not needed and is not built.  Their regression cases run in the ordinary suite
# (tests/unit/fuzz_regressions_test.cpp).
if(NOT VITRAIL_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VITRAIL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(_vt_fuzz_sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g -O1)
set(_vt_lib ${PROJECT_SOURCE_DIR}/lib)
add_library(vitrail_fuzz_lib STATIC
  ${_vt_lib}/core/result.cpp
  ${_vt_lib}/core/json.cpp
  ${_vt_lib}/core/parallel.cpp
  ${_vt_lib}/core/quiet_stderr.cpp
  ${_vt_lib}/core/image_input.cpp
  ${_vt_lib}/params/param_table.cpp
  ${_vt_lib}/params/param_values.cpp
  ${_vt_lib}/params/param_report.cpp
  ${_vt_lib}/params/segment_params.cpp
  ${_vt_lib}/params/sequence_params.cpp
  ${_vt_lib}/params/room_params.cpp
  ${_vt_lib}/params/config_file.cpp
  ${_vt_lib}/mapsource/read_map.cpp
  ${_vt_lib}/mapsource/exr_header_guard.cpp
  ${_vt_lib}/sun/solar_position.cpp)
target_include_directories(vitrail_fuzz_lib PUBLIC ${_vt_lib} ${PROJECT_BINARY_DIR}/lib/generated)
target_compile_options(vitrail_fuzz_lib PRIVATE -fsanitize=fuzzer-no-link ${_vt_fuzz_sanitize})
target_link_libraries(vitrail_fuzz_lib PUBLIC OpenImageIO::OpenImageIO Threads::Threads
  PRIVATE vitrail_warnings)

add_custom_target(vitrail_fuzzers)
foreach(target map_source params)
  add_executable(${target}_fuzzer ${CMAKE_CURRENT_LIST_DIR}/fuzz/${target}_fuzzer.cpp)
  target_include_directories(${target}_fuzzer PRIVATE ${CMAKE_CURRENT_LIST_DIR})
  target_compile_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer ${_vt_fuzz_sanitize})
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer ${_vt_fuzz_sanitize})
  target_link_libraries(${target}_fuzzer PRIVATE vitrail_fuzz_lib vitrail_warnings)
  add_dependencies(vitrail_fuzzers ${target}_fuzzer)
endforeach()
