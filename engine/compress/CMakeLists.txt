# Block texture compression (BC1-BC5) on the CPU, DDS files. No GPU: engine/gpu uploads the blocks.
specula_module(compress
  SOURCES bc_format.cpp block_decoder.cpp bc1_tables.cpp bc1_fit.cpp bc1_encoder.cpp bc4_encoder.cpp
          rgba8_image.cpp image_codec.cpp image_error.cpp image_set.cpp dds.cpp mip_chain.cpp auto_format.cpp
  DEPS specula::core OpenImageIO::OpenImageIO TBB::tbb fmt::fmt)

# The peers we measure against (bench-compress, tests): libsquish and stb_dxt. Kept out of
# specula_compress so the engine never links them. stb_dxt.h is C compiled as C++ without our warnings.
add_library(specula_compress_peers STATIC peer_encoders.cpp stb_dxt_peer.cpp)
target_link_libraries(specula_compress_peers PUBLIC specula_compress PRIVATE squish::squish specula_warnings)
set_source_files_properties(stb_dxt_peer.cpp PROPERTIES COMPILE_OPTIONS "-w")
