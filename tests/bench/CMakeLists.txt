find_package(benchmark REQUIRED)

# Relight throughput of the CPU back end against the memory-bandwidth floor (a pass that
# reads and writes the same bytes).  Run: build/tests/bench/relight_bench
add_executable(relight_bench relight_bench.cpp bench_ratio_reporter.cpp bench_maps.cpp)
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
