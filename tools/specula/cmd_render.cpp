// specula render SCENE.json -o OUT.png: renders a scene file headless with the forward renderer
// (docs/commands/render.md). Deterministic: frame N is the scene at N / 30 s.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "probe_budget_options.h"
#include "profile/traced_probes.h"
#include "core/error.h"
#include "core/image.h"
#include "gpu/instance.h"
#include "render/scene_session.h"

namespace {

struct RenderArgs {
  std::string scene;
  std::string output;
  uint64_t frame = 0;
  uint64_t frames = 1;
  uint32_t width = 960, height = 540;
  std::string camera;
  std::string batching = "sorted";
  uint32_t msaa = 1;
  std::string shader_variants = "on";
  uint32_t atlas_gutter = specula::render::AtlasSettings{}.gutter;
  specula::cli::BudgetArgs budget;
  bool json = false;
};

// out.png with several frames: out_0007.png for frame 7.
std::filesystem::path numbered(const std::filesystem::path& output, uint64_t frame) {
  std::filesystem::path p = output;
  p.replace_filename(fmt::format("{}_{:04d}{}", output.stem().string(), frame, output.extension().string()));
  return p;
}

int run_render(const RenderArgs& args) {
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "render"});
  if (args.batching == "bindless") throw std::runtime_error(specula::render::bindless_refusal(adapter.info().name, device.features()));
  specula::render::RenderOptions options;
  specula::render::apply_batching(specula::render::parse_batching(args.batching), options);
  options.atlas.gutter = args.atlas_gutter;
  options.msaa = args.msaa;
  options.shader_variants = args.shader_variants == "on";
  const std::vector<specula::profile::ProbeChoice> choices = specula::cli::choose_budgeted_probes(
      device, queue,
      {.scene = args.scene, .adapter = adapter.info().name, .camera = args.camera, .frame = args.frame,
       .width = args.width, .height = args.height},
      args.budget, options);
  if (!args.json) specula::cli::print_choices(stdout, choices);
  specula::render::SceneSession session(device, queue, args.scene,
                                        {.width = args.width, .height = args.height, .camera = args.camera,
                                         .probe_overrides = specula::profile::overrides_of(choices)});
  specula::profile::TracedProbes traced_probes;  // for probes with "render": "traced"
  options.probe_texels = &traced_probes;
  nlohmann::json frames = nlohmann::json::array();
  for (uint64_t f = args.frame; f < args.frame + args.frames; ++f) {
    const specula::render::RenderedFrame frame = session.render(f, options);
    const std::filesystem::path out = args.frames > 1 ? numbered(args.output, f) : std::filesystem::path(args.output);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    // The bytes are already sRGB-encoded by the sRGB target: store them as they are.
    specula::save_image(out, specula::image_from_rgba8(frame.rgba.data(), int(frame.width), int(frame.height)),
                        specula::Encoding::Linear);
    frames.push_back({{"output", out.string()}, {"frame", f}, {"time_seconds", specula::frame::frame_time(f)},
                      {"draws", frame.stats.drawn}, {"culled", frame.stats.culled}, {"triangles", frame.stats.triangles}});
    if (!args.json)
      fmt::print("{}: frame {} ({:.3f} s), {} draws, {} culled, {} triangles\n", out.string(), f,
                 specula::frame::frame_time(f), frame.stats.drawn, frame.stats.culled, frame.stats.triangles);
  }
  // The scene's textures setting kept these uncompressed (docs/compression.md, "In the engine").
  for (const auto* stats : {&session.renderer().texture_compression(), &session.renderer().atlas_compression()})
    for (const std::string& note : stats->notes) fmt::print(stderr, "specula render: {}\n", note);
  if (args.json)
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"adapter", adapter.info().name}, {"width", args.width},
                                      {"height", args.height}, {"frames", frames},
                                      {"probe_choices", specula::cli::choices_json(choices)}}.dump(2));
  return 0;
}

const specula::cli::SpeculaCommand kRender([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("render", "Render a scene file with the forward renderer (headless, deterministic)");
  auto args = std::make_shared<RenderArgs>();
  cmd->add_option("scene", args->scene, "Scene file (docs/scene-format.md)")->required();
  cmd->add_option("-o,--output", args->output, "Output image (PNG; EXR keeps the 8-bit sRGB values)")->required();
  cmd->add_option("--frame", args->frame, "First frame to render (time = frame / 30 s)")->capture_default_str();
  cmd->add_option("--frames", args->frames, "Number of frames; more than one writes OUT_NNNN.ext")
      ->check(CLI::Range(uint64_t{1}, uint64_t{100000}))->capture_default_str();
  cmd->add_option("--width", args->width, "Image width")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--height", args->height, "Image height")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--camera", args->camera, "Name of the camera entity (default: the scene's)");
  cmd->add_option("--batching", args->batching, "none, sorted or atlas (docs/atlases.md); the pixels agree; bindless says what the device lacks")
      ->check(CLI::IsMember({"none", "sorted", "atlas", "bindless"}))->capture_default_str();
  cmd->add_option("--atlas-gutter", args->atlas_gutter, "Atlas gutter in texels (0 or a power of two)")
      ->check(CLI::IsMember({0u, 1u, 2u, 4u, 8u, 16u, 32u}))->capture_default_str();
  cmd->add_option("--msaa", args->msaa, "Samples per pixel of the camera pass (4: multisampled, resolved; probe passes take 1)")
      ->check(CLI::IsMember({1u, 4u}))->capture_default_str();
  cmd->add_option("--shader-variants", args->shader_variants,
                  "Surface pipelines specialized per material features and light count (off: one uber-shader; same images)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  specula::cli::add_budget_options(cmd, args->budget);
  cmd->add_flag("--json", args->json, "Print JSON instead of lines: frames and probe choices (docs/commands/render.md)");
  cmd->callback([args, &exit_code] { exit_code = run_render(*args); });
});

}  // namespace
