# Time-of-day sequences: frame planning, the writer pool, resume keys, contact sheet, video.
target_sources(vitrail_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/frame_plan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sequence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/writer_pool.cpp
  ${CMAKE_CURRENT_LIST_DIR}/resume.cpp
  ${CMAKE_CURRENT_LIST_DIR}/day_summary.cpp)
target_link_libraries(vitrail_lib PRIVATE opencv_core opencv_imgproc opencv_videoio)
