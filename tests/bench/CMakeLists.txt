find_package(benchmark REQUIRED)

# Relight throughput of the CPU back end against the memory-bandwidth floor (a pass that
# reads and writes the same bytes).  Run: build/tests/bench/relight_bench
add_executable(relight_bench relight_bench.cpp bench_ratio_reporter.cpp bench_maps.cpp bench_floor.cpp)
target_include_directories(relight_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(relight_bench PRIVATE vitrail_lib benchmark::benchmark vitrail_warnings vitrail_simd)

# Areas add their own benchmarks (the GL pass).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gl_bench.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/gl_bench.cmake)
endif()

# Map source EXR write and read at 12 MP (speed, size, determinism, lossless read-back).
include(${CMAKE_CURRENT_SOURCE_DIR}/map_io_bench.cmake)

# The physical model's cost against the paper model's (CPU and GL), and the spectral fit.
add_executable(physical_bench physical_bench.cpp bench_ratio_reporter.cpp bench_maps.cpp)
target_include_directories(physical_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(physical_bench PRIVATE vitrail_lib benchmark::benchmark vitrail_warnings)

# The guards on the kernels' speed (issue 16), run by ctest in optimised builds only (label
# `speed`; the sanitizer and fuzz builds have no benchmarks):
#  - check_kernels_inline.sh: the kernels' loops call no per-pixel function (no timing);
#  - kernel_speed_check: at 1920x1080 in one process, medians of several rounds, the paper
#    kernel against the same model unvectorised, the physical kernel against the paper kernel,
#    and a whole frame (kernel, tone map, 8-bit sRGB) against the kernel, each bound at about
#    1.3 times what these machines measure.  Never rerun (scripts/test.sh).
add_executable(kernel_speed_check kernel_speed_check.cpp bench_maps.cpp bench_floor.cpp)
target_include_directories(kernel_speed_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kernel_speed_check PRIVATE vitrail_lib vitrail_warnings vitrail_simd)
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  add_test(NAME Speed.KernelsAreInlined
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_kernels_inline.sh $<TARGET_FILE:vitrail_lib>)
  add_test(NAME Speed.KernelsAgainstTheirBaselines COMMAND kernel_speed_check)
  # Alone on the machine: a timing shares no core with other tests.
  set_tests_properties(Speed.KernelsAreInlined Speed.KernelsAgainstTheirBaselines PROPERTIES LABELS speed)
  set_tests_properties(Speed.KernelsAgainstTheirBaselines PROPERTIES RUN_SERIAL TRUE)
endif()
