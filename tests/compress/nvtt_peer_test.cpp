// The nvtt peer (engine/compress/nvtt_peer.h) on real images, its blocks decoded by our decoder:
// every format and quality above what a one-colour-per-block encoder reaches. A wrong channel or
// block order in the peer's glue falls far below that. (Its BC1 "normal" is not near libsquish's
// cluster fit on these images, 1.7 dB below it, so that is not required.)
#include <gtest/gtest.h>

#include "compress/image_codec.h"
#include "compress/image_error.h"
#include "compress/peer_encoders.h"
#include "test_images.h"

namespace sc = specula::compress;

namespace {

constexpr size_t kRealImages = 6;

double pooled_psnr(const std::vector<sc::NamedImage>& images, sc::Format format, const sc::PeerEncoder& peer) {
  sc::ErrorSums sums;
  for (const auto& named : images) {
    const auto blocks = peer.encode_image ? peer.encode_image(named.image)
                                          : sc::compress_image(named.image, format, peer.encode, {.threads = 0});
    sums += sc::error_sums(named.image, sc::decompress_image(blocks, named.image.width, named.image.height, format));
  }
  return sums.psnr_db(0, sc::colour_channels(format));
}

class NvttPeerOnRealImages : public ::testing::TestWithParam<sc::Format> {};

TEST_P(NvttPeerOnRealImages, EveryQualityBeatsBlockMeans) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer cannot load the RTLD_DEEPBIND module the nvtt peer lives in (no nvtt peers)";
#endif
  const auto images = sc::testing::small_real_images(kRealImages);
  if (images.size() < kRealImages) GTEST_SKIP() << "blender-data / assimp-testmodels not installed";
  const sc::Format format = GetParam();
  const int channels = sc::colour_channels(format);
  sc::ErrorSums block_mean;
  for (const auto& named : images) block_mean += sc::error_sums(named.image, sc::testing::block_mean_image(named.image));
  int nvtt_modes = 0;
  for (const auto& peer : sc::peer_encoders(format)) {
    if (peer.encoder != "nvtt") continue;
    ++nvtt_modes;
    const double psnr = pooled_psnr(images, format, peer);
    EXPECT_GT(psnr, block_mean.psnr_db(0, channels) + 3.0) << peer.quality;
    RecordProperty("nvtt_" + peer.quality + "_psnr_db", std::to_string(psnr));
  }
  EXPECT_EQ(nvtt_modes, format == sc::Format::Bc1 || format == sc::Format::Bc3 ? 1 : 3);
}

INSTANTIATE_TEST_SUITE_P(Formats, NvttPeerOnRealImages,
                         ::testing::Values(sc::Format::Bc1, sc::Format::Bc3, sc::Format::Bc4, sc::Format::Bc5),
                         [](const auto& param_info) { return std::string(sc::format_name(param_info.param)); });

}  // namespace
