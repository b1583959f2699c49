// The six faces of a cube texture rendered with multiview (view mask 0x3F) and with six passes
// give identical bytes; a compute shader then samples the cube at face centres, across an edge
// and at a corner, where seamless filtering must average the adjacent faces.
#include <array>
#include <cmath>

#include "gpu/multiview_emulation.h"
#include "gpu_test_fixture.h"

namespace specula::gpu::testing {
namespace {

constexpr uint32_t kFace = 16;

// Face colours (+x, -x, +y, -y, +z, -z): distinct, and their averages are exact in 8 bits' reach.
const std::array<std::array<float, 4>, 6> kFaceColors = {{
    {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1}}};

const char* kFaceVertex = R"(#version 460
#include "common/fullscreen.glsl"
#include "common/multiview.glsl"
layout(location = 0) out vec2 v_uv;
layout(location = 1) out flat int v_view;
void main() {
  vec2 p = fullscreen_position(gl_VertexIndex);
  v_uv = p * 0.5 + 0.5;
  v_view = SPECULA_VIEW_INDEX;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* kFaceFragment = R"(#version 460
layout(location = 0) in vec2 v_uv;
layout(location = 1) in flat int v_view;
layout(location = 0) out vec4 color;
layout(push_constant) uniform Push { vec4 faces[6]; int face; float gradient; } pc;
void main() {
  int face = MULTIVIEW == 1 ? v_view : pc.face;
  color = pc.faces[face] * (1.0 - pc.gradient) + pc.gradient * vec4(v_uv, float(face) / 5.0, 1.0);
}
)";

struct FacePush {
  std::array<std::array<float, 4>, 6> faces;
  int32_t face;
  float gradient;
};

class CubeMultiviewTest : public GpuTest {
 protected:
  Texture make_cube(const char* label) {
    return device.create_texture({.label = label, .size = {kFace, kFace, 6}, .format = TextureFormat::RGBA8Unorm,
                                  .usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc | TextureUsage::TextureBinding});
  }

  RenderPipeline face_pipeline(bool multiview) {
    PipelineLayout layout = device.create_pipeline_layout(
        {.label = "faces", .push_constant_ranges = {{ShaderStage::Fragment, 0, sizeof(FacePush)}}});
    return device.create_render_pipeline({
        .label = multiview ? "faces multiview" : "faces single",
        .layout = layout,
        .vertex = {.module = device.create_shader_module({.source = {.stage = ShaderStage::Vertex, .path = "face.vert", .code = kFaceVertex, .defines = {{"MULTIVIEW", multiview ? "1" : "0"}}}})},
        .fragment = FragmentState{.module = device.create_shader_module(
                                      {.source = {.stage = ShaderStage::Fragment, .path = "face.frag", .code = kFaceFragment,
                                                  .defines = {{"MULTIVIEW", multiview ? "1" : "0"}}}}),
                                  .targets = {{.format = TextureFormat::RGBA8Unorm}}},
        .multiview_mask = multiview ? 0x3Fu : 0u,
    });
  }

