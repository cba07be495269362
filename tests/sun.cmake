target_sources(vitrail_unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/sun/solar_position_test.cpp
                                          ${CMAKE_CURRENT_LIST_DIR}/sun/sun_light_test.cpp
                                          ${CMAKE_CURRENT_LIST_DIR}/sun/time_zone_test.cpp)
