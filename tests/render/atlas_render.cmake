# Batched rendering with atlas pages (RenderAtlas.*, docs/atlases.md): the atlas frame against the
# same frame with separate textures (OpenImageIO's comparison), bleeding without gutters and gone
# with them, and the state changes batching saves (the GPU layer's counters).
specula_test(test_atlas_render
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/atlas_render_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render OpenImageIO::OpenImageIO fmt::fmt)
