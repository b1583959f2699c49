specula_module(atlas
  SOURCES tile_grid.cpp page_search.cpp placed_tiles.cpp maxrects_bin.cpp maxrects.cpp skyline_bin.cpp skyline.cpp
          stb_rect_pack_peer.cpp seeded_sets.cpp rect_list_file.cpp occupancy_bench.cpp
          page_composer.cpp live_pages.cpp
  DEPS specula::core stb::stb)
