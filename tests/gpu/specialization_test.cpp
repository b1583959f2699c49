// Specialization constants (pipeline.h's SpecializationConstant): a pipeline's constants change
// what its stages compute, each of the four types arrives with its bits intact, an unset constant
// keeps the shader's default, and they combine with the multiview emulation's own (ids 200, 201)
// in a two-view pass. Bad ids are refused before the driver sees them.
#include <array>

#include "gpu_test_fixture.h"

namespace specula::gpu::testing {
namespace {

// Writes its constants as colours: r = K / 255 (int), g = U / 255 (uint), b = F (float), a = B
// (bool); the vertex stage's constant moves the triangle off the target when it is set.
const char* kVertex = R"(#version 460
#include "common/fullscreen.glsl"
layout(constant_id = 7) const bool off_target = false;
void main() {
  gl_Position = vec4(fullscreen_position(gl_VertexIndex) + (off_target ? vec2(8.0) : vec2(0.0)), 0.0, 1.0);
}
)";
const char* kFragment = R"(#version 460
#include "common/multiview.glsl"
layout(constant_id = 0) const int K = 10;
layout(constant_id = 1) const uint U = 20u;
layout(constant_id = 2) const float F = 0.25;
layout(constant_id = 3) const bool B = false;
layout(location = 0) out vec4 color;
void main() {
  color = vec4(float(K + 60 * SPECULA_VIEW_INDEX) / 255.0, float(U) / 255.0, F, B ? 1.0 : 0.0);
}
)";

class SpecializationTest : public GpuTest {
 protected:
  RenderPipeline pipeline(std::vector<SpecializationConstant> fragment, std::vector<SpecializationConstant> vertex = {},
                          uint32_t views = 0) {
    return device.create_render_pipeline(
        {.label = "constants", .layout = device.create_pipeline_layout({.label = "constants"}),
         .vertex = {.module = shader(ShaderStage::Vertex, "constants.vert", kVertex), .constants = std::move(vertex)},
         .fragment = FragmentState{.module = shader(ShaderStage::Fragment, "constants.frag", kFragment),
                                   .targets = {{.format = TextureFormat::RGBA8Unorm}},
                                   .constants = std::move(fragment)},
         .multiview_mask = views});
  }

  // The 1x1 texel of each layer after drawing with `p` (a two-view pass when layers is 2).
  std::vector<std::array<int, 4>> draw(const RenderPipeline& p, uint32_t layers = 1) {
    Texture target = device.create_texture({.label = "constants target", .size = {1, 1, layers},
                                            .format = TextureFormat::RGBA8Unorm,
                                            .usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc});
    CommandEncoder enc = device.create_command_encoder({.label = "constants"});
    {
      RenderPass pass = enc.begin_render_pass(
          {.label = "constants",
           .color_attachments = {{.view = layers == 1 ? target.create_view()
                                                      : target.create_view({.dimension = TextureViewDimension::D2Array}),
                                  .clear_value = {0, 0, 0, 0}}},
           .view_mask = layers == 1 ? 0u : (1u << layers) - 1});
      pass.set_pipeline(p);
      pass.draw(3);
    }
    queue.submit(enc.finish());
    const std::vector<std::byte> texels = queue.read_texture(target, 0, 0, layers);
    std::vector<std::array<int, 4>> out(layers);
    for (uint32_t l = 0; l < layers; ++l)
      for (int c = 0; c < 4; ++c) out[l][c] = std::to_integer<int>(texels[l * 4 + c]);
    return out;
  }
};

TEST_F(SpecializationTest, UnsetConstantsKeepTheShadersDefaults) {
  const std::array<int, 4> expected = {10, 20, 64, 0};  // 0.25 * 255 = 63.75 rounds to 64
  EXPECT_EQ(draw(pipeline({}))[0], expected);
}

TEST_F(SpecializationTest, EachTypeArrivesAsSet) {
  const std::array<int, 4> expected = {37, 200, 191, 255};  // 0.75 * 255 = 191.25
  EXPECT_EQ(draw(pipeline({{0, int32_t(37)}, {1, uint32_t(200)}, {2, 0.75f}, {3, true}}))[0], expected);
  // Only some set: the rest keep their defaults.
  const std::array<int, 4> partly = {10, 20, 128, 255};  // 0.5 * 255 = 127.5 rounds to 128
  EXPECT_EQ(draw(pipeline({{3, true}, {2, 0.5f}}))[0], partly);
}

TEST_F(SpecializationTest, VertexStageConstantsAreTheVertexStages) {
  // Moved off the target, the triangle leaves the clear colour; the fragment's id 0 is unaffected
  // by a vertex constant of the same number.
  const std::array<int, 4> cleared = {0, 0, 0, 0};
  EXPECT_EQ(draw(pipeline({}, {{7, true}}))[0], cleared);
  const std::array<int, 4> expected = {10, 20, 64, 0};
  EXPECT_EQ(draw(pipeline({}, {{7, false}}))[0], expected);
}

TEST_F(SpecializationTest, CombineWithTheMultiviewEmulationsConstants) {
  // Each view sees its own index (emulated or native) and the pipeline's constant.
  const std::vector<std::array<int, 4>> texels = draw(pipeline({{0, int32_t(5)}, {3, true}}, {}, 0b11), 2);
  ASSERT_EQ(texels.size(), 2u);
  EXPECT_EQ(texels[0], (std::array<int, 4>{5, 20, 64, 255}));
  EXPECT_EQ(texels[1], (std::array<int, 4>{65, 20, 64, 255}));
}

TEST_F(SpecializationTest, RefusesReservedAndRepeatedIds) {
  auto message = [&](auto&& make) -> std::string {
    try {
      make();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::InvalidDescriptor);
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message([&] { pipeline({{200, true}}); }).find("fragment.constants: id 200 is the multiview emulation's"),
            std::string::npos);
  EXPECT_NE(message([&] { pipeline({}, {{201, int32_t(1)}}); }).find("vertex.constants: id 201"), std::string::npos);
  EXPECT_NE(message([&] { pipeline({{2, 1.0f}, {2, 0.5f}}); }).find("id 2 is set twice"), std::string::npos);
}

}  // namespace
}  // namespace specula::gpu::testing
