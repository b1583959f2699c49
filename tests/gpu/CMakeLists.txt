specula_test(test_gpu
  SOURCES triangle_test.cpp shader_compiler_test.cpp cube_multiview_test.cpp bc_upload_test.cpp validation_rules_test.cpp counters_test.cpp specialization_test.cpp texture_copy_test.cpp
  DEPS specula_gpu specula_test_support OpenImageIO::OpenImageIO)
