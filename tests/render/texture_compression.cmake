# Textures compressed at load (docs/compression.md, "In the engine"): the on-disk cache counted by
# encoder calls (TextureCache.*), compressed frames against uncompressed ones under the validation
# layer (CompressedFrame.*), and `specula profile --texture-compression` (TextureCompressionCli.*).
specula_test(test_texture_compression
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/texture_cache_test.cpp ${CMAKE_CURRENT_LIST_DIR}/compressed_frame_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/texture_compression_cli_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render specula_test_support nlohmann_json::nlohmann_json fmt::fmt)
if(TARGET specula)
  add_dependencies(test_texture_compression specula)
endif()
