# The spectral side of the physical model: CIE tables from colord-data, the light's spectrum,
# the per-frame band weights, and the sigmoid-polynomial spectra of the glass colours.
target_sources(vitrail_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cie_tables.cpp
  ${CMAKE_CURRENT_LIST_DIR}/colour_system.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sigmoid_fit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/light_spectrum.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glass_spectra.cpp)
