#include "viewer/probe_edits.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "scene/scene_file_names.h"

namespace specula::viewer {
namespace {

template <class T>
bool parse_whole(std::string_view text, T& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

template <size_t N>
std::string joined(const std::array<std::string_view, N>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

template <class Enum, size_t N>
Enum parse_name(const std::array<std::string_view, N>& names, std::string_view key, std::string_view value) {
  for (size_t i = 0; i < N; ++i)
    if (names[i] == value) return Enum(i);
  throw std::invalid_argument(fmt::format("{} takes {}, found '{}'", key, joined(names), value));
}

}  // namespace

bool ProbeEdit::empty() const {
  return !mapping && !size && !update && !render && !parallax && !psnr_db && !auto_mapping && !auto_size;
}

const std::vector<std::string_view>& probe_edit_keys() {
  static const std::vector<std::string_view> keys = {"mapping", "size", "update", "parallax", "render", "psnr_db"};
  return keys;
}

bool is_probe_edit_key(std::string_view key) {
  const std::vector<std::string_view>& keys = probe_edit_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

std::string unknown_key_message(std::string_view key) {
  std::string keys;
  for (std::string_view k : probe_edit_keys()) keys += (keys.empty() ? "" : ", ") + std::string(k);
  return fmt::format("unknown probe key '{}' ({})", key, keys);
}

void set_probe_field(ProbeEdit& edit, std::string_view key, std::string_view value) {
  if (key == "mapping") {
    if (value == "auto") {
      edit.auto_mapping = true;
      return;
    }
    const std::optional<envmap::Mapping> m = envmap::parse_mapping(value);
    if (!m) throw std::invalid_argument(fmt::format("mapping takes auto or {}, found '{}'", envmap::mapping_names(), value));
    edit.mapping = *m;
    edit.auto_mapping = false;
  } else if (key == "size") {
    if (value == "auto") {
      edit.auto_size = true;
      return;
    }
    int size = 0;
    if (!parse_whole(value, size) || size < 1 || size > 4096)
      throw std::invalid_argument(fmt::format("size takes auto or 1..4096, found '{}'", value));
    edit.size = size;
    edit.auto_size = false;
  } else if (key == "update") {
    scene::ProbeUpdatePolicy policy;
    const size_t colon = value.find(':');
    policy.kind = parse_name<scene::ProbeUpdate>(scene::kProbeUpdateNames, key, value.substr(0, colon));
    if (colon != std::string_view::npos) {
      if (policy.kind != scene::ProbeUpdate::TimeSliced ||
          !parse_whole(value.substr(colon + 1), policy.faces_per_frame) || policy.faces_per_frame < 1 ||
          policy.faces_per_frame > 6)
        throw std::invalid_argument(fmt::format("update takes time_sliced:N with N faces a frame in 1..6, found '{}'", value));
    }
    edit.update = policy;
  } else if (key == "parallax") {
    if (value != "on" && value != "off") throw std::invalid_argument(fmt::format("parallax takes on or off, found '{}'", value));
    edit.parallax = value == "on";
  } else if (key == "render") {
    edit.render = parse_name<scene::ProbeRender>(scene::kProbeRenderNames, key, value);
  } else if (key == "psnr_db") {
    double db = 0.0;
    if (value == "none") {
      edit.psnr_db = 0.0;
    } else if (parse_whole(value, db) && db > 0.0 && db <= 100.0) {
      edit.psnr_db = db;
    } else {
      throw std::invalid_argument(fmt::format("psnr_db takes a budget in (0, 100] dB or none, found '{}'", value));
    }
  } else {
    throw std::invalid_argument(unknown_key_message(key));
  }
}

scene::EnvironmentProbe edited_probe(const scene::EnvironmentProbe& file, const ProbeEdit& edit) {
  scene::EnvironmentProbe p = file;
  if (edit.mapping) p.mapping = *edit.mapping;
  if (edit.size) p.size = *edit.size;
  if (edit.update) p.update = *edit.update;
  if (edit.render) p.render = *edit.render;
  if (edit.psnr_db) {
    if (*edit.psnr_db > 0.0) {
      if (!p.quality) p.quality = scene::ProbeQuality{};
      p.quality->psnr_db = *edit.psnr_db;
    } else {
      p.quality.reset();
    }
  }
  if (p.quality && edit.auto_mapping) p.quality->auto_mapping = *edit.auto_mapping;
  if (p.quality && edit.auto_size) p.quality->auto_size = *edit.auto_size;
  const bool auto_mapping = p.quality && p.quality->auto_mapping;
  if (p.render == scene::ProbeRender::Direct && !auto_mapping && p.mapping != envmap::Mapping::DualParaboloid)
    throw std::invalid_argument(fmt::format("render direct applies to dual-paraboloid maps only, not {}",
                                            envmap::mapping_name(p.mapping)));
  return p;
}

frame::ProbeOverride override_of(const std::string& name, const scene::EnvironmentProbe& edited, const ProbeEdit& edit) {
  return {.probe = name, .mapping = edited.mapping, .size = edited.size, .render = edited.render,
          .update = edited.update, .parallax = edit.parallax};
}

}  // namespace specula::viewer
