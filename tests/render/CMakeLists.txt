# Forward renderer tests (tests/render, names Render*): Lambert against the analytic formula,
# frustum culling by counter, sort keys, extract, and the render/profile commands.
specula_test(test_render
  SOURCES sort_key_test.cpp extract_test.cpp lambert_test.cpp culling_test.cpp sort_state_test.cpp cli_test.cpp
          mesh_clusters_test.cpp mesh_lods_test.cpp surface_pipelines_test.cpp batching_cli_test.cpp
          render_test_support.cpp
  DEPS specula_render specula_test_support fmt::fmt nlohmann_json::nlohmann_json)
if(TARGET specula)
  add_dependencies(test_render specula)
endif()

# Frame times of --sort none against --sort state on scenes/gallery.json (ctest -L benchmark).
specula_test(render_benchmark SOURCES sort_benchmark.cpp render_test_support.cpp DEPS specula_render fmt::fmt LABELS benchmark)

# The generator of scenes/assets (a tool, built with the tests that check its output).
add_subdirectory(${PROJECT_SOURCE_DIR}/tools/scene_generator ${PROJECT_BINARY_DIR}/tools/scene_generator)

# Each further test binary of tests/render (probes, conversion, ...) is declared in its own
# NAME.cmake next to its sources.
file(GLOB render_test_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${render_test_parts})
  include(${part})
endforeach()
