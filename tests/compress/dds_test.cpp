// DDS files we write, read back by OpenImageIO's DDS reader (a decoder we did not write): its
// pixels must match our decoder's within one step per channel (the spec's rounding is ours;
// readers may truncate), for every format, with mip chains (odd sizes, partial blocks) and cube
// maps. OIIO 2.4 reads the DX10 header only for BC4/BC5/BC7 (and BC6H), so BC1/BC3/RGBA8 are
// checked through legacy-header twins whose data section is byte-identical to the DX10 file's.
// BC7 has no legacy header; OIIO reads its DX10 files.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "compress/dds.h"
#include "compress/image_codec.h"
#include "compress/mip_chain.h"
#include "core/error.h"

namespace sc = specula::compress;

namespace {

std::filesystem::path temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("specula_dds_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

// Smooth gradients plus noise, alpha 0/255 stripes (so BC1 makes punch-through blocks) or graded.
sc::Rgba8Image test_image(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  sc::Rgba8Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* t = image.at(x, y);
      t[0] = uint8_t(std::clamp(x * 255 / w + int(rng() % 24) - 12, 0, 255));
      t[1] = uint8_t(std::clamp(y * 255 / h + int(rng() % 24) - 12, 0, 255));
      t[2] = uint8_t((x * y + int(rng() % 16)) & 255);
      t[3] = uint8_t(((x / 3 + y / 5) % 4 == 0) ? 0 : ((seed & 1) ? 255 : (x * 7 + y) & 255));
    }
  return image;
}

sc::DdsTexture make_texture(sc::DdsFormat format, int size_w, int size_h, bool mips, int layers, bool cube) {
  sc::DdsTexture t{.format = format, .width = size_w, .height = size_h, .layers = layers, .cube = cube};
  for (int layer = 0; layer < layers; ++layer) {
    const auto image = test_image(size_w, size_h, uint32_t(2 * layer + 1));
    const auto levels = mips ? sc::mip_chain(image, false) : std::vector<sc::Rgba8Image>{image};
    t.mip_levels = int(levels.size());
    for (const auto& level : levels) {
      if (const auto bf = sc::block_format(format))
        t.surfaces.push_back(sc::compress_image(level, *bf, {.punch_through_alpha = true}));
      else
        t.surfaces.push_back(level.texels);
    }
  }
  return t;
}

// Our decode of one surface, RGBA.
sc::Rgba8Image our_decode(const sc::DdsTexture& t, int layer, int mip) {
  const int w = t.mip_width(mip), h = t.mip_height(mip);
  if (const auto bf = sc::block_format(t.format)) return sc::decompress_image(t.surface(layer, mip), w, h, *bf);
  sc::Rgba8Image image(w, h);
  image.texels = t.surface(layer, mip);
  return image;
}

// Reads mip `mip` with OIIO; cube faces come stacked top to bottom in +X -X +Y -Y +Z -Z order.
std::vector<uint8_t> oiio_read(const std::filesystem::path& path, int mip, int& width, int& height, int& channels) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) ADD_FAILURE() << "OIIO cannot open " << path << ": " << OIIO::geterror();
  if (!in) return {};
  EXPECT_TRUE(in->seek_subimage(0, mip)) << path << " mip " << mip;
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width, height = spec.height, channels = spec.nchannels;
  std::vector<uint8_t> pixels(size_t(width) * size_t(height) * size_t(channels));
  EXPECT_TRUE(in->read_image(0, mip, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) << in->geterror();
  return pixels;
}

