#include "render/procedural_demo.h"

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>

#include "frame/procedural_mesh.h"
#include "gpu/render_pass.h"
#include "render/mip_chain.h"

namespace specula::render {
namespace {

using namespace specula::gpu;

// std140 mirror of shaders/demo/frame.glsl.
struct FrameUniforms {
  std::array<glm::mat4, 6> view_proj;
  glm::vec4 eye;
  glm::vec4 light_dir;
  glm::vec4 light_color;
};
struct ObjectPush {
  glm::mat4 model;
  glm::vec4 tint;
};

constexpr TextureFormat kColorFormat = TextureFormat::RGBA8UnormSrgb;
constexpr TextureFormat kDepthFormat = TextureFormat::Depth32Float;
constexpr float kNear = 0.05f, kFar = 100.0f;
constexpr float kSkyRadius = 60.0f;  // inside kFar, outside everything else
const glm::vec3 kSphereCentre{-0.45f, 0.0f, 0.0f};
constexpr uint32_t kAllFaces = 0x3F;  // multiview: the six cube faces

// Cube faces +x, -x, +y, -y, +z, -z: forward and up as in the GL/Vulkan cube map face table, so
// that with a y-up projection and Vulkan's y-down framebuffer each image is laid out exactly as
// the sampler expects (row 0 = t 0).
glm::mat4 cube_face_view(int face, glm::vec3 eye) {
  static const glm::vec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  return glm::lookAt(eye, eye + forward[face], up[face]);
}

// 8x8 checks with a thin dark grout line: shows texture filtering and mip selection.
MipLevel checker_texture() {
  constexpr uint32_t kSize = 256, kChecks = 8, kCell = kSize / kChecks;
  MipLevel m{kSize, kSize, std::vector<uint8_t>(kSize * kSize * 4)};
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      const bool odd = ((x / kCell) + (y / kCell)) % 2;
      const bool grout = x % kCell < 2 || y % kCell < 2;
      const std::array<uint8_t, 3> c = grout ? std::array<uint8_t, 3>{40, 38, 36}
                                       : odd ? std::array<uint8_t, 3>{230, 132, 52}
                                             : std::array<uint8_t, 3>{242, 230, 205};
      uint8_t* p = &m.rgba[(size_t(y) * kSize + x) * 4];
      p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
    }
  return m;
}

struct GpuMesh {
  Buffer vertices, indices;
  uint32_t index_count = 0;
};

GpuMesh upload(const Device& device, Queue& queue, const frame::MeshData& mesh, const char* label) {
  GpuMesh g;
  g.vertices = device.create_buffer({.label = std::string(label) + " vertices", .size = mesh.vertices.size() * sizeof(frame::MeshVertex),
                                     .usage = BufferUsage::Vertex | BufferUsage::CopyDst});
  g.indices = device.create_buffer({.label = std::string(label) + " indices", .size = mesh.indices.size() * 4,
                                    .usage = BufferUsage::Index | BufferUsage::CopyDst});
  queue.write_buffer(g.vertices, 0, std::as_bytes(std::span(mesh.vertices)));
  queue.write_buffer(g.indices, 0, std::as_bytes(std::span(mesh.indices)));
  g.index_count = uint32_t(mesh.indices.size());
  return g;
}

struct Draw {
  const GpuMesh* mesh;
  const RenderPipeline* pipeline;
  const BindGroup* material;  // null for the sky
  ObjectPush push;
};

void record_draws(RenderPass& pass, const BindGroup& frame, const std::vector<Draw>& draws) {
  pass.set_bind_group(0, frame);
  for (const Draw& d : draws) {
    pass.set_pipeline(*d.pipeline);
    if (d.material) pass.set_bind_group(1, *d.material);
    pass.set_vertex_buffer(0, d.mesh->vertices);
    pass.set_index_buffer(d.mesh->indices, IndexFormat::Uint32);
    pass.set_push_constants(ShaderStage::Vertex | ShaderStage::Fragment, 0, d.push);
    pass.draw_indexed(d.mesh->index_count);
  }
}

}  // namespace

