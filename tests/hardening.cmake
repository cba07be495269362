# The hardening suite (issue 6): the hostile-input corpus of scripts/make_corpus.sh driven
# through every command, option values at and beyond the table's ranges, and faults during
# work (a full disk, an unwritable folder, signals mid-write).  One ctest test per gtest
# test, so that ctest -j spreads them over the cores.
add_executable(vitrail_hardening_tests
  ${CMAKE_CURRENT_LIST_DIR}/hardening/hardening_support.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hardening/corpus_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hardening/options_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hardening/faults_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/support/test_support.cpp
)
target_include_directories(vitrail_hardening_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(vitrail_hardening_tests PRIVATE vitrail_lib GTest::gtest_main vitrail_warnings)
target_compile_definitions(vitrail_hardening_tests PRIVATE
  VITRAIL_EXE="$<TARGET_FILE:vitrail>"
  VITRAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VITRAIL_MAKE_WINDOW_EXE="$<TARGET_FILE:vitrail-make-window>")
add_dependencies(vitrail_hardening_tests vitrail vitrail-make-window)
gtest_discover_tests(vitrail_hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS hardening)
