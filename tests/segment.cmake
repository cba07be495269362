# Segmentation tests (issue 3): library contracts and quality on the shipped photos, and the
# command line (exit codes, messages, nothing written on failure).  Plus the window-measuring
# tool that scripts/bench_segment.sh uses to score vitrail and G'MIC alike.
vitrail_add_test_binary(vitrail_segment_tests SHARDS 6 SOURCES
  segment/palette_test.cpp
  segment/tiling_quality_test.cpp
  segment/segment_cli_test.cpp
  segment/glass_character_test.cpp
  segment/lit_glass_test.cpp
  segment/grisaille_test.cpp
  segment/piece_size_test.cpp
  segment/lead_edge_test.cpp
  segment/large_photo_test.cpp
  segment/cartoon_test.cpp
  segment/planar_tiling_test.cpp
  segment/relief_cuts_test.cpp
  segment/came_widths_test.cpp
  segment/glass_bodies_test.cpp
  segment/cuttability_test.cpp
  segment/subject_test.cpp
)

# Issue 11's targets on the sample photos: photos vitrail does not ship, which chose its constants
# (the tuning set: issue 17, item 6), fetched from Debian's archive once per build tree by the
# fixture (scripts/fetch_sample_photos.sh; about 20 s, then nothing).
set(VITRAIL_SAMPLE_DIR ${PROJECT_BINARY_DIR}/sample-photos)
add_test(NAME SamplePhotos.Fetch COMMAND ${PROJECT_SOURCE_DIR}/scripts/fetch_sample_photos.sh ${VITRAIL_SAMPLE_DIR})
set_tests_properties(SamplePhotos.Fetch PROPERTIES FIXTURES_SETUP sample_photos TIMEOUT 600)
vitrail_add_test_binary(vitrail_sample_tests FIXTURES sample_photos SHARDS 1 SOURCES segment/sample_photos_test.cpp)
target_compile_definitions(vitrail_sample_tests PRIVATE VITRAIL_SAMPLE_DIR="${VITRAIL_SAMPLE_DIR}")

add_executable(vitrail-measure-window segment/measure_window.cpp)
target_link_libraries(vitrail-measure-window PRIVATE vitrail_lib opencv_core opencv_imgproc vitrail_warnings)

# Issue 11's measures of a window against its photo, for scripts/judge_windows.sh.
add_executable(vitrail-judge-window segment/judge_window.cpp)
target_link_libraries(vitrail-judge-window PRIVATE vitrail_test_support vitrail_warnings)