struct ProceduralDemo::Resources {
  const Device& device;
  Queue& queue;
  DemoOptions options;
  GpuMesh cube, sphere;
  Texture checker, env_color, env_depth, color, depth;
  RenderPipeline lit_env, sky_env, lit, sky, mirror;
  BindGroup checker_material, env_material, env_frame_group, main_frame_group;
  glm::vec3 eye;
};

ProceduralDemo::~ProceduralDemo() = default;

ProceduralDemo::ProceduralDemo(const Device& device, Queue& queue, const DemoOptions& options) {
  // --- resources ---
  const GpuMesh cube = upload(device, queue, frame::make_cube(), "cube");
  const GpuMesh sphere = upload(device, queue, frame::make_uv_sphere(options.sphere_rings, 2 * options.sphere_rings), "sphere");
  const std::vector<MipLevel> mips = build_srgb_mip_chain(checker_texture());
  Texture checker = device.create_texture({.label = "checker", .size = {mips[0].width, mips[0].height},
                                           .mip_level_count = uint32_t(mips.size()), .format = TextureFormat::RGBA8UnormSrgb,
                                           .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
  for (uint32_t level = 0; level < mips.size(); ++level)
    queue.write_texture({.texture = checker, .mip_level = level}, std::as_bytes(std::span(mips[level].rgba)), {},
                        {mips[level].width, mips[level].height, 1});
  const uint32_t env = options.environment_size;
  Texture env_color = device.create_texture({.label = "sphere environment", .size = {env, env, 6}, .format = kColorFormat,
                                             .usage = TextureUsage::RenderAttachment | TextureUsage::TextureBinding});
  Texture env_depth = device.create_texture({.label = "environment depth", .size = {env, env, 6}, .format = kDepthFormat,
                                             .usage = TextureUsage::RenderAttachment});
  Texture color = device.create_texture({.label = "demo image", .size = {options.width, options.height}, .format = kColorFormat,
                                         .usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc});
  Texture depth = device.create_texture({.label = "demo depth", .size = {options.width, options.height}, .format = kDepthFormat,
                                         .usage = TextureUsage::RenderAttachment});

  // --- binding model: set 0 per-frame uniforms, set 1 the material's texture ---
  const ShaderStage vf = ShaderStage::Vertex | ShaderStage::Fragment;
  BindGroupLayout frame_layout = device.create_bind_group_layout(
      {.label = "frame", .entries = {{0, vf, BufferBindingLayout{.min_binding_size = sizeof(FrameUniforms)}}}});
  BindGroupLayout texture_layout = device.create_bind_group_layout(
      {.label = "albedo", .entries = {{0, ShaderStage::Fragment, TextureBindingLayout{}},
                                      {1, ShaderStage::Fragment, SamplerBindingLayout{}}}});
  BindGroupLayout cube_layout = device.create_bind_group_layout(
      {.label = "environment", .entries = {{0, ShaderStage::Fragment, TextureBindingLayout{.view_dimension = TextureViewDimension::Cube}},
                                           {1, ShaderStage::Fragment, SamplerBindingLayout{}}}});
  const PushConstantRange push_range{vf, 0, sizeof(ObjectPush)};
  PipelineLayout lit_layout = device.create_pipeline_layout(
      {.label = "lit", .bind_group_layouts = {frame_layout, texture_layout}, .push_constant_ranges = {push_range}});
  PipelineLayout sky_layout = device.create_pipeline_layout(
      {.label = "sky", .bind_group_layouts = {frame_layout}, .push_constant_ranges = {push_range}});
  PipelineLayout mirror_layout = device.create_pipeline_layout(
      {.label = "mirror", .bind_group_layouts = {frame_layout, cube_layout}, .push_constant_ranges = {push_range}});

  auto module = [&](ShaderStage stage, const char* path) {
    return device.create_shader_module({.source = {.stage = stage, .path = path}});
  };
  const ShaderModule mesh_vs = module(ShaderStage::Vertex, "demo/mesh.vert");
  const VertexBufferLayout vertex_layout{.array_stride = sizeof(frame::MeshVertex),
                                         .attributes = {{VertexFormat::Float32x3, offsetof(frame::MeshVertex, position), 0},
                                                        {VertexFormat::Float32x3, offsetof(frame::MeshVertex, normal), 1},
                                                        {VertexFormat::Float32x2, offsetof(frame::MeshVertex, uv), 2}}};
  auto pipeline = [&](const char* label, const PipelineLayout& layout, const char* fragment, uint32_t view_mask) {
    return device.create_render_pipeline({
        .label = label, .layout = layout, .vertex = {.module = mesh_vs, .buffers = {vertex_layout}},
        .fragment = FragmentState{.module = module(ShaderStage::Fragment, fragment), .targets = {{.format = kColorFormat}}},
        .depth_stencil = DepthStencilState{.format = kDepthFormat, .depth_compare = CompareFunction::LessEqual},
        .multiview_mask = view_mask});
  };

  const RenderPipeline lit_env = pipeline("lit (cube faces)", lit_layout, "demo/lit.frag", kAllFaces);
  const RenderPipeline sky_env = pipeline("sky (cube faces)", sky_layout, "demo/sky.frag", kAllFaces);
  const RenderPipeline lit = pipeline("lit", lit_layout, "demo/lit.frag", 0);
  const RenderPipeline sky = pipeline("sky", sky_layout, "demo/sky.frag", 0);
  const RenderPipeline mirror = pipeline("mirror", mirror_layout, "demo/mirror.frag", 0);

  Sampler trilinear = device.create_sampler({.label = "trilinear repeat", .address_mode_u = AddressMode::Repeat,
                                             .address_mode_v = AddressMode::Repeat, .mag_filter = FilterMode::Linear,
                                             .min_filter = FilterMode::Linear, .mipmap_filter = FilterMode::Linear,
                                             .anisotropy_clamp = 8});
  BindGroup checker_material = device.create_bind_group(
      {.label = "checker", .layout = texture_layout, .entries = {{0, checker.create_view()}, {1, trilinear}}});
  BindGroup env_material = device.create_bind_group(
      {.label = "sphere environment", .layout = cube_layout,
       .entries = {{0, env_color.create_view({.dimension = TextureViewDimension::Cube})},
                   {1, device.create_sampler(SamplerDescriptor::linear_clamp("environment"))}}});

  // --- frame data ---
  const glm::vec4 light_dir{glm::normalize(glm::vec3(-0.5f, -1.0f, -0.35f)), 0.0f};
  const glm::vec4 light_color{2.2f, 2.1f, 1.9f, 0.25f};
  FrameUniforms env_frame{.eye = glm::vec4(kSphereCentre, 1), .light_dir = light_dir, .light_color = light_color};
  const glm::mat4 face_proj = glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, kNear, kFar);
  for (int f = 0; f < 6; ++f) env_frame.view_proj[f] = face_proj * cube_face_view(f, kSphereCentre);
  const glm::vec3 eye{0.9f, 0.95f, 4.3f};
  glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(48.0f), float(options.width) / float(options.height), kNear, kFar);
  proj[1][1] *= -1.0f;  // Vulkan's framebuffer y points down
  FrameUniforms main_frame{.eye = glm::vec4(eye, 1), .light_dir = light_dir, .light_color = light_color};
  main_frame.view_proj.fill(proj * glm::lookAt(eye, glm::vec3(0.35f, -0.15f, 0.0f), glm::vec3(0, 1, 0)));
  auto frame_group = [&](const FrameUniforms& u, const char* label) {
    Buffer b = device.create_buffer({.label = label, .size = sizeof(FrameUniforms), .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
    queue.write_buffer(b, 0, std::as_bytes(std::span(&u, 1)));
    return device.create_bind_group({.label = label, .layout = frame_layout, .entries = {{0, BufferBinding{b}}}});
  };
  const BindGroup env_frame_group = frame_group(env_frame, "environment frame");
  const BindGroup main_frame_group = frame_group(main_frame, "main frame");

  r_.reset(new Resources{device, queue, options, cube, sphere, checker, env_color, env_depth, color, depth,
                         lit_env, sky_env, lit, sky, mirror, checker_material, env_material, env_frame_group,
                         main_frame_group, eye});
}

DemoFrame ProceduralDemo::render(float time_seconds) {
  Resources& r = *r_;
  const GpuMesh &cube = r.cube, &sphere = r.sphere;
  const RenderPipeline &lit_env = r.lit_env, &sky_env = r.sky_env, &lit = r.lit, &sky = r.sky, &mirror = r.mirror;
  const BindGroup &checker_material = r.checker_material, &env_material = r.env_material;
  const glm::vec3 eye = r.eye;
  const Device& device = r.device;
  Queue& queue = r.queue;
  const DemoOptions& options = r.options;
  const glm::mat4 cube_model = glm::scale(glm::rotate(glm::translate(glm::mat4(1), {1.55f, -0.35f, 0.2f}),
                                                      0.5f * time_seconds + 0.5f, glm::normalize(glm::vec3(0.3f, 1, 0.2f))),
                                          glm::vec3(0.6f));
  const glm::mat4 floor_model = glm::scale(glm::translate(glm::mat4(1), {0, -1.05f, 0}), {8, 0.05f, 8});
  auto sky_at = [](glm::vec3 centre) { return glm::scale(glm::translate(glm::mat4(1), centre), glm::vec3(kSkyRadius)); };
  const glm::vec4 white{1, 1, 1, 1}, floor_tint{0.55f, 0.6f, 0.7f, 1};
  const std::vector<Draw> env_draws = {{&cube, &lit_env, &checker_material, {cube_model, white}},
                                       {&cube, &lit_env, &checker_material, {floor_model, floor_tint}},
                                       {&sphere, &sky_env, nullptr, {sky_at(kSphereCentre), white}}};
  const glm::mat4 sphere_model = glm::scale(glm::translate(glm::mat4(1), kSphereCentre), glm::vec3(0.95f));
  const std::vector<Draw> main_draws = {{&cube, &lit, &checker_material, {cube_model, white}},
                                        {&cube, &lit, &checker_material, {floor_model, floor_tint}},
                                        {&sphere, &mirror, &env_material, {sphere_model, glm::vec4(0.92f, 0.93f, 0.95f, 1)}},
                                        {&sphere, &sky, nullptr, {sky_at(eye), white}}};

  // --- record: the probe's cube map, then the camera view that reads it ---
  CommandEncoder encoder = device.create_command_encoder({.label = "demo frame"});
  {
    RenderPass pass = encoder.begin_render_pass(
        {.label = "sphere environment (multiview, 6 faces)",
         .color_attachments = {{.view = r.env_color.create_view({.dimension = TextureViewDimension::D2Array})}},
         .depth_stencil_attachment = RenderPassDepthStencilAttachment{
             .view = r.env_depth.create_view({.dimension = TextureViewDimension::D2Array})},
         .view_mask = kAllFaces});
    record_draws(pass, r.env_frame_group, env_draws);
  }
  {
    RenderPass pass = encoder.begin_render_pass(
        {.label = "main", .color_attachments = {{.view = r.color.create_view(), .clear_value = {0, 0, 0, 1}}},
         .depth_stencil_attachment = RenderPassDepthStencilAttachment{.view = r.depth.create_view()}});
    record_draws(pass, r.main_frame_group, main_draws);
  }
  CommandBuffer commands = encoder.finish();
  queue.submit(commands);

  DemoFrame frame{options.width, options.height, queue.read_texture(r.color), commands.pass_reports()};
  return frame;
}


DemoFrame render_procedural_demo(const Device& device, Queue& queue, const DemoOptions& options) {
  ProceduralDemo demo(device, queue, options);
  return demo.render(options.time_seconds);
}

}  // namespace specula::render
