# The hardening suite (issue 6): the hostile-input corpus of scripts/make_corpus.sh driven
# through every command, option values at and beyond the table's ranges, and faults during
# work (a full disk, an unwritable folder, signals mid-write).
# COST: the longest tests start first, so that ctest -j does not end on one of them alone.
vitrail_add_test_binary(vitrail_hardening_tests LABELS hardening TIMEOUT 300 COST 100 SHARDS 10 SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/hardening/hardening_support.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hardening/corpus_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hardening/options_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hardening/faults_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hardening/destinations_test.cpp
)