  // Renders all six faces either in one multiview pass or in six single-layer passes.
  void render_faces(const Texture& cube, bool multiview, float gradient) {
    RenderPipeline pipeline = face_pipeline(multiview);
    CommandEncoder enc = device.create_command_encoder({.label = "faces"});
    FacePush push{kFaceColors, 0, gradient};
    if (multiview) {
      RenderPass pass = enc.begin_render_pass(
          {.label = "multiview", .color_attachments = {{.view = cube.create_view({.dimension = TextureViewDimension::D2Array})}},
           .view_mask = 0x3F});
      pass.set_pipeline(pipeline);
      pass.set_push_constants(ShaderStage::Fragment, 0, push);
      pass.draw(3);
    } else {
      for (uint32_t face = 0; face < 6; ++face) {
        RenderPass pass = enc.begin_render_pass(
            {.label = "face", .color_attachments = {{.view = cube.create_view({.base_array_layer = face, .array_layer_count = 1})}}});
        pass.set_pipeline(pipeline);
        push.face = int32_t(face);
        pass.set_push_constants(ShaderStage::Fragment, 0, push);
        pass.draw(3);
      }
    }
    queue.submit(enc.finish());
  }
};

TEST_F(CubeMultiviewTest, MultiviewEqualsSixPasses) {
  Texture a = make_cube("multiview cube"), b = make_cube("six-pass cube");
  render_faces(a, true, 0.5f);
  render_faces(b, false, 0.5f);
  const std::vector<std::byte> pa = queue.read_texture(a, 0, 0, 6), pb = queue.read_texture(b, 0, 0, 6);
  ASSERT_EQ(pa.size(), size_t(kFace * kFace * 4 * 6));
  EXPECT_EQ(pa, pb);
  // Each face is different from the others (the view index really selects the face).
  const size_t face_bytes = kFace * kFace * 4;
  for (int f = 1; f < 6; ++f)
    EXPECT_NE(std::vector<std::byte>(pa.begin(), pa.begin() + face_bytes),
              std::vector<std::byte>(pa.begin() + f * face_bytes, pa.begin() + (f + 1) * face_bytes));
}

const char* kSampleCompute = R"(#version 460
layout(local_size_x = 1) in;
layout(set = 0, binding = 0) uniform textureCube cube;
layout(set = 0, binding = 1) uniform sampler linear;
layout(set = 0, binding = 2) readonly buffer Dirs { vec4 dirs[]; };
layout(set = 0, binding = 3) writeonly buffer Out { vec4 result[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  result[i] = textureLod(samplerCube(cube, linear), dirs[i].xyz, 0.0);
}
)";

TEST_F(CubeMultiviewTest, SeamlessSamplingAtCentresEdgeAndCorner) {
  Texture cube = make_cube("uniform faces");
  render_faces(cube, true, 0.0f);

  const float s = 1.0f / std::sqrt(2.0f), t = 1.0f / std::sqrt(3.0f);
  const std::vector<std::array<float, 4>> dirs = {
      {1, 0, 0, 0}, {-1, 0, 0, 0}, {0, 1, 0, 0}, {0, -1, 0, 0}, {0, 0, 1, 0}, {0, 0, -1, 0},
      {s, s, 0, 0},  // edge between +x and +y
      {t, t, t, 0},  // corner of +x, +y, +z
  };
  Buffer dir_buffer = buffer_with(dirs, BufferUsage::Storage, "directions");
  Buffer out = device.create_buffer({.label = "samples", .size = dirs.size() * 16, .usage = BufferUsage::Storage | BufferUsage::CopySrc});

  BindGroupLayout bgl = device.create_bind_group_layout({
      .label = "cube sampling",
      .entries = {{0, ShaderStage::Compute, TextureBindingLayout{.view_dimension = TextureViewDimension::Cube}},
                  {1, ShaderStage::Compute, SamplerBindingLayout{}},
                  {2, ShaderStage::Compute, BufferBindingLayout{.type = BufferBindingType::ReadOnlyStorage}},
                  {3, ShaderStage::Compute, BufferBindingLayout{.type = BufferBindingType::Storage}}}});
  BindGroup group = device.create_bind_group({
      .label = "cube sampling",
      .layout = bgl,
      .entries = {{0, cube.create_view({.dimension = TextureViewDimension::Cube})},
                  {1, device.create_sampler(SamplerDescriptor::linear_clamp())},
                  {2, BufferBinding{dir_buffer}},
                  {3, BufferBinding{out}}}});
  ComputePipeline pipeline = device.create_compute_pipeline({
      .label = "sample cube",
      .layout = device.create_pipeline_layout({.label = "sample cube", .bind_group_layouts = {bgl}}),
      .module = shader(ShaderStage::Compute, "sample_cube.comp", kSampleCompute)});
  CommandEncoder enc = device.create_command_encoder({.label = "sample"});
  {
    ComputePass pass = enc.begin_compute_pass({.label = "sample cube"});
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, group);
    pass.dispatch(uint32_t(dirs.size()));
  }
  queue.submit(enc.finish());
  const std::vector<std::array<float, 4>> got = read_as<std::array<float, 4>>(out);

  // Analytic expectations: a face centre is that face's colour; exactly on an edge the 2x2
  // footprint straddles both faces equally; at a corner the three faces meet (Vulkan spec,
  // "Cube Map Edge Handling": the missing corner texel is the average of the three).
  auto mix = [](std::initializer_list<int> faces) {
    std::array<float, 4> c{};
    for (int f : faces)
      for (int k = 0; k < 4; ++k) c[k] += kFaceColors[f][k] / float(faces.size());
    return c;
  };
  const std::vector<std::array<float, 4>> expected = {kFaceColors[0], kFaceColors[1], kFaceColors[2], kFaceColors[3],
                                                      kFaceColors[4], kFaceColors[5], mix({0, 2}), mix({0, 2, 4})};
  const char* names[] = {"+x", "-x", "+y", "-y", "+z", "-z", "edge +x+y", "corner +x+y+z"};
  // 8-bit texels, filtered with the device's subTexelPrecisionBits: a few 1/255 steps at most.
  const float tolerance = 3.0f / 255.0f;
  for (size_t i = 0; i < dirs.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(got[i][k], expected[i][k], tolerance) << names[i] << " channel " << k;
}

}  // namespace
}  // namespace specula::gpu::testing

namespace specula::gpu::testing {
namespace {

class MultiviewProbeTest : public GpuTest {};

// Canary for the driver defect behind multiview emulation: Mesa 22.3's lavapipe puts every view
// into layer 0. If a newer Mesa fixes it, this test says so and the emulation stays unused.
TEST_F(MultiviewProbeTest, DetectsLavapipeLayerDefect) {
  const bool native = detail::multiview_is_native(device);
  std::printf("adapter '%s' (%s): native multiview %s\n", adapter_.info().name.c_str(), adapter_.info().driver.c_str(),
              native ? "works" : "is broken, emulated");
  if (adapter_.info().driver.find("Mesa 22.3") != std::string::npos) {
    EXPECT_FALSE(native);
  }
}

}  // namespace
}  // namespace specula::gpu::testing
