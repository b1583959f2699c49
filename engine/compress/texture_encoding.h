#pragma once
// A texture's whole mip chain in one block format, the format chosen by what the texture is for
// and, for `auto`, by an error budget (docs/compression.md, "In the engine"). The engine calls it
// at load for every texture it samples (engine/render/texture_compression.h).
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compress/bc_format.h"
#include "compress/rgba8_image.h"

namespace specula::compress {

// What a texture's texels mean, from its glTF role: which channels count, and which formats can
// hold it.
enum class TextureRole {
  Colour,           // sRGB colour, alpha unused (emissive; base colour of opaque materials)
  ColourWithAlpha,  // sRGB colour with alpha that is read (base colour of mask or blend materials)
  Normal,           // tangent-space normal map: X and Y in R and G
  Data,             // linear data (metallic-roughness)
};

// What the scene asks for: auto (a budget) or one format for every texture it can store.
struct TextureRequest {
  std::optional<Format> format;  // nullopt: auto
  double psnr_db = 40.0;         // auto's budget
  Quality quality = Quality::Normal;
};

struct EncodedTexture {
  std::optional<Format> format;  // nullopt: kept uncompressed (RGBA8)
  bool punch_through_alpha = false;
  double psnr_db = 0.0;  // of the stored channels, every level pooled; infinity when uncompressed
  std::vector<std::vector<uint8_t>> levels;  // blocks of each mip level (empty when uncompressed)
  std::string note;  // why it was kept uncompressed, for a log line; empty otherwise
};

// Raised by every block encoder call of encode_texture, for tests and statistics.
struct EncoderCalls {
  std::atomic<uint64_t> blocks{0};
};

// Whether every texel has R == G == B (a grey image: one channel of information).
bool is_single_channel(const Rgba8Image& image);

// The candidates `auto` tries for a texture, smallest first (docs/compression.md, "The auto rule
// in the engine"): Normal -> BC5; Data -> BC4 when single-channel, else BC1; Colour -> BC1;
// ColourWithAlpha -> BC1 punch-through when every alpha of level 0 is 0 or 255, then BC3 (only BC1
// when every alpha is 255).
struct Candidate {
  Format format;
  bool punch_through_alpha;
};
std::vector<Candidate> auto_candidates(const std::vector<Rgba8Image>& mips, TextureRole role);

// PSNR of a decoded mip chain against the original, over the channels the role reads (Colour and
// Data RGB, ColourWithAlpha RGBA with the colour of fully transparent texels not counted, Normal
// RG), every level pooled into one MSE.
double texture_psnr_db(const std::vector<Rgba8Image>& original, const std::vector<Rgba8Image>& decoded,
                       TextureRole role);

// Encodes every level of `mips` (level 0 first). Auto takes the first candidate whose PSNR meets
// the budget, else keeps the texture uncompressed and says so in `note`. An explicit format is
// used wherever it can store the texture: BC4 and BC5 have no sRGB form, so colour textures stay
// uncompressed under them (also said in `note`).
EncodedTexture encode_texture(const std::vector<Rgba8Image>& mips, TextureRole role, const TextureRequest& request,
                              EncoderCalls* calls = nullptr);

}  // namespace specula::compress
