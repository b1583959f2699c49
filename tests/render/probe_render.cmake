# Probes through the forward renderer (names ProbeRender*): no probe work without a visible
# reader, every update policy's faces and passes, per-face culling's triangle counts on
# scenes/probe-field.json, a probe of an empty scene against the environment.
specula_test(test_probe_render
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/probe_render_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render specula_test_support fmt::fmt nlohmann_json::nlohmann_json)
if(TARGET specula)
  add_dependencies(test_probe_render specula)  # the ProbeRenderCli tests run the built command
endif()
