specula_module(ecs
  SOURCES entity_allocator.cpp component_type.cpp component_column.cpp ecs_error.cpp world.cpp)
