# The physical model (issue 7): slab optics against reference values, the spectral fit and
# its hue shift with thickness, energy, the CPU kernel against the shared per-pixel function,
# and the command line (the CIE tables missing, sequences under the sun's spectrum).
target_sources(vitrail_unit_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/spectral/slab_optics_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spectral/spectral_fit_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spectral/physical_model_test.cpp)
target_sources(vitrail_cli_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/spectral/physical_cli_test.cpp)
