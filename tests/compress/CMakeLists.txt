# engine/compress: decoders against the spec's formulas and libsquish's decoder; the BC1
# least-squares step against a brute force over every code pair; the lane BC1 encoder against
# the scalar one, block for block; encoders on real images against block means and the stb_dxt peer; the nvtt peer against block means and
# libsquish; punch-through alpha, partial edge blocks; DDS files read back by OpenImageIO; the
# `specula compress` and `bench-compress` commands.
specula_test(test_compress
  SOURCES decoder_test.cpp bc7_test.cpp block_test.cpp bc1_fit_test.cpp bc1_lanes_test.cpp encoder_test.cpp nvtt_peer_test.cpp dds_test.cpp
          test_images.cpp
  DEPS specula_compress specula_compress_peers OpenImageIO::OpenImageIO)

specula_test(test_compress_cli
  SOURCES compress_cli_test.cpp test_images.cpp
  DEPS specula_compress specula_test_support nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(test_compress_cli specula)

# The race of docs/compression.md: every encoder on the default image set (about two minutes;
# label benchmark, so CI and the default ctest preset leave it out).
add_test(NAME BenchCompress.DefaultImages COMMAND specula bench-compress --json)
set_tests_properties(BenchCompress.DefaultImages PROPERTIES LABELS benchmark TIMEOUT 900)

# DDS files through the GPU: uploaded blocks read back unchanged (Vulkan, validation layer on).
specula_test(test_compress_gpu SOURCES dds_gpu_test.cpp bc7_gpu_test.cpp odd_size_gpu_test.cpp DEPS specula_compress specula_gpu)

# The engine's per-texture encoding: auto's choices on each side of its rule (TextureEncoding.*).
specula_test(test_texture_encoding SOURCES texture_encoding_test.cpp atlas_blocks_test.cpp DEPS specula_compress specula_compress_peers specula::atlas)
