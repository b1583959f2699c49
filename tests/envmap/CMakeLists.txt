specula_test(envmap_tests
  SOURCES mapping_test.cpp sweep_test.cpp sampling_test.cpp stats_test.cpp resample_test.cpp view_dependence_test.cpp cli_test.cpp
  DEPS specula::envmap specula_test_support nlohmann_json::nlohmann_json)

# GLSL twin and cube seams on the GPU (lavapipe in CI): tests/envmap/*gpu*, shaders/tests/envmap_*.comp.
specula_test(test_envmap_gpu
  SOURCES glsl_twin_gpu_test.cpp cube_seams_gpu_test.cpp
  DEPS specula_envmap specula_gpu)
