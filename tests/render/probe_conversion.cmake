# Probe conversion on the GPU (names ProbeConversion*): cube -> every mapping against the analytic
# environment and engine/envmap's CPU resampling, 90° turns, mip chains, read-back, texture sizes.
specula_test(test_probe_conversion SOURCES ${CMAKE_CURRENT_LIST_DIR}/probe_conversion_test.cpp DEPS specula_render)
