#include "compress/nvtt_peer.h"

#include <dlfcn.h>
#include <nvtt/nvtt.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace specula::compress::nvtt_peer {

namespace {

using CompressFunction = long (*)(const uint8_t*, int, int, int, int, uint8_t*, size_t, const char**);

// nvtt_shim.cpp says why nvtt lives in a module of its own. Loaded on first use only: the
// sanitizer presets cannot load RTLD_DEEPBIND modules, and only bench-compress races nvtt.
CompressFunction shim() {
  static std::once_flag once;
  static CompressFunction function = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    void* module = dlopen(SPECULA_NVTT_SHIM_PATH, RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
    if (!module) {
      failure = dlerror();
      return;
    }
    function = reinterpret_cast<CompressFunction>(dlsym(module, "specula_nvtt_compress"));
    if (!function) failure = "specula_nvtt_compress not found in " SPECULA_NVTT_SHIM_PATH;
  });
  if (!function) throw std::runtime_error("nvtt peer: " + failure);
  return function;
}

nvtt::Format nvtt_format(Format f) {
  switch (f) {
    case Format::Bc1: return nvtt::Format_BC1;
    case Format::Bc3: return nvtt::Format_BC3;
    case Format::Bc4: return nvtt::Format_BC4;
    case Format::Bc5: return nvtt::Format_BC5;
    case Format::Bc7: break;
  }
  throw std::logic_error("nvtt_peer: no nvtt format");
}

nvtt::Quality nvtt_quality(const std::string& name) {
  if (name == "fastest") return nvtt::Quality_Fastest;
  if (name == "normal") return nvtt::Quality_Normal;
  if (name == "production") return nvtt::Quality_Production;
  if (name == "highest") return nvtt::Quality_Highest;
  throw std::invalid_argument("nvtt_peer: unknown quality " + name);
}

// Whole blocks, edges repeated, BGRA as nvtt reads it. BC1 is raced on colour (alpha 255); nvtt's
// BC4 encodes the alpha channel, so red goes there; its BC5 takes red and green as they are.
std::vector<uint8_t> padded_bgra(const Rgba8Image& image, Format format, int width, int height) {
  std::vector<uint8_t> bgra(size_t(width) * size_t(height) * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const uint8_t* s = image.at(std::min(x, image.width - 1), std::min(y, image.height - 1));
      uint8_t* d = bgra.data() + (size_t(y) * size_t(width) + size_t(x)) * 4;
      d[0] = s[2], d[1] = s[1], d[2] = s[0];
      d[3] = format == Format::Bc1 ? 255 : format == Format::Bc4 ? s[0] : s[3];
    }
  return bgra;
}

}  // namespace

// "production" is left out: in nvtt 2.0.8 it took the same path as "normal" (the same PSNR in a
// bench-compress run on one image, every format).
std::vector<std::string> quality_names(Format format) {
#if defined(__SANITIZE_ADDRESS__)
  (void)format;
  return {};
#endif
  if (format == Format::Bc7) return {};
  if (format == Format::Bc1 || format == Format::Bc3) return {"fastest"};
  return {"fastest", "normal", "highest"};
}

std::vector<uint8_t> compress(const Rgba8Image& image, Format format, const std::string& quality) {
  const int width = blocks_along(image.width) * kBlockSide, height = blocks_along(image.height) * kBlockSide;
  const std::vector<uint8_t> bgra = padded_bgra(image, format, width, height);
  std::vector<uint8_t> blocks(compressed_size(format, image.width, image.height));
  const char* error = nullptr;
  const long written = shim()(bgra.data(), width, height, int(nvtt_format(format)), int(nvtt_quality(quality)),
                              blocks.data(), blocks.size(), &error);
  if (written < 0) throw std::runtime_error(std::string("nvtt: ") + error);
  if (size_t(written) != blocks.size()) throw std::runtime_error("nvtt: unexpected output size");
  return blocks;
}

}  // namespace specula::compress::nvtt_peer
