# GGX-prefiltered probe mips on the GPU (names ProbeFilter*): every mapping's levels against the
# analytic prefilter of a linear environment, level 0 untouched; the environment BRDF table
# against the directional albedo by quadrature. PrefilterSamples*: the lobe samples each level
# gets against the same filter at 1,024 samples, on probes of real scenes.
specula_test(test_probe_filter
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/probe_filter_test.cpp ${CMAKE_CURRENT_LIST_DIR}/prefilter_samples_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render)
