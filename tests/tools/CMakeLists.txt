specula_test(test_cli
  SOURCES formats_cli_test.cpp demo_cli_test.cpp
  DEPS specula_gpu specula_core specula_test_support nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(test_cli specula)

# Every generated block of docs/ names the command that produces it and is well formed
# (tools/docs-figures.sh --check; `bash tools/docs-figures.sh` regenerates them).
add_test(NAME DocsFigures.EveryBlockNamesItsCommand COMMAND bash ${PROJECT_SOURCE_DIR}/tools/docs-figures.sh --check)
set_tests_properties(DocsFigures.EveryBlockNamesItsCommand PROPERTIES LABELS unit)
