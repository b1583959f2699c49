specula_test(envmap_tests
  SOURCES mapping_test.cpp sweep_test.cpp sampling_test.cpp stats_test.cpp resample_test.cpp view_dependence_test.cpp cli_test.cpp
  DEPS specula::envmap nlohmann_json::nlohmann_json)
