// Sort keys order as sort_key.h documents: pass, then pipeline, then material, then depth front
// to back; encode/decode round trip; fields that do not fit are rejected.
#include <gtest/gtest.h>

#include <random>

#include "render/draw_list.h"
#include "render/sort_key.h"

namespace specula::render {
namespace {

TEST(RenderSortKey, RoundTripsEveryField) {
  std::mt19937 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const SortKeyFields f{uint32_t(rng() % 16), uint32_t(rng() % 1024), uint32_t(rng() % (1u << 18)),
                          std::uniform_real_distribution<float>(0.0f, 1e4f)(rng)};
    EXPECT_EQ(decode_sort_key(encode_sort_key(f)), f);
  }
}

TEST(RenderSortKey, FieldsSitWhereTheDiagramSays) {
  EXPECT_EQ(encode_sort_key({.pass = 1}), uint64_t{1} << 60);
  EXPECT_EQ(encode_sort_key({.pipeline = 1}), uint64_t{1} << 50);
  EXPECT_EQ(encode_sort_key({.material = 1}), uint64_t{1} << 32);
  EXPECT_EQ(encode_sort_key({.depth = 1.0f}), uint64_t{0x3F800000});  // IEEE-754 bits of 1.0f
}

TEST(RenderSortKey, PassBeatsPipelineBeatsMaterialBeatsDepth) {
  const uint64_t far_pass0 = encode_sort_key({.pass = 0, .pipeline = 1023, .material = (1u << 18) - 1, .depth = 1e30f});
  EXPECT_LT(far_pass0, encode_sort_key({.pass = 1}));
  EXPECT_LT(encode_sort_key({.pipeline = 0, .material = (1u << 18) - 1, .depth = 1e30f}), encode_sort_key({.pipeline = 1}));
  EXPECT_LT(encode_sort_key({.material = 3, .depth = 1e30f}), encode_sort_key({.material = 4, .depth = 0.0f}));
}

TEST(RenderSortKey, DepthSortsFrontToBackAndClampsNegative) {
  float previous = 0.0f;
  for (float d : {0.001f, 0.5f, 1.0f, 1.5f, 7.0f, 99.0f, 1e6f}) {
    EXPECT_LT(encode_sort_key({.depth = previous}), encode_sort_key({.depth = d})) << d;
    previous = d;
  }
  EXPECT_EQ(encode_sort_key({.depth = -3.0f}), encode_sort_key({.depth = 0.0f}));
}

TEST(RenderSortKey, RejectsFieldsThatDoNotFit) {
  EXPECT_THROW(encode_sort_key({.pass = 16}), std::out_of_range);
  EXPECT_THROW(encode_sort_key({.pipeline = 1024}), std::out_of_range);
  EXPECT_THROW(encode_sort_key({.material = 1u << 18}), std::out_of_range);
}

TEST(RenderDrawList, NoneKeepsSceneOrderStateSortsStably) {
  const std::vector<DrawCommand> scene = {{5, 0}, {2, 1}, {5, 2}, {1, 3}};
  std::vector<DrawCommand> none = scene, state = scene;
  sort_draw_list(none, SortMode::None);
  sort_draw_list(state, SortMode::State);
  for (size_t i = 0; i < scene.size(); ++i) EXPECT_EQ(none[i].item, scene[i].item);
  const std::vector<uint32_t> expected = {3, 1, 0, 2};  // equal keys 5 keep their order (0 before 2)
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(state[i].item, expected[i]);
  EXPECT_EQ(parse_sort_mode("none"), SortMode::None);
  EXPECT_THROW(parse_sort_mode("fast"), std::invalid_argument);
}

}  // namespace
}  // namespace specula::render
