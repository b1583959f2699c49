#include "compress/texture_cache.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/content_hash.h"

namespace specula::compress {

namespace {

constexpr std::string_view kMagic = "SPTEXBC\n";

template <class T>
void put(std::vector<uint8_t>& out, T value) {
  const auto* p = reinterpret_cast<const uint8_t*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  bool get(T& value) {
    if (bytes_.size() - at_ < sizeof(T)) return false;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool get_bytes(size_t n, std::string_view& out) {
    if (bytes_.size() - at_ < n) return false;
    out = bytes_.substr(at_, n);
    at_ += n;
    return true;
  }
  size_t at() const { return at_; }

 private:
  std::string_view bytes_;
  size_t at_ = 0;
};

}  // namespace

uint64_t texture_cache_key(const std::vector<Rgba8Image>& mips, TextureRole role, const TextureRequest& request) {
  std::string what = fmt::format("v{} role {} format {} budget {} quality {} levels {}", kTextureEncoderVersion, int(role),
                                 request.format ? std::string(format_name(*request.format)) : "auto", request.psnr_db,
                                 quality_name(request.quality), mips.size());
  for (const Rgba8Image& level : mips) {
    const std::string_view texels(reinterpret_cast<const char*>(level.texels.data()), level.texels.size());
    what += fmt::format(" {}x{}:{:016x}", level.width, level.height, content_hash(texels));
  }
  return content_hash(what);
}

std::vector<uint8_t> serialize_encoded_texture(const EncodedTexture& t) {
  std::vector<uint8_t> out;
  for (const char c : kMagic) out.push_back(uint8_t(c));
  put<uint32_t>(out, kTextureEncoderVersion);
  put<int32_t>(out, t.format ? int32_t(*t.format) : -1);
  put<uint8_t>(out, t.punch_through_alpha ? 1 : 0);
  put<double>(out, t.psnr_db);
  put<uint32_t>(out, uint32_t(t.note.size()));
  out.insert(out.end(), t.note.begin(), t.note.end());
  put<uint32_t>(out, uint32_t(t.levels.size()));
  for (const auto& level : t.levels) {
    put<uint64_t>(out, level.size());
    out.insert(out.end(), level.begin(), level.end());
  }
  put<uint64_t>(out, content_hash({reinterpret_cast<const char*>(out.data()), out.size()}));
  return out;
}

std::optional<EncodedTexture> parse_encoded_texture(std::string_view bytes) {
  if (bytes.size() < kMagic.size() + sizeof(uint64_t)) return std::nullopt;
  const std::string_view body = bytes.substr(0, bytes.size() - sizeof(uint64_t));
  uint64_t checksum = 0;
  std::memcpy(&checksum, bytes.data() + body.size(), sizeof(checksum));
  if (checksum != content_hash(body) || !body.starts_with(kMagic)) return std::nullopt;
  Reader r(body.substr(kMagic.size()));
  uint32_t version = 0, note_size = 0, level_count = 0;
  int32_t format = 0;
  uint8_t punch = 0;
  EncodedTexture t;
  std::string_view note;
  if (!r.get(version) || version != kTextureEncoderVersion || !r.get(format) || format < -1 ||
      format > int32_t(Format::Bc7) || !r.get(punch) || !r.get(t.psnr_db) || !r.get(note_size) ||
      !r.get_bytes(note_size, note) || !r.get(level_count))
    return std::nullopt;
  if (format >= 0) t.format = Format(format);
  t.punch_through_alpha = punch != 0;
  t.note = std::string(note);
  for (uint32_t i = 0; i < level_count; ++i) {
    uint64_t size = 0;
    std::string_view data;
    if (!r.get(size) || !r.get_bytes(size_t(size), data)) return std::nullopt;
    t.levels.emplace_back(data.begin(), data.end());
  }
  if (r.at() != body.size() - kMagic.size()) return std::nullopt;
  return t;
}

std::filesystem::path TextureCache::file(uint64_t key) const { return folder_ / fmt::format("{:016x}.sptex", key); }

std::optional<EncodedTexture> TextureCache::read(uint64_t key, size_t levels) const {
  std::ifstream in(file(key), std::ios::binary);
  if (!in) return std::nullopt;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::optional<EncodedTexture> t = parse_encoded_texture(bytes);
  if (t && t->format && t->levels.size() != levels) return std::nullopt;
  return t;
}

bool TextureCache::write(uint64_t key, const EncodedTexture& texture) const {
  std::error_code error;
  std::filesystem::create_directories(folder_, error);
  if (error) return false;
  const std::vector<uint8_t> bytes = serialize_encoded_texture(texture);
  try {
    write_atomically(file(key), [&](const std::filesystem::path& temp) {
      std::ofstream out(temp, std::ios::binary);
      out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
      if (!out.flush()) throw std::runtime_error("cannot write " + temp.string());
    });
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

}  // namespace specula::compress
