# GL pass against the CPU back end in one run: steady-state frames per second at 1920x1080
# and 3840x2160, and the first-frame cost (context, shader compile, upload, JIT) apart.
#   build/tests/bench/gl_bench
add_executable(gl_bench ${CMAKE_CURRENT_LIST_DIR}/gl_bench.cpp
                        ${CMAKE_CURRENT_LIST_DIR}/bench_ratio_reporter.cpp
                        ${CMAKE_CURRENT_LIST_DIR}/bench_maps.cpp)
target_include_directories(gl_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(gl_bench PRIVATE vitrail_lib benchmark::benchmark vitrail_warnings)
