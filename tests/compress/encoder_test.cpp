// Our encoders on real images: above what a one-colour-per-block encoder reaches, not below the
// stb_dxt peer of the same format, each quality level at least as good as the one below it.
#include <gtest/gtest.h>

#include "compress/image_codec.h"
#include "compress/image_error.h"
#include "compress/peer_encoders.h"
#include "test_images.h"

namespace sc = specula::compress;

namespace {

constexpr size_t kRealImages = 6;

struct Pooled {
  sc::ErrorSums ours, mean;
};

sc::ErrorSums pooled_error(const std::vector<sc::NamedImage>& images, sc::Format format, const sc::BlockEncoder& encoder) {
  sc::ErrorSums sums;
  for (const auto& named : images) {
    const auto blocks = sc::compress_image(named.image, format, encoder, {.threads = 0});
    sums += sc::error_sums(named.image, sc::decompress_image(blocks, named.image.width, named.image.height, format));
  }
  return sums;
}

const sc::PeerEncoder& peer(const std::vector<sc::PeerEncoder>& peers, const std::string& encoder, const std::string& quality) {
  for (const auto& p : peers)
    if (p.encoder == encoder && p.quality == quality) return p;
  throw std::runtime_error("no such peer");
}

class EncoderOnRealImages : public ::testing::TestWithParam<sc::Format> {
 protected:
  void SetUp() override {
    images_ = specula::compress::testing::small_real_images(kRealImages);
    if (images_.size() < kRealImages) GTEST_SKIP() << "blender-data / assimp-testmodels not installed";
  }
  std::vector<sc::NamedImage> images_;
};

}  // namespace

TEST_P(EncoderOnRealImages, BeatsBlockMeansAndTheStbPeerAndImprovesWithQuality) {
  const sc::Format format = GetParam();
  const int channels = sc::colour_channels(format);
  sc::ErrorSums block_mean;
  for (const auto& named : images_)
    block_mean += sc::error_sums(named.image, specula::compress::testing::block_mean_image(named.image));
  double previous = 0;
  for (sc::Quality q : {sc::Quality::Fast, sc::Quality::Normal, sc::Quality::Best}) {
    const double psnr = pooled_error(images_, format, sc::block_encoder(format, {.quality = q})).psnr_db(0, channels);
    EXPECT_GT(psnr, block_mean.psnr_db(0, channels) + 3.0) << sc::quality_name(q);
    EXPECT_GE(psnr, previous) << sc::quality_name(q) << " is worse than the level below";
    previous = psnr;
  }
  const auto peers = sc::peer_encoders(format);
  const bool two_modes = format == sc::Format::Bc1 || format == sc::Format::Bc3;
  const auto& stb = peer(peers, "stb_dxt", two_modes ? "normal" : "default");
  const double stb_psnr = pooled_error(images_, format, stb.encode).psnr_db(0, channels);
  EXPECT_GE(previous, stb_psnr) << "our best against stb_dxt " << stb.quality;
  RecordProperty("best_psnr_db", std::to_string(previous));
  RecordProperty("stb_psnr_db", std::to_string(stb_psnr));
}

INSTANTIATE_TEST_SUITE_P(Formats, EncoderOnRealImages,
                         ::testing::Values(sc::Format::Bc1, sc::Format::Bc3, sc::Format::Bc4, sc::Format::Bc5),
                         [](const auto& param_info) { return std::string(sc::format_name(param_info.param)); });
