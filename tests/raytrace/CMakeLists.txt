specula_test(test_raytrace
  SOURCES test_scenes.cpp lambert_test.cpp mirror_test.cpp bake_test.cpp texture_lod_test.cpp
          scene_update_test.cpp determinism_test.cpp
  DEPS specula_raytrace)
