// specula compress IN -o OUT.dds --format bc1|bc3|bc4|bc5|bc7|auto [--quality fast|normal|best] [--mips]
// [--linear] [--threads N] [--json]: one image to a DDS file (DX10 header) of BC blocks (docs/commands/compress.md).
// Prints the size, bits per texel and the PSNR of level 0 (decoded by our decoder) against the input.
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command_registry.h"
#include "compress/auto_format.h"
#include "compress/dds.h"
#include "compress/image_codec.h"
#include "compress/image_error.h"
#include "compress/mip_chain.h"
#include "core/error.h"

namespace {

namespace sc = specula::compress;

struct CompressCommandOptions {
  std::string input, output, format = "auto", quality = "normal";
  bool mips = false, linear = false, json = false;
  int threads = 0;
};

std::string auto_reason(const sc::AutoChoice& c) {
  if (c.format == sc::Format::Bc4) return "one channel";
  if (c.format == sc::Format::Bc3) return "graded alpha";
  return c.punch_through_alpha ? "1-bit alpha mask" : "opaque";
}

int run_compress(const CompressCommandOptions& o) {
  const auto quality = sc::parse_quality(o.quality);
  if (!quality) throw specula::InputError("--quality", fmt::format("unknown quality '{}' (fast, normal, best)", o.quality));
  const sc::Rgba8Image image = sc::load_rgba8(o.input);
  sc::AutoChoice choice{sc::Format::Bc1, false};
  std::string reason = "requested";
  if (o.format == "auto") {
    choice = sc::choose_format(image);
    reason = "auto: " + auto_reason(choice);
  } else if (const auto f = sc::parse_format(o.format)) {
    choice = {*f, false};
  } else {
    throw specula::InputError("--format", fmt::format("unknown format '{}' (bc1, bc3, bc4, bc5, bc7, auto)", o.format));
  }
  // Colour (BC1, BC3, BC7) is stored as sRGB unless --linear; BC4/BC5 (single channels, normal maps) have no sRGB variant.
  const bool srgb = !o.linear && (choice.format == sc::Format::Bc1 || choice.format == sc::Format::Bc3 ||
                                  choice.format == sc::Format::Bc7);
  const std::vector<sc::Rgba8Image> levels = o.mips ? sc::mip_chain(image, srgb) : std::vector<sc::Rgba8Image>{image};

  sc::DdsTexture texture{.format = sc::dds_format(choice.format), .srgb = srgb, .width = image.width,
                         .height = image.height, .mip_levels = int(levels.size())};
  const double total_texels = [&] {
    double n = 0;
    for (const auto& l : levels) n += double(l.width) * l.height;
    return n;
  }();
  double done_texels = 0;
  int last_decile = -1;
  for (const auto& level : levels) {
    const double level_texels = double(level.width) * level.height;
    sc::CompressOptions options{.quality = *quality, .punch_through_alpha = choice.punch_through_alpha, .threads = o.threads};
    options.progress = [&](double fraction) {
      const int decile = int((done_texels + fraction * level_texels) / total_texels * 10);
      if (decile != last_decile) fmt::print(stderr, "compress: {:3d}%\n", decile * 10);
      last_decile = decile;
    };
    texture.surfaces.push_back(sc::compress_image(level, choice.format, options));
    done_texels += level_texels;
  }
  sc::write_dds(o.output, texture);

  const int channels = sc::colour_channels(choice.format);
  const auto decoded = sc::decompress_image(texture.surface(0, 0), image.width, image.height, choice.format);
  const sc::ErrorSums error = sc::error_sums(image, decoded);
  size_t data_bytes = 0;
  for (const auto& s : texture.surfaces) data_bytes += s.size();
  const std::uintmax_t file_bytes = std::filesystem::file_size(o.output);
  const double bits_per_texel = 8.0 * double(data_bytes) / total_texels;
  nlohmann::json result = {{"input", o.input}, {"output", o.output}, {"format", sc::format_name(choice.format)},
                           {"format_reason", reason}, {"quality", o.quality}, {"srgb", srgb},
                           {"punch_through_alpha", choice.punch_through_alpha}, {"width", image.width},
                           {"height", image.height}, {"mip_levels", levels.size()}, {"file_bytes", file_bytes},
                           {"bits_per_texel", bits_per_texel}, {"psnr_db", error.psnr_db(0, channels)}};
  const bool stores_alpha = choice.format == sc::Format::Bc3 || choice.format == sc::Format::Bc7;
  if (stores_alpha) result["alpha_psnr_db"] = error.psnr_db(3, 1);
  if (o.json) {
    fmt::print("{}\n", result.dump(2));
  } else {
    fmt::print("{}: {} ({}), {}x{}, {} mip level{}, {} bytes, {:.2f} bits per texel, PSNR {:.2f} dB ({})", o.output,
               sc::format_name(choice.format), reason, image.width, image.height, levels.size(),
               levels.size() == 1 ? "" : "s", file_bytes, bits_per_texel, error.psnr_db(0, channels),
               channels == 1 ? "R" : channels == 2 ? "RG" : "RGB");
    if (stores_alpha) fmt::print(", alpha {:.2f} dB", error.psnr_db(3, 1));
    fmt::print("\n");
  }
  return 0;
}

const specula::cli::SpeculaCommand kCompress([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("compress", "Compress an image to a DDS file of BC1/BC3/BC4/BC5 blocks");
  auto o = std::make_shared<CompressCommandOptions>();
  cmd->add_option("IN", o->input, "Input image (any format OpenImageIO reads; float images are tone-mapped)")->required();
  cmd->add_option("-o,--output", o->output, "Output .dds file")->required();
  cmd->add_option("--format", o->format, "bc1, bc3, bc4, bc5, bc7 or auto")->capture_default_str();
  cmd->add_option("--quality", o->quality, "fast, normal or best")->capture_default_str();
  cmd->add_flag("--mips", o->mips, "Write the whole mip chain down to 1x1");
  cmd->add_flag("--linear", o->linear, "Store BC1/BC3 as UNORM, not UNORM_SRGB (data, not colour)");
  cmd->add_option("--threads", o->threads, "Encoding threads (0: every hardware thread)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", o->json, "Print the result as JSON");
  cmd->callback([o, &exit_code] { exit_code = run_compress(*o); });
});

}  // namespace
