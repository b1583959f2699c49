specula_test(ecs_tests
  SOURCES entity_test.cpp world_test.cpp query_test.cpp change_tick_test.cpp commands_test.cpp
          resource_test.cpp docs_example_test.cpp
  DEPS specula::ecs)

# Not run by CI (label benchmark): ctest --test-dir build/<dir> -L benchmark -V, or run the binary.
specula_test(ecs_benchmark
  SOURCES ecs_benchmark.cpp
  DEPS specula::ecs
  LABELS benchmark)
