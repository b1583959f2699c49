specula_test(atlas_tests
  SOURCES packing_checker.cpp page_composer_test.cpp maxrects_test.cpp skyline_test.cpp peer_test.cpp seeded_sets_test.cpp cli_test.cpp
  DEPS specula::atlas specula_test_support nlohmann_json::nlohmann_json)
add_dependencies(atlas_tests specula)