// Every layer OIIO exposes (one, or the six faces of a cube), every mip: within one step. OIIO
// 2.4 shows a cube map's first level only (its faces still sit after each other's whole chains).
void expect_oiio_agrees(const std::filesystem::path& path, const sc::DdsTexture& t, int layers_oiio_reads) {
  const int channels_stored = t.format == sc::DdsFormat::Bc4 ? 1 : t.format == sc::DdsFormat::Bc5 ? 2 : 4;
  for (int mip = 0; mip < (t.cube ? 1 : t.mip_levels); ++mip) {
    int w = 0, h = 0, c = 0;
    const auto pixels = oiio_read(path, mip, w, h, c);
    ASSERT_EQ(w, t.mip_width(mip)) << path << " mip " << mip;
    ASSERT_EQ(h, t.mip_height(mip) * (t.cube ? 6 : 1)) << path << " mip " << mip;
    ASSERT_EQ(c, channels_stored) << path;
    int worst = 0;
    for (int layer = 0; layer < layers_oiio_reads; ++layer) {
      const sc::Rgba8Image ours = our_decode(t, layer, mip);
      for (int y = 0; y < ours.height; ++y)
        for (int x = 0; x < ours.width; ++x)
          for (int ch = 0; ch < c; ++ch) {
            const int theirs = pixels[((size_t(layer) * ours.height + y) * size_t(w) + x) * size_t(c) + size_t(ch)];
            worst = std::max(worst, std::abs(theirs - int(ours.at(x, y)[ch])));
            ASSERT_LE(std::abs(theirs - int(ours.at(x, y)[ch])), 1)
                << path << " layer " << layer << " mip " << mip << " (" << x << "," << y << ") channel " << ch;
          }
    }
    if (mip == 0) ::testing::Test::RecordProperty(path.filename().string() + "_max_difference", worst);
  }
}

std::vector<uint8_t> file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr sc::DdsFormat kFormats[] = {sc::DdsFormat::Bc1, sc::DdsFormat::Bc3, sc::DdsFormat::Bc4, sc::DdsFormat::Bc5,
                                      sc::DdsFormat::Bc7, sc::DdsFormat::Rgba8};

bool oiio_reads_dx10(sc::DdsFormat f) { return f == sc::DdsFormat::Bc4 || f == sc::DdsFormat::Bc5 || f == sc::DdsFormat::Bc7; }
bool has_legacy_header(sc::DdsFormat f) { return f != sc::DdsFormat::Bc7; }

}  // namespace

TEST(Dds, OpenImageIODecodesOurMipChainsLikeOurDecoder) {
  for (sc::DdsFormat f : kFormats) {
    const sc::DdsTexture t = make_texture(f, 37, 22, true, 1, false);  // odd sizes: partial blocks at every level
    const auto dx10 = temp_path(std::string(sc::dds_format_name(f)) + "_mips.dds");
    const auto legacy = temp_path(std::string(sc::dds_format_name(f)) + "_mips_legacy.dds");
    sc::write_dds(dx10, t);
    if (oiio_reads_dx10(f)) expect_oiio_agrees(dx10, t, 1);
    if (!has_legacy_header(f)) {
      EXPECT_THROW(sc::encode_dds(t, sc::DdsHeader::Legacy), std::invalid_argument);
      continue;
    }
    sc::write_dds(legacy, t, sc::DdsHeader::Legacy);
    expect_oiio_agrees(legacy, t, 1);
    // Same data section after the 148- and 128-byte headers: OIIO's check of one covers the other.
    const auto a = file_bytes(dx10), b = file_bytes(legacy);
    ASSERT_EQ(a.size(), b.size() + 20);
    EXPECT_TRUE(std::equal(a.begin() + 148, a.end(), b.begin() + 128)) << sc::dds_format_name(f);
  }
}

TEST(Dds, OpenImageIODecodesOurCubeMapsLikeOurDecoder) {
  for (sc::DdsFormat f : kFormats) {
    const sc::DdsTexture t = make_texture(f, 16, 16, true, 6, true);
    const auto dx10 = temp_path(std::string(sc::dds_format_name(f)) + "_cube.dds");
    const auto legacy = temp_path(std::string(sc::dds_format_name(f)) + "_cube_legacy.dds");
    sc::write_dds(dx10, t);
    if (oiio_reads_dx10(f)) expect_oiio_agrees(dx10, t, 6);
    if (!has_legacy_header(f)) continue;
    sc::write_dds(legacy, t, sc::DdsHeader::Legacy);
    expect_oiio_agrees(legacy, t, 6);
  }
}

