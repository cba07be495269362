# The room behind the window (issue 7): its geometry, the light pool on the floor and the
# scene view.  Pure computations, no I/O.
target_sources(vitrail_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/room_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/light_pool.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_view.cpp)
