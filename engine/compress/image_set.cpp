#include "compress/image_set.h"

#include <algorithm>
#include <set>
#include <string_view>

namespace specula::compress {

namespace {

std::vector<std::filesystem::path> files_in(const std::filesystem::path& dir, bool recursive,
                                            const std::vector<std::string>& extensions) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  const auto take = [&](const std::filesystem::directory_entry& e) {
    if (!e.is_regular_file()) return;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) out.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec)) take(e);
  else
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) take(e);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::filesystem::path> default_image_paths() {
  const std::filesystem::path studiolights = "/usr/share/blender/datafiles/studiolights";
  const std::vector<std::filesystem::path> groups[] = {files_in(studiolights / "matcap", false, {".exr"}),
                                                       files_in(studiolights / "world", false, {".exr"}),
                                                       files_in("/usr/share/assimp/models", true, {".jpg", ".jpeg", ".png"})};
  std::vector<std::filesystem::path> paths;
  for (size_t i = 0;; ++i) {
    bool any = false;
    for (const auto& group : groups)
      if (i < group.size()) paths.push_back(group[i]), any = true;
    if (!any) return paths;
  }
}

std::vector<NamedImage> load_distinct_images(const std::vector<std::filesystem::path>& paths, size_t max_images,
                                             const std::function<void(size_t, size_t)>& on_loaded, double max_megapixels) {
  std::vector<NamedImage> images;
  std::set<size_t> seen;
  double megapixels = 0;
  for (size_t i = 0; i < paths.size() && (max_images == 0 || images.size() < max_images); ++i) {
    Rgba8Image image = load_rgba8(paths[i]);
    const double size = double(image.width) * image.height / 1e6;
    if (max_megapixels > 0 && !images.empty() && megapixels + size > max_megapixels) break;
    const std::string_view bytes(reinterpret_cast<const char*>(image.texels.data()), image.texels.size());
    const size_t key = std::hash<std::string_view>{}(bytes) ^ (size_t(image.width) << 40) ^ size_t(image.height);
    if (seen.insert(key).second) {
      megapixels += size;
      images.push_back({paths[i].string(), std::move(image)});
    }
    if (on_loaded) on_loaded(i + 1, paths.size());
  }
  return images;
}

}  // namespace specula::compress
