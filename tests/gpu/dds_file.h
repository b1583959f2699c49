#pragma once
// Writes a minimal DDS file (DX9 header, FourCC DXT1/DXT5, one mip) around raw BC blocks, so an
// independent decoder (OpenImageIO's DDS reader) can decode the same blocks the GPU samples.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace specula::gpu::testing {

inline void write_dds(const std::filesystem::path& path, uint32_t width, uint32_t height, const char fourcc[4],
                      const std::vector<uint8_t>& blocks) {
  uint32_t header[31] = {};
  header[0] = 124;                                   // dwSize
  header[1] = 0x1 | 0x2 | 0x4 | 0x1000 | 0x80000;    // CAPS | HEIGHT | WIDTH | PIXELFORMAT | LINEARSIZE
  header[2] = height;
  header[3] = width;
  header[4] = uint32_t(blocks.size());               // dwPitchOrLinearSize
  header[18] = 32;                                   // ddspf.dwSize
  header[19] = 0x4;                                  // DDPF_FOURCC
  std::memcpy(&header[20], fourcc, 4);               // ddspf.dwFourCC
  header[26] = 0x1000;                               // DDSCAPS_TEXTURE
  std::ofstream out(path, std::ios::binary);
  out.write("DDS ", 4);
  out.write(reinterpret_cast<const char*>(header), sizeof(header));
  out.write(reinterpret_cast<const char*>(blocks.data()), std::streamsize(blocks.size()));
}

}  // namespace specula::gpu::testing
