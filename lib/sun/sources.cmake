# The sun: solar position, window frame, the sun's colour and strength.
target_sources(vitrail_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/solar_position.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sun_light.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sun_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/time_zone.cpp)
