specula_test(test_cli
  SOURCES formats_cli_test.cpp demo_cli_test.cpp
  DEPS specula_gpu specula_core specula_test_support nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(test_cli specula)

# cmake --install into a prefix that is then moved (install_test.cpp): the installed binary finds
# its shaders and scenes from where it lies.
specula_test(test_install SOURCES install_test.cpp
  DEPS specula_test_support OpenImageIO::OpenImageIO)
target_compile_definitions(test_install PRIVATE SPECULA_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(test_install specula)

# The Containerfile's image, built and run with podman or docker (container_test.cpp); label
# `container`, left out of the presets: the build takes many minutes.
specula_test(test_container SOURCES container_test.cpp
  DEPS specula_test_support OpenImageIO::OpenImageIO LABELS container TIMEOUT 5400)
add_dependencies(test_container specula)

# Every generated block of docs/ names the command that produces it and is well formed
# (tools/docs-figures.sh --check; `bash tools/docs-figures.sh` regenerates them).
add_test(NAME DocsFigures.EveryBlockNamesItsCommand COMMAND bash ${PROJECT_SOURCE_DIR}/tools/docs-figures.sh --check)
set_tests_properties(DocsFigures.EveryBlockNamesItsCommand PROPERTIES LABELS unit)
