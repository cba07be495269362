# Map source write and read at photo size (4000x3000), with the determinism checks.
#   build/tests/bench/map_io_bench [--width W] [--height H] [--reps N] [--dir DIR]
add_executable(map_io_bench ${CMAKE_CURRENT_LIST_DIR}/map_io_bench.cpp)
target_link_libraries(map_io_bench PRIVATE vitrail_lib vitrail_warnings)
