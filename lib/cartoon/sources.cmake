# The cartoon: the window's pieces for the glazier (pattern, cut list), from the planar tiling.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_path(POLYCLIPPING_INCLUDE_DIR polyclipping/clipper.hpp REQUIRED)
find_library(POLYCLIPPING_LIBRARY polyclipping REQUIRED)
target_sources(vitrail_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/pattern.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cuttability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pattern_layout.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pattern_svg.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pattern_pdf.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cut_list.cpp
)
target_include_directories(vitrail_lib PRIVATE ${POLYCLIPPING_INCLUDE_DIR})
target_link_libraries(vitrail_lib PRIVATE PkgConfig::CAIRO ${POLYCLIPPING_LIBRARY})
