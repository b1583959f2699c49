// Each rule the layer validates before calling Vulkan: the typed error, a message naming the
// object's label and the rule, and (checked by GpuTest::TearDown) no validation-layer message,
// i.e. no Vulkan call was made with the invalid arguments.
#include "gpu_test_fixture.h"

namespace specula::gpu::testing {
namespace {

const char* kVertex = R"(#version 460
layout(location = 0) in vec2 position;
layout(set = 0, binding = 0) uniform Params { vec4 offset; };
void main() { gl_Position = vec4(position + offset.xy, 0.0, 1.0); }
)";
const char* kFragment = R"(#version 460
layout(location = 0) out vec4 color;
void main() { color = vec4(1.0); }
)";

class ValidationRulesTest : public GpuTest {
 protected:
  // Runs `f`, expects gpu::Error of `kind` whose message contains every fragment.
  template <typename F>
  void expect_error(ErrorKind kind, std::initializer_list<const char*> fragments, F&& f) {
    try {
      f();
      ADD_FAILURE() << "expected " << to_string(kind);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), kind) << e.what();
      for (const char* frag : fragments) EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what();
    }
  }

  BindGroupLayout uniform_layout() {
    return device.create_bind_group_layout(
        {.label = "params layout", .entries = {{0, ShaderStage::Vertex, BufferBindingLayout{.min_binding_size = 16}}}});
  }

  RenderPipeline pipeline(TextureFormat target = TextureFormat::RGBA8Unorm) {
    return device.create_render_pipeline({
        .label = "validated pipeline",
        .layout = device.create_pipeline_layout({.label = "one group", .bind_group_layouts = {uniform_layout()}}),
        .vertex = {.module = shader(ShaderStage::Vertex, "v.vert", kVertex),
                   .buffers = {{.array_stride = 8, .attributes = {{VertexFormat::Float32x2, 0, 0}}}}},
        .fragment = FragmentState{.module = shader(ShaderStage::Fragment, "f.frag", kFragment), .targets = {{.format = target}}},
    });
  }

  Texture target(TextureFormat format = TextureFormat::RGBA8Unorm) {
    return device.create_texture({.label = "target", .size = {4, 4}, .format = format, .usage = TextureUsage::RenderAttachment});
  }
};

TEST_F(ValidationRulesTest, WriteBufferNeedsCopyDst) {
  Buffer b = device.create_buffer({.label = "no copy dst", .size = 16, .usage = BufferUsage::Uniform});
  const std::array<float, 4> data{};
  expect_error(ErrorKind::MissingUsage, {"no copy dst", "CopyDst"},
               [&] { queue.write_buffer(b, 0, std::as_bytes(std::span(data))); });
}

TEST_F(ValidationRulesTest, MappableBuffersAreStagingOnly) {
  expect_error(ErrorKind::InvalidDescriptor, {"bad staging", "MapRead may only be combined with CopyDst"}, [&] {
    device.create_buffer({.label = "bad staging", .size = 16, .usage = BufferUsage::MapRead | BufferUsage::Vertex});
  });
}

TEST_F(ValidationRulesTest, VertexBufferNeedsVertexUsage) {
  Buffer b = device.create_buffer({.label = "uniform only", .size = 64, .usage = BufferUsage::Uniform});
  CommandEncoder enc = device.create_command_encoder();
  RenderPass pass = enc.begin_render_pass({.label = "pass", .color_attachments = {{.view = target().create_view()}}});
  expect_error(ErrorKind::MissingUsage, {"RenderPass 'pass'", "uniform only", "Vertex"}, [&] { pass.set_vertex_buffer(0, b); });
}