// OIIO reads only the first layer of a DX10 array; the others are checked by our own round trip.
TEST(Dds, ArraysRoundTripAndOpenImageIOReadsTheFirstLayer) {
  for (sc::DdsFormat f : kFormats) {
    const sc::DdsTexture t = make_texture(f, 12, 8, true, 3, false);
    const auto path = temp_path(std::string(sc::dds_format_name(f)) + "_array.dds");
    sc::write_dds(path, t);
    if (oiio_reads_dx10(f)) expect_oiio_agrees(path, t, 1);
    const sc::DdsTexture back = sc::read_dds(path);
    EXPECT_EQ(back.layers, 3);
    EXPECT_EQ(back.surfaces, t.surfaces);
    EXPECT_THROW(sc::encode_dds(t, sc::DdsHeader::Legacy), std::invalid_argument);
  }
}

TEST(Dds, ReadThenWriteIsByteForByte) {
  for (sc::DdsFormat f : kFormats)
    for (sc::DdsHeader header : {sc::DdsHeader::Dx10, sc::DdsHeader::Legacy})
      for (const auto& [layers, cube] : {std::pair{1, false}, std::pair{6, true}}) {
        if (header == sc::DdsHeader::Legacy && !has_legacy_header(f)) continue;
        sc::DdsTexture t = make_texture(f, 8, 8, true, layers, cube);
        t.srgb = header == sc::DdsHeader::Dx10 && (f == sc::DdsFormat::Bc1 || f == sc::DdsFormat::Bc7 || f == sc::DdsFormat::Rgba8);
        const auto bytes = sc::encode_dds(t, header);
        const sc::DdsTexture back = sc::decode_dds(bytes, "memory");
        EXPECT_EQ(back.srgb, t.srgb);
        EXPECT_EQ(back.cube, cube);
        EXPECT_EQ(sc::encode_dds(back, header), bytes) << sc::dds_format_name(f) << " layers " << layers;
      }
}

TEST(Dds, OiiotoolInfoReadsOurFiles) {
  const sc::DdsTexture bc5 = make_texture(sc::DdsFormat::Bc5, 32, 32, true, 1, false);
  const sc::DdsTexture bc1 = make_texture(sc::DdsFormat::Bc1, 32, 32, true, 1, false);
  const auto a = temp_path("info_bc5.dds"), b = temp_path("info_bc1_legacy.dds");
  sc::write_dds(a, bc5);
  sc::write_dds(b, bc1, sc::DdsHeader::Legacy);
  for (const auto& p : {a, b}) {
    const auto out = temp_path(p.filename().string() + ".txt");
    ASSERT_EQ(std::system(("oiiotool --info -v '" + p.string() + "' > '" + out.string() + "' 2>&1").c_str()), 0) << p;
    std::ifstream in(out);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_NE(text.find("32 x   32"), std::string::npos) << text;
    EXPECT_NE(text.find("MIP-map levels: 32x32 16x16 8x8 4x4 2x2 1x1"), std::string::npos) << text;
  }
}

TEST(Dds, BadFilesNameTheFileAndTheByte) {
  const sc::DdsTexture t = make_texture(sc::DdsFormat::Bc1, 8, 8, false, 1, false);
  auto bytes = sc::encode_dds(t);
  const auto expect_error = [](std::vector<uint8_t> b, const std::string& part) {
    try {
      sc::decode_dds(b, "broken.dds");
      ADD_FAILURE() << "no error for " << part;
    } catch (const specula::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("broken.dds: byte "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expect_error({bytes.begin(), bytes.end() - 1}, "file ends inside layer 0 mip 0");
  expect_error({bytes.begin(), bytes.begin() + 60}, "file ends inside the header");
  auto wrong_magic = bytes;
  wrong_magic[0] = 'X';
  expect_error(wrong_magic, "not a DDS file");
  auto wrong_format = bytes;
  wrong_format[128] = 95;  // DXGI_FORMAT_BC6H_UF16: not read
  expect_error(wrong_format, "DXGI format 95");
  auto huge = bytes;
  huge[12] = 0xFF, huge[13] = 0xFF, huge[14] = 0xFF, huge[15] = 0x7F;
  expect_error(huge, "height");
  EXPECT_THROW(sc::read_dds(temp_path("does_not_exist.dds")), specula::InputError);
}
