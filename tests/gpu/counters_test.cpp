// A pass with a known sequence of binds, redundant ones included, reports exactly those counts.
#include "gpu_test_fixture.h"

namespace specula::gpu::testing {
namespace {

const char* kVertex = R"(#version 460
layout(location = 0) in vec2 position;
void main() { gl_Position = vec4(position, 0.0, 1.0); }
)";
const char* kFragment = R"(#version 460
layout(set = 0, binding = 0) uniform texture2D tex;
layout(set = 0, binding = 1) uniform sampler smp;
layout(push_constant) uniform Push { vec4 tint; };
layout(location = 0) out vec4 color;
void main() { color = tint * texture(sampler2D(tex, smp), vec2(0.5)); }
)";

class CountersTest : public GpuTest {};

TEST_F(CountersTest, KnownBindSequenceGivesExactCounts) {
  BindGroupLayout bgl = device.create_bind_group_layout(
      {.label = "material", .entries = {{0, ShaderStage::Fragment, TextureBindingLayout{}},
                                        {1, ShaderStage::Fragment, SamplerBindingLayout{}}}});
  PipelineLayout layout = device.create_pipeline_layout(
      {.label = "material", .bind_group_layouts = {bgl}, .push_constant_ranges = {{ShaderStage::Fragment, 0, 16}}});
  auto make_pipeline = [&](const char* label, std::optional<BlendState> blend) {
    return device.create_render_pipeline({
        .label = label, .layout = layout,
        .vertex = {.module = shader(ShaderStage::Vertex, "c.vert", kVertex),
                   .buffers = {{.array_stride = 8, .attributes = {{VertexFormat::Float32x2, 0, 0}}}}},
        .fragment = FragmentState{.module = shader(ShaderStage::Fragment, "c.frag", kFragment),
                                  .targets = {{.format = TextureFormat::RGBA8Unorm, .blend = blend}}}});
  };
  RenderPipeline a = make_pipeline("opaque", std::nullopt), b = make_pipeline("blended", BlendState::ALPHA_BLENDING);
  Sampler smp = device.create_sampler(SamplerDescriptor::linear_clamp());
  auto material = [&](const char* label) {
    Texture t = device.create_texture({.label = label, .size = {2, 2}, .usage = TextureUsage::TextureBinding});
    return device.create_bind_group({.label = label, .layout = bgl, .entries = {{0, t.create_view()}, {1, smp}}});
  };
  BindGroup g1 = material("brick"), g2 = material("marble");
  std::vector<float> positions = {-1, -1, 1, -1, -1, 1, 1, 1, -1, -1, 1, -1};
  Buffer vbo = buffer_with(positions, BufferUsage::Vertex, "positions");
  std::vector<uint16_t> indices = {0, 1, 2, 1, 3, 2};
  Buffer ibo = buffer_with(indices, BufferUsage::Index, "indices");
  Texture target = device.create_texture({.label = "target", .size = {8, 8}, .usage = TextureUsage::RenderAttachment});
  const std::array<float, 4> tint = {1, 1, 1, 1};

  CommandEncoder enc = device.create_command_encoder();
  {
    RenderPass pass = enc.begin_render_pass({.label = "counted", .color_attachments = {{.view = target.create_view()}}});
    pass.set_pipeline(a);
    pass.set_pipeline(a);            // redundant
    pass.set_bind_group(0, g1);
    pass.set_bind_group(0, g1);      // redundant
    pass.set_vertex_buffer(0, vbo);
    pass.set_vertex_buffer(0, vbo);  // redundant
    pass.set_vertex_buffer(0, vbo, 8);  // same buffer, new offset: a real bind
    pass.set_push_constants(ShaderStage::Fragment, 0, tint);
    pass.draw(3);
    pass.set_bind_group(0, g2);
    pass.set_bind_group(0, g1);      // a real bind, but no new texture
    pass.set_pipeline(b);
    pass.set_index_buffer(ibo, IndexFormat::Uint16);
    pass.set_index_buffer(ibo, IndexFormat::Uint16);  // redundant
    pass.set_push_constants(ShaderStage::Fragment, 0, tint);
    pass.draw_indexed(6, 2);
    const PassCounters& c = pass.counters();
    EXPECT_EQ(c.pipeline_binds, 2u);
    EXPECT_EQ(c.redundant_pipeline_binds, 1u);
    EXPECT_EQ(c.bind_group_binds, 3u);
    EXPECT_EQ(c.redundant_bind_group_binds, 1u);
    EXPECT_EQ(c.textures_bound, 2u);
    EXPECT_EQ(c.vertex_buffer_binds, 2u);
    EXPECT_EQ(c.redundant_vertex_buffer_binds, 1u);
    EXPECT_EQ(c.index_buffer_binds, 1u);
    EXPECT_EQ(c.redundant_index_buffer_binds, 1u);
    EXPECT_EQ(c.push_constant_updates, 2u);
    EXPECT_EQ(c.draw_calls, 2u);
    EXPECT_EQ(c.triangles, 1u + 2u * 2u);
  }
  CommandBuffer cb = enc.finish();
  queue.submit(cb);
  const std::vector<PassReport> reports = cb.pass_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].label, "counted");
  EXPECT_EQ(reports[0].counters.bind_group_binds, 3u);
  EXPECT_GE(reports[0].gpu_time_ms, 0.0);  // timestamps around every pass
}

