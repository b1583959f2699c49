// The one entry point of the nvtt peer, built as a loadable module (nvtt_peer.cpp dlopens it).
// Debian's libnvtt carries its own copy of libsquish's classes and exports them under the same
// names as libsquish.so, which specula_compress_peers also links: linked together, nvtt's calls
// bind to libsquish 1.15's differently laid out classes and crash. Loaded with RTLD_DEEPBIND, this
// module and libnvtt resolve their symbols in their own scope first.
#include <nvtt/nvtt.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace {

struct Collector final : nvtt::OutputHandler {
  uint8_t* out;
  size_t capacity, size = 0;
  Collector(uint8_t* o, size_t c) : out(o), capacity(c) {}
  void beginImage(int, int, int, int, int, int) override {}
  bool writeData(const void* data, int bytes) override {
    if (bytes < 0 || size + size_t(bytes) > capacity) return false;
    std::memcpy(out + size, data, size_t(bytes));
    size += size_t(bytes);
    return true;
  }
};

struct Errors final : nvtt::ErrorHandler {
  const char* message = nullptr;
  void error(nvtt::Error e) override { message = nvtt::errorString(e); }
};

}  // namespace

// `bgra`: width x height texels, both multiples of 4. `format`, `quality`: nvtt::Format and
// nvtt::Quality values. Returns the bytes written to `out` (at most `capacity`), or -1 with
// `*error` set.
extern "C" __attribute__((visibility("default"))) long specula_nvtt_compress(const uint8_t* bgra, int width, int height,
                                                                            int format, int quality, uint8_t* out,
                                                                            size_t capacity, const char** error) {
  nvtt::InputOptions input;
  input.setTextureLayout(nvtt::TextureType_2D, width, height);
  input.setMipmapData(bgra, width, height);
  input.setMipmapGeneration(false);
  input.setAlphaMode(nvtt::AlphaMode_None);
  nvtt::CompressionOptions compression;
  compression.setFormat(nvtt::Format(format));
  compression.setQuality(nvtt::Quality(quality));
  Collector collector(out, capacity);
  Errors errors;
  nvtt::OutputOptions output;
  output.setOutputHeader(false);
  output.setOutputHandler(&collector);
  output.setErrorHandler(&errors);
  if (!nvtt::Compressor().process(input, compression, output) || errors.message) {
    *error = errors.message ? errors.message : "compression failed";
    return -1;
  }
  return long(collector.size);
}