TEST_F(ValidationRulesTest, BindGroupMustMatchLayout) {
  BindGroupLayout layout = uniform_layout();
  Texture tex = device.create_texture({.label = "tex", .size = {4, 4}, .usage = TextureUsage::TextureBinding});
  expect_error(ErrorKind::BindGroupMismatch, {"BindGroup 'wrong type'", "binding 0 expects a buffer but got a texture view"},
               [&] { device.create_bind_group({.label = "wrong type", .layout = layout, .entries = {{0, tex.create_view()}}}); });
  expect_error(ErrorKind::BindGroupMismatch, {"'too few'", "has 0 entries but layout 'params layout' has 1"},
               [&] { device.create_bind_group({.label = "too few", .layout = layout}); });
  Buffer small = device.create_buffer({.label = "small", .size = 8, .usage = BufferUsage::Uniform});
  expect_error(ErrorKind::BindGroupMismatch, {"'too small'", "8 bytes bound, layout needs at least 16"}, [&] {
    device.create_bind_group({.label = "too small", .layout = layout, .entries = {{0, BufferBinding{small}}}});
  });
  Buffer storage = device.create_buffer({.label = "storage buffer", .size = 16, .usage = BufferUsage::Storage});
  expect_error(ErrorKind::MissingUsage, {"'no uniform'", "buffer 'storage buffer' lacks usage Uniform"}, [&] {
    device.create_bind_group({.label = "no uniform", .layout = layout, .entries = {{0, BufferBinding{storage}}}});
  });
}

TEST_F(ValidationRulesTest, FormatSupportIsChecked) {
  // No device can use a block-compressed format as a storage image.
  expect_error(ErrorKind::UnsupportedFormat, {"Texture 'bc storage'", "bc1-rgba-unorm cannot be used as a storage texture"}, [&] {
    device.create_texture({.label = "bc storage", .size = {4, 4}, .format = TextureFormat::Bc1RgbaUnorm,
                           .usage = TextureUsage::StorageBinding});
  });
  if (!adapter_.format_capabilities(TextureFormat::Etc2Rgb8Unorm).any()) {
    expect_error(ErrorKind::UnsupportedFormat, {"'etc2'", "etc2-rgb8unorm"}, [&] {
      device.create_texture({.label = "etc2", .size = {4, 4}, .format = TextureFormat::Etc2Rgb8Unorm,
                             .usage = TextureUsage::TextureBinding});
    });
  }
}

TEST_F(ValidationRulesTest, PipelineTargetsMustMatchAttachments) {
  RenderPipeline p = pipeline(TextureFormat::RGBA8Unorm);
  Texture hdr = target(TextureFormat::RGBA16Float);
  CommandEncoder enc = device.create_command_encoder();
  RenderPass pass = enc.begin_render_pass({.label = "hdr pass", .color_attachments = {{.view = hdr.create_view()}}});
  expect_error(ErrorKind::IncompatibleAttachments,
               {"RenderPass 'hdr pass'", "validated pipeline", "rgba8unorm in the pipeline but rgba16float in the pass"},
               [&] { pass.set_pipeline(p); });
}

TEST_F(ValidationRulesTest, MultisampledTexturesAreAttachmentsResolvedByMatchingPipelines) {
  expect_error(ErrorKind::InvalidDescriptor, {"Texture 'sampled msaa'", "usage RenderAttachment alone"}, [&] {
    device.create_texture({.label = "sampled msaa", .size = {4, 4}, .sample_count = 4,
                           .usage = TextureUsage::RenderAttachment | TextureUsage::TextureBinding});
  });
  expect_error(ErrorKind::InvalidDescriptor, {"Texture 'three'", "sample_count 3 is not supported"}, [&] {
    device.create_texture({.label = "three", .size = {4, 4}, .sample_count = 3, .usage = TextureUsage::RenderAttachment});
  });
  Texture msaa = device.create_texture(
      {.label = "msaa", .size = {4, 4}, .sample_count = 4, .usage = TextureUsage::RenderAttachment});
  Texture other = device.create_texture(
      {.label = "other msaa", .size = {4, 4}, .sample_count = 4, .usage = TextureUsage::RenderAttachment});
  Texture resolved = target();
  CommandEncoder enc = device.create_command_encoder();
  expect_error(ErrorKind::IncompatibleAttachments, {"resolve target 'other msaa view'", "the resolve target is multisampled"},
               [&] {
                 enc.begin_render_pass({.label = "bad resolve",
                                        .color_attachments = {{.view = msaa.create_view(), .resolve_target = other.create_view()}}});
               });
  RenderPass pass = enc.begin_render_pass(
      {.label = "msaa pass", .color_attachments = {{.view = msaa.create_view(), .resolve_target = resolved.create_view()}}});
  expect_error(ErrorKind::IncompatibleAttachments,
               {"RenderPass 'msaa pass'", "sample count is 1 in the pipeline but 4 in the pass"},
               [&] { pass.set_pipeline(pipeline()); });
}

