# The room behind the window (issue 7): room geometry and defaults, the light pool on the
# floor (landing geometry, penumbra, energy) and the scene view.
target_sources(vitrail_unit_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/room/room_geometry_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/room/light_pool_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/room/scene_view_test.cpp)
