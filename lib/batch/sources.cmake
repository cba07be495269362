# Many inputs per call (output templates, --jobs, --shard) and standard input.
target_sources(vitrail_lib PRIVATE ${CMAKE_CURRENT_LIST_DIR}/batch.cpp)
