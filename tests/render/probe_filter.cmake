# GGX-prefiltered probe mips on the GPU (names ProbeFilter*): every mapping's levels against the
# analytic prefilter of a linear environment, level 0 untouched; the environment BRDF table
# against the directional albedo by quadrature. PrefilterSamples*: the lobe samples each level
# gets against the same filter at 1,024 samples, on probes of real scenes: the two 128 cubes here,
# probe-spheres' 512 cube (about 100 s on lavapipe under load) in its own binary, labelled `slow`,
# which the ctest presets (so CI) leave out and docs/probes.md's table block runs.
specula_test(test_probe_filter
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/probe_filter_test.cpp ${CMAKE_CURRENT_LIST_DIR}/prefilter_samples_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render)
specula_test(test_prefilter_samples_512
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/prefilter_samples_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render LABELS slow)
target_compile_definitions(test_prefilter_samples_512 PRIVATE SPECULA_PREFILTER_SAMPLES_512=1)