TEST_F(ValidationRulesTest, DrawNeedsPipelineBindGroupsAndVertexBuffers) {
  RenderPipeline p = pipeline();
  Buffer vbo = device.create_buffer({.label = "vbo", .size = 24, .usage = BufferUsage::Vertex});
  Buffer ubo = device.create_buffer({.label = "ubo", .size = 16, .usage = BufferUsage::Uniform});
  BindGroup group = device.create_bind_group({.label = "params", .layout = uniform_layout(), .entries = {{0, BufferBinding{ubo}}}});
  BindGroupLayout other_layout = device.create_bind_group_layout(
      {.label = "other layout", .entries = {{0, ShaderStage::Fragment, BufferBindingLayout{}}}});
  BindGroup other = device.create_bind_group({.label = "other", .layout = other_layout, .entries = {{0, BufferBinding{ubo}}}});

  CommandEncoder enc = device.create_command_encoder();
  RenderPass pass = enc.begin_render_pass({.label = "draws", .color_attachments = {{.view = target().create_view()}}});
  expect_error(ErrorKind::MissingPipeline, {"draw before set_pipeline"}, [&] { pass.draw(3); });
  pass.set_pipeline(p);
  expect_error(ErrorKind::MissingVertexBuffer, {"RenderPass 'draws'", "vertex buffer slot 0", "validated pipeline"},
               [&] { pass.draw(3); });
  pass.set_vertex_buffer(0, vbo);
  expect_error(ErrorKind::MissingBindGroup, {"bind group at index 0", "params layout"}, [&] { pass.draw(3); });
  pass.set_bind_group(0, other);
  expect_error(ErrorKind::IncompatibleBindGroup, {"bind group 'other' at index 0 does not match layout 'params layout'"},
               [&] { pass.draw(3); });
  pass.set_bind_group(0, group);
  expect_error(ErrorKind::OutOfBounds, {"reads 4 vertices of vertex buffer slot 0 ('vbo') past its end"}, [&] { pass.draw(4); });
  expect_error(ErrorKind::MissingIndexBuffer, {"draw_indexed without set_index_buffer"}, [&] { pass.draw_indexed(3); });
  pass.draw(3);  // now valid
}

TEST_F(ValidationRulesTest, CopiesStayInBounds) {
  Texture tex = device.create_texture({.label = "small texture", .size = {4, 4}, .usage = TextureUsage::CopySrc});
  Buffer out = device.create_buffer({.label = "readback", .size = 64, .usage = BufferUsage::MapRead | BufferUsage::CopyDst});
  CommandEncoder enc = device.create_command_encoder({.label = "copies"});
  expect_error(ErrorKind::OutOfBounds, {"CommandEncoder 'copies'", "exceeds mip 0 of 'small texture'"},
               [&] { enc.copy_texture_to_buffer({.texture = tex}, {.buffer = out}, {8, 4, 1}); });
  Buffer upload = device.create_buffer({.label = "upload", .size = 64, .usage = BufferUsage::MapWrite | BufferUsage::CopySrc});
  expect_error(ErrorKind::MissingUsage, {"texture 'small texture' lacks usage CopyDst"}, [&] {
    enc.copy_buffer_to_texture({.buffer = upload}, {.texture = tex}, {4, 4, 1});
  });
}

TEST_F(ValidationRulesTest, EncoderRejectsCommandsWhilePassIsOpen) {
  Buffer a = device.create_buffer({.label = "a", .size = 16, .usage = BufferUsage::CopySrc | BufferUsage::CopyDst});
  CommandEncoder enc = device.create_command_encoder({.label = "busy"});
  RenderPass pass = enc.begin_render_pass({.label = "open", .color_attachments = {{.view = target().create_view()}}});
  expect_error(ErrorKind::InvalidState, {"while a pass is open"}, [&] { enc.copy_buffer_to_buffer(a, 0, a, 8, 4); });
}

}  // namespace
}  // namespace specula::gpu::testing
