#include "profile/evaluation_manifest.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/content_hash.h"
#include "core/error.h"
#include "core/whole_file.h"

namespace specula::profile {

std::string evaluation_manifest(const EvaluationOptions& o) {
  const std::string bytes = read_whole_file(o.scene);
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(o.scene, ec);
  nlohmann::ordered_json m;
  m["version"] = 1;
  // The canonical path too: the same bytes elsewhere may name other assets.
  m["scene"] = (ec ? o.scene : canonical).string();
  m["scene_fnv1a64"] = fmt::format("{:016x}", content_hash(bytes));
  m["frame"] = o.frame;
  m["width"] = o.width;
  m["height"] = o.height;
  m["sizes"] = o.sizes;
  nlohmann::json methods = nlohmann::json::array();
  for (const ProbeMethod& method : o.methods) methods.push_back(method.name);
  m["methods"] = methods;
  m["parallax"] = o.parallax;
  m["turn_degrees"] = o.turn_degrees;
  m["reference_spp"] = o.reference_spp;
  m["msaa"] = o.render.msaa;
  m["render"] = render_settings(o.render);
  if (!o.roughness.empty()) m["roughness"] = o.roughness;
  m["bake_spp"] = o.bake_spp;
  m["update_repeats"] = o.update_repeats;
  m["frames"] = !o.frames_dir.empty();
  return m.dump(2) + "\n";
}

bool manifest_matches(const std::filesystem::path& dir, const std::string& manifest) {
  std::ifstream in(dir / kManifestName, std::ios::binary);
  if (!in) return false;
  const nlohmann::json on_disk = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return !on_disk.is_discarded() && on_disk == nlohmann::json::parse(manifest);
}

void write_manifest(const std::filesystem::path& dir, const std::string& manifest) {
  write_text_atomically(dir / kManifestName, manifest);
}

void remove_manifest(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::remove(dir / kManifestName, ec);
  if (ec) throw InputError((dir / kManifestName).string(), "cannot remove the old manifest: " + ec.message());
}

}  // namespace specula::profile
