# Textures compressed at load (docs/compression.md, "In the engine"): the on-disk cache counted by
# encoder calls (TextureCache.*), and compressed frames against uncompressed ones under the
# validation layer (CompressedFrame.*).
specula_test(test_texture_compression
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/texture_cache_test.cpp ${CMAKE_CURRENT_LIST_DIR}/compressed_frame_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render fmt::fmt)
