#include "envmap/envmap_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

#include "core/error.h"

namespace specula::envmap {

namespace {

constexpr std::array<const char*, 6> kFaceSuffix = {"_px", "_nx", "_py", "_ny", "_pz", "_nz"};
// Horizontal cross cells (column, row) of faces +x,-x,+y,-y,+z,-z.
constexpr std::array<std::array<int, 2>, 6> kCrossCell = {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}};

bool is_hdr(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr" || ext == ".hdr";
}

Image crop(const Image& image, int x0, int y0, int w, int h) {
  Image out(w, h, image.channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      std::copy_n(image.at(x0 + x, y0 + y), image.channels, out.at(x, y));
  return out;
}

void paste(Image& target, const Image& image, int x0, int y0) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) std::copy_n(image.at(x, y), image.channels, target.at(x0 + x, y0 + y));
}

void check_same_size(const std::filesystem::path& where, const std::vector<Image>& layers) {
  for (const Image& l : layers)
    if (l.width != layers[0].width || l.height != layers[0].height || l.channels != layers[0].channels)
      throw InputError(where.string(), fmt::format("layers differ in size: {}x{}x{} and {}x{}x{}", l.width, l.height,
                                                   l.channels, layers[0].width, layers[0].height, layers[0].channels));
}

std::vector<Image> load_layers(const std::filesystem::path& path, Mapping mapping) {
  const int layers = layer_count(mapping);
  if (layers == 1) return {load_image(path)};
  if (mapping == Mapping::Cube && !std::filesystem::exists(path)) {
    std::vector<Image> faces;
    for (int f = 0; f < 6; ++f) {
      const auto face_path = cube_face_path(path, f);
      if (!std::filesystem::exists(face_path))
        throw InputError(path.string(), fmt::format("no such file, nor cube face {}", face_path.string()));
      faces.push_back(load_image(face_path));
    }
    return faces;
  }
  if (count_subimages(path) >= layers) {
    std::vector<Image> out;
    for (int l = 0; l < layers; ++l) out.push_back(load_image(path, l));
    return out;
  }
  const Image image = load_image(path);
  if (mapping == Mapping::DualParaboloid) {
    if (image.width != 2 * image.height)
      throw InputError(path.string(), fmt::format("a dual-paraboloid map is 2N×N (front, back), not {}x{}",
                                                  image.width, image.height));
    return {crop(image, 0, 0, image.height, image.height), crop(image, image.height, 0, image.height, image.height)};
  }
  if (image.width * 3 != image.height * 4 || image.width % 4 != 0)
    throw InputError(path.string(), fmt::format("a cube map is a 4:3 horizontal cross, 6 subimages or six _px.. "
                                                "files; this is one {}x{} image", image.width, image.height));
  const int n = image.width / 4;
  std::vector<Image> faces;
  for (const auto& cell : kCrossCell) faces.push_back(crop(image, cell[0] * n, cell[1] * n, n, n));
  return faces;
}

}  // namespace

std::filesystem::path cube_face_path(const std::filesystem::path& path, int face) {
  auto p = path;
  p.replace_filename(path.stem().string() + kFaceSuffix[size_t(face)] + path.extension().string());
  return p;
}

EnvMap load_envmap(const std::filesystem::path& path, Mapping mapping) {
  EnvMap map;
  map.mapping = mapping;
  map.layers = load_layers(path, mapping);
  check_same_size(path, map.layers);
  return map;
}

void save_envmap(const std::filesystem::path& path, const EnvMap& map, std::optional<CubeLayout> layout) {
  const Encoding encoding = is_hdr(path) ? Encoding::Linear : Encoding::Srgb;
  if (map.layers.size() == 1) return save_image(path, map.layers[0], encoding);
  if (map.mapping == Mapping::DualParaboloid) {
    if (layout == CubeLayout::Subimages) return save_subimages(path, map.layers);
    Image both(2 * map.width(), map.height(), map.channels());
    paste(both, map.layers[0], 0, 0);
    paste(both, map.layers[1], map.width(), 0);
    return save_image(path, both, encoding);
  }
  const CubeLayout chosen = layout.value_or(is_hdr(path) && path.extension() == ".exr" ? CubeLayout::Subimages
                                                                                        : CubeLayout::HorizontalCross);
  switch (chosen) {
    case CubeLayout::Subimages: return save_subimages(path, map.layers);
    case CubeLayout::SixFiles:
      for (int f = 0; f < 6; ++f) save_image(cube_face_path(path, f), map.layers[size_t(f)], encoding);
      return;
    case CubeLayout::HorizontalCross: {
      const int n = map.width();
      Image cross(4 * n, 3 * n, map.channels());
      for (int f = 0; f < 6; ++f) paste(cross, map.layers[size_t(f)], kCrossCell[size_t(f)][0] * n, kCrossCell[size_t(f)][1] * n);
      return save_image(path, cross, encoding);
    }
  }
}

}  // namespace specula::envmap
