# The soak test (Soak.*, label soak: excluded from CI and the presets; run it with
# `ctest --test-dir build/release -L soak -V`, SPECULA_SOAK_FRAMES to change its length).
specula_test(test_soak
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/soak_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render fmt::fmt LABELS soak TIMEOUT 3600)
