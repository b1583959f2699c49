specula_test(test_gpu
  SOURCES triangle_test.cpp shader_compiler_test.cpp cube_multiview_test.cpp
  DEPS specula_gpu)
