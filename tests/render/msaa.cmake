# Multisampling of the camera pass (names RenderMsaa*): MSAA 4 against the antialiased Embree
# reference (trace at 64 jittered rays per pixel) on the silhouettes of scenes/cornell-mirror.json.
specula_test(test_render_msaa
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/msaa_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render specula_raytrace fmt::fmt)
