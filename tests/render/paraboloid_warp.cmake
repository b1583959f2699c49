# The direct dual-paraboloid warp's known failure (names ParaboloidWarp*): a room of two triangles
# per wall leaves texels inside the disc that no warped triangle covers, counted against a
# sentinel clear; with the warp's error bound checked (the default) it leaves none.
specula_test(test_paraboloid_warp
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/paraboloid_warp_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render fmt::fmt)
