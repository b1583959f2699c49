#include "compress/bc_format.h"

namespace specula::compress {

std::string_view format_name(Format f) {
  switch (f) {
    case Format::Bc1: return "bc1";
    case Format::Bc3: return "bc3";
    case Format::Bc4: return "bc4";
    case Format::Bc5: return "bc5";
    case Format::Bc7: return "bc7";
  }
  return "?";
}

std::string_view quality_name(Quality q) {
  switch (q) {
    case Quality::Fast: return "fast";
    case Quality::Normal: return "normal";
    case Quality::Best: return "best";
  }
  return "?";
}

std::optional<Format> parse_format(std::string_view name) {
  for (Format f : {Format::Bc1, Format::Bc3, Format::Bc4, Format::Bc5, Format::Bc7})
    if (format_name(f) == name) return f;
  return std::nullopt;
}

std::optional<Quality> parse_quality(std::string_view name) {
  for (Quality q : {Quality::Fast, Quality::Normal, Quality::Best})
    if (quality_name(q) == name) return q;
  return std::nullopt;
}

}  // namespace specula::compress
