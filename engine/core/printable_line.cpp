#include "core/printable_line.h"

#include <fmt/format.h>

#include <algorithm>

namespace specula {

std::size_t utf8_sequence_length(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned min_second = 0x80, max_second = 0xBF;  // the second byte's range excludes overlongs and surrogates
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) min_second = 0xA0;
    if (lead == 0xED) max_second = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) min_second = 0x90;
    if (lead == 0xF4) max_second = 0x8F;
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  if (byte(at + 1) < min_second || byte(at + 1) > max_second) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if ((byte(at + i) & 0xC0) != 0x80) return 0;
  return length;
}

std::string printable_line(std::string_view text, std::size_t max_bytes) {
  constexpr std::string_view kCut = "...";
  std::string out;
  out.reserve(std::min(text.size(), max_bytes) + 4);
  std::size_t fits_with_cut = 0;  // the length of `out` at the last piece boundary within max_bytes - 3
  for (std::size_t at = 0; at < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[at]);
    std::string piece;
    std::size_t step = 1;
    if (c == '\n' || c == '\r' || c == '\t') {
      piece = " ";
    } else if (c < 0x20 || c == 0x7F) {
      piece = fmt::format("\\x{:02X}", c);
    } else if (const std::size_t length = utf8_sequence_length(text, at); length > 0) {
      piece = std::string(text.substr(at, length));
      step = length;
    } else {
      piece = fmt::format("\\x{:02X}", c);
    }
    if (out.size() + piece.size() <= max_bytes - kCut.size()) fits_with_cut = out.size() + piece.size();
    out += piece;
    at += step;
    if (out.size() > max_bytes) {  // it will not fit: cut at the last piece that leaves room for "..."
      out.resize(fits_with_cut);
      return out + std::string(kCut);
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace specula
