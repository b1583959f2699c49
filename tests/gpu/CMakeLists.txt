specula_test(test_gpu
  SOURCES triangle_test.cpp
  DEPS specula_gpu)
