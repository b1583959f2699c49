# Shader variants (render/shader_variant.h, names RenderShaderVariants*): the images of the
# specialized pipelines equal the uber-shader's on every scene that uses a feature, and the
# pipelines made are those of the feature sets the frame draws.
specula_test(test_shader_variants
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/shader_variants_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render fmt::fmt)
