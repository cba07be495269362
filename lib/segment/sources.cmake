# Segmentation: photo -> tiles, lead and glass -> map source (`vitrail segment`, `render`).
target_sources(vitrail_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/read_photo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/palette.cpp
  ${CMAKE_CURRENT_LIST_DIR}/working_copy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/oversegment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/subject.cpp
  ${CMAKE_CURRENT_LIST_DIR}/piece_density.cpp
  ${CMAKE_CURRENT_LIST_DIR}/region_merge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/piece_shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/join_pieces.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glass_texture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/faces.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grisaille.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lit_glass.cpp
  ${CMAKE_CURRENT_LIST_DIR}/relief_cuts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bay.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planar_tiling.cpp
  ${CMAKE_CURRENT_LIST_DIR}/draw_lead.cpp
  ${CMAKE_CURRENT_LIST_DIR}/came_widths.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glass_bodies.cpp
  ${CMAKE_CURRENT_LIST_DIR}/draw_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glass_character.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tiling_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/paint_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/segment.cpp
)
target_link_libraries(vitrail_lib PRIVATE opencv_core opencv_imgproc opencv_ximgproc opencv_objdetect)
