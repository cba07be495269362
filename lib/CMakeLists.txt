configure_file(core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp @ONLY)

add_library(vitrail_lib STATIC
  core/result.cpp
  core/json.cpp
  core/parallel.cpp
  core/atomic_file.cpp
  core/quiet_stderr.cpp
  core/image_input.cpp
  core/memory.cpp
  params/param_table.cpp
  params/param_values.cpp
  params/param_report.cpp
  params/command_table.cpp
  params/segment_params.cpp
  params/sequence_params.cpp
  params/room_params.cpp
  params/config_file.cpp
  mapsource/read_map.cpp
  mapsource/exr_header_guard.cpp
  mapsource/write_map.cpp
  relight/prepare.cpp
  relight/frame.cpp
  relight/relight.cpp
  relight/model_frame.cpp
  relight/room_outputs.cpp
  backend/cpu/paper_kernel.cpp
  backend/cpu/cpu_backend.cpp
  backend/cpu/physical_kernel.cpp
  backend/select_backend.cpp
  output/output_format.cpp
  output/encode.cpp
  output/write_output.cpp
)
target_include_directories(vitrail_lib PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(vitrail_lib
  PUBLIC OpenImageIO::OpenImageIO Threads::Threads
  PRIVATE vitrail_warnings vitrail_simd)
# A unity build (8 sources a unit) parses OpenCV's and OIIO's headers once a batch instead of
# once a source: the library compiled in 37 s against 74 s from scratch (2 cores, 2026-12-18).
# The kernels and the output encoder stay objects of their own, compiled alone as they ship:
# tests/bench/check_kernels_inline.sh reads their objects by name.  (Sources with compile
# definitions of their own, egl_context.cpp, CMake keeps out of the batches by itself.)
set_target_properties(vitrail_lib PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
set_source_files_properties(backend/cpu/paper_kernel.cpp backend/cpu/physical_kernel.cpp output/encode.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The model's .glsl files are part of the interface (the GL pass embeds them).
set_property(TARGET vitrail_lib PROPERTY VITRAIL_MODEL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/model)

# Areas that add their own sources to the library (segmentation, the GL pass, the sun).
foreach(area segment cartoon backend/gl sun sequence batch spectral room web)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/sources.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}/sources.cmake)
  endif()
endforeach()
