// Clear, draw two triangles sharing an edge through pixel centres, read back: exact values inside,
// outside and on the shared edge. The expected coverage comes from an independent evaluation of
// the edge functions with Vulkan's top-left rule (spec, "Polygon Rasterization").
#include <array>

#include "gpu_test_fixture.h"

namespace specula::gpu::testing {
namespace {

constexpr uint32_t kSize = 8;

const char* kVertex = R"(#version 460
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 v_color;
void main() { v_color = color; gl_Position = vec4(position, 0.0, 1.0); }
)";
const char* kFragment = R"(#version 460
layout(location = 0) in flat vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() { out_color = v_color; }
)";

struct Vertex {
  float x, y;
  float r, g, b, a;
};

// Edge function in framebuffer coordinates (y down): positive inside a clockwise-on-screen triangle.
double edge(const std::array<double, 2>& a, const std::array<double, 2>& b, double px, double py) {
  return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
}

// Top-left rule for triangles whose edges run clockwise on screen (y down): a sample exactly on an
// edge is covered only if the edge is a top edge (horizontal, interior below) or a left edge
// (going up, i.e. dy < 0).
bool covers(const std::array<std::array<double, 2>, 3>& t, double px, double py) {
  for (int i = 0; i < 3; ++i) {
    const auto& a = t[i];
    const auto& b = t[(i + 1) % 3];
    const double e = edge(a, b, px, py);
    if (e < 0) return false;
    if (e == 0) {
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const bool top = dy == 0 && dx > 0;
      const bool left = dy < 0;
      if (!top && !left) return false;
    }
  }
  return true;
}

class TriangleTest : public GpuTest {};

TEST_F(TriangleTest, ClearAndTopLeftRuleAreExact) {
  // Quad from pixel (1,1) to (7,7); its diagonal y = x runs through the centres of pixels (i,i).
  // Upper-right triangle red, lower-left green, blended additively: a pixel drawn twice would
  // turn yellow, a pixel missed would keep the clear colour.
  auto ndc = [](double p) { return float(2.0 * p / kSize - 1.0); };
  const std::array<std::array<double, 2>, 3> upper = {{{1, 1}, {7, 1}, {7, 7}}};
  const std::array<std::array<double, 2>, 3> lower = {{{1, 1}, {7, 7}, {1, 7}}};
  std::vector<Vertex> vertices;
  for (const auto& p : upper) vertices.push_back({ndc(p[0]), ndc(p[1]), 1, 0, 0, 0});
  for (const auto& p : lower) vertices.push_back({ndc(p[0]), ndc(p[1]), 0, 1, 0, 0});
  Buffer vbo = buffer_with(vertices, BufferUsage::Vertex, "triangles");

  PipelineLayout layout = device.create_pipeline_layout({.label = "empty"});
  RenderPipeline pipeline = device.create_render_pipeline({
      .label = "flat colour",
      .layout = layout,
      .vertex = {.module = shader(ShaderStage::Vertex, "flat.vert", kVertex),
                 .buffers = {{.array_stride = sizeof(Vertex),
                              .attributes = {{VertexFormat::Float32x2, 0, 0}, {VertexFormat::Float32x4, 8, 1}}}}},
      .fragment = FragmentState{.module = shader(ShaderStage::Fragment, "flat.frag", kFragment),
                                .targets = {{.format = TextureFormat::RGBA8Unorm, .blend = BlendState::ADDITIVE}}},
  });
  Texture target = device.create_texture({.label = "target", .size = {kSize, kSize},
                                          .format = TextureFormat::RGBA8Unorm,
                                          .usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc});
  CommandEncoder enc = device.create_command_encoder({.label = "triangle"});
  {
    RenderPass pass = enc.begin_render_pass(
        {.label = "main", .color_attachments = {{.view = target.create_view(), .clear_value = {0, 0, 64.0 / 255.0, 1}}}});
    pass.set_pipeline(pipeline);
    pass.set_vertex_buffer(0, vbo);
    pass.draw(6);
  }
  queue.submit(enc.finish());
  std::vector<std::byte> pixels = queue.read_texture(target);

  int inside_upper = 0, inside_lower = 0, on_diagonal = 0, outside = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const bool in_upper = covers(upper, px, py), in_lower = covers(lower, px, py);
      ASSERT_FALSE(in_upper && in_lower) << "reference rule double-covers " << x << "," << y;
      const uint8_t* p = reinterpret_cast<const uint8_t*>(pixels.data()) + (y * kSize + x) * 4;
      const std::array<int, 4> expected = {in_upper ? 255 : 0, in_lower ? 255 : 0, 64, 255};
      for (int c = 0; c < 4; ++c) EXPECT_EQ(int(p[c]), expected[c]) << "pixel " << x << "," << y << " channel " << c;
      if (x == y && in_upper) ++on_diagonal;
      if (in_upper && x != y) ++inside_upper;
      if (in_lower) ++inside_lower;
      if (!in_upper && !in_lower) ++outside;
    }
  }
  // The reference itself must exercise every case: the 6 diagonal pixels belong to the
  // upper-right triangle (its left edge), none are missed.
  EXPECT_EQ(on_diagonal, 6);
  EXPECT_EQ(inside_upper, 15);
  EXPECT_EQ(inside_lower, 15);
  EXPECT_EQ(outside, 64 - 36);
}

}  // namespace
}  // namespace specula::gpu::testing
