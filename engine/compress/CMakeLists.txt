# Block texture compression (BC1-BC5, BC7) on the CPU, DDS files. No GPU: engine/gpu uploads the blocks.
specula_module(compress
  SOURCES bc_format.cpp block_decoder.cpp bc7_tables.cpp bc7_decoder.cpp bc7_encoder.cpp bc1_tables.cpp bc1_fit.cpp bc1_encoder.cpp bc1_lanes.cpp bc4_encoder.cpp
          rgba8_image.cpp image_codec.cpp image_error.cpp image_set.cpp dds.cpp mip_chain.cpp auto_format.cpp
          texture_encoding.cpp texture_cache.cpp
  DEPS specula::core OpenImageIO::OpenImageIO TBB::tbb fmt::fmt)
# The lane encoder must round each float as the scalar BC1 encoder does: no fused multiply-adds in
# its AVX-512/AVX2 clones (bc1_lanes.cpp).
set_source_files_properties(bc1_lanes.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

# The peers we measure against (bench-compress, tests): libsquish and stb_dxt. Kept out of
# specula_compress so the engine never links them. stb_dxt.h is C compiled as C++ without our warnings.
add_library(specula_compress_peers STATIC peer_encoders.cpp stb_dxt_peer.cpp nvtt_peer.cpp)
target_link_libraries(specula_compress_peers PUBLIC specula_compress PRIVATE squish::squish specula_warnings ${CMAKE_DL_LIBS})
# nvtt is loaded at run time from a module of its own (nvtt_shim.cpp says why); the peers only
# need its header for the enum values.
add_library(specula_nvtt_shim MODULE nvtt_shim.cpp)
target_link_libraries(specula_nvtt_shim PRIVATE nvtt::nvtt specula_warnings)
target_include_directories(specula_compress_peers PRIVATE $<TARGET_PROPERTY:nvtt::nvtt,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(specula_compress_peers PRIVATE SPECULA_NVTT_SHIM_PATH="$<TARGET_FILE:specula_nvtt_shim>")
add_dependencies(specula_compress_peers specula_nvtt_shim)
set_source_files_properties(stb_dxt_peer.cpp PROPERTIES COMPILE_OPTIONS "-w")
