# GGX-prefiltered probe mips on the GPU (names ProbeFilter*): every mapping's levels against the
# analytic prefilter of a linear environment, level 0 untouched; the environment BRDF table
# against the directional albedo by quadrature.
specula_test(test_probe_filter SOURCES ${CMAKE_CURRENT_LIST_DIR}/probe_filter_test.cpp DEPS specula_render)
