specula_test(test_cli
  SOURCES formats_cli_test.cpp demo_cli_test.cpp
  DEPS specula_gpu specula_core specula_test_support nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(test_cli specula)