class LifetimeTest : public GpuTest {};

// Two command buffers recorded before either is submitted: the second reads what the first
// renders, so the layer must fix up layouts at submit time in submission order. Handles are
// dropped while the work is in flight; the queue keeps the resources alive.
TEST_F(LifetimeTest, LayoutsResolveAtSubmitAndInFlightResourcesStayAlive) {
  const char* vs = "#version 460\nvoid main() { vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);"
                   " gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";
  const char* fs = "#version 460\nlayout(location = 0) out vec4 c; void main() { c = vec4(0.25, 0.5, 0.75, 1.0); }\n";
  Buffer readback = device.create_buffer({.label = "readback", .size = 4 * 4 * 4, .usage = BufferUsage::MapRead | BufferUsage::CopyDst});
  std::optional<CommandBuffer> draw_cb, copy_cb;
  {
    Texture target = device.create_texture({.label = "scoped target", .size = {4, 4},
                                            .usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc});
    RenderPipeline p = device.create_render_pipeline({
        .label = "solid", .layout = device.create_pipeline_layout({.label = "none"}),
        .vertex = {.module = shader(ShaderStage::Vertex, "s.vert", vs)},
        .fragment = FragmentState{.module = shader(ShaderStage::Fragment, "s.frag", fs), .targets = {{.format = TextureFormat::RGBA8Unorm}}}});
    CommandEncoder draw = device.create_command_encoder({.label = "draw"});
    {
      RenderPass pass = draw.begin_render_pass({.label = "solid", .color_attachments = {{.view = target.create_view()}}});
      pass.set_pipeline(p);
      pass.draw(3);
    }
    CommandEncoder copy = device.create_command_encoder({.label = "copy"});
    copy.copy_texture_to_buffer({.texture = target}, {.buffer = readback}, {4, 4, 1});
    copy_cb = copy.finish();
    draw_cb = draw.finish();
  }  // every handle to the texture and pipeline is gone here
  queue.submit(*draw_cb);
  queue.submit(*copy_cb);
  draw_cb.reset();
  copy_cb.reset();
  auto bytes = readback.map_read();
  for (size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(std::to_integer<int>(bytes[4 * i + 0]), 64);
    EXPECT_EQ(std::to_integer<int>(bytes[4 * i + 1]), 128);
    EXPECT_EQ(std::to_integer<int>(bytes[4 * i + 2]), 191);
  }
}

}  // namespace
}  // namespace specula::gpu::testing

namespace specula::gpu::testing {
namespace {

class QueueTest : public GpuTest {};

TEST_F(QueueTest, WorkDoneCallbackRunsOnceTheWorkIsDoneAndTimestampsAdvance) {
  Buffer a = device.create_buffer({.label = "a", .size = 1 << 20, .usage = BufferUsage::CopySrc | BufferUsage::CopyDst});
  Buffer b = device.create_buffer({.label = "b", .size = 1 << 20, .usage = BufferUsage::CopySrc | BufferUsage::CopyDst});
  QuerySet stamps = device.create_query_set({.label = "stamps", .count = 2});
  CommandEncoder enc = device.create_command_encoder({.label = "copy"});
  enc.write_timestamp(stamps, 0);
  enc.copy_buffer_to_buffer(a, 0, b, 0, 1 << 20);
  enc.write_timestamp(stamps, 1);
  queue.submit(enc.finish());
  int calls = 0;
  queue.on_submitted_work_done([&] { ++calls; });
  device.poll(true);
  EXPECT_EQ(calls, 1);
  device.poll(true);
  EXPECT_EQ(calls, 1);  // once only
  const std::vector<uint64_t> ns = stamps.read_timestamps_ns();
  ASSERT_EQ(ns.size(), 2u);
  EXPECT_GT(ns[0], 0u);
  EXPECT_GE(ns[1], ns[0]);
  // With nothing in flight the callback runs at once.
  queue.on_submitted_work_done([&] { ++calls; });
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace specula::gpu::testing
