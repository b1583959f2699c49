// libFuzzer target: the DDS reader (engine/compress/dds.h), both headers, then a decode of every
// surface it accepted and a write back, which must read again.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "compress/dds.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace specula::compress;
  try {
    const DdsTexture texture = decode_dds(std::span(data, size), "fuzz.dds");
    const std::vector<uint8_t> written = encode_dds(texture);
    decode_dds(written, "fuzz rewritten.dds");
  } catch (const specula::InputError&) {
  }
  return 0;
}
