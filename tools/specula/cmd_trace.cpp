// specula trace SCENE.json -o REF.exr: the ray-traced reference of the camera view
// (docs/commands/trace.md). EXR/HDR outputs hold linear radiance; PNG/JPEG hold the display image
// (Reinhard, then sRGB), the encoding `specula render` writes.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "command_registry.h"
#include "core/image.h"
#include "frame/scene_frames.h"
#include "raytrace/frame_tracer.h"
#include "raytrace/trace_image.h"

namespace {

struct TraceArgs {
  std::string scene, output;
  uint64_t frame = 0;
  uint32_t spp = 1, width = 0, height = 0;
  int threads = 0, max_depth = 4;
};

bool is_linear_format(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr" || ext == ".hdr";
}

int run_trace(const TraceArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const specula::frame::FrameData frame =
      specula::frame::load_frame(a.scene, {.frame = a.frame, .width = a.width, .height = a.height});
  const specula::raytrace::FrameTracer tracer(frame, {.max_depth = a.max_depth});
  const specula::Image image = specula::raytrace::trace_image(tracer, {.spp = a.spp, .threads = a.threads, .progress = true});
  if (is_linear_format(a.output))
    specula::save_image(a.output, image, specula::Encoding::Linear);
  else
    specula::save_image(a.output, specula::raytrace::tone_mapped(image), specula::Encoding::Srgb);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s frame %llu -> %s (%ux%u, %u spp, %llu triangles) in %.2f s\n", a.scene.c_str(),
              static_cast<unsigned long long>(a.frame), a.output.c_str(), frame.camera.width, frame.camera.height, a.spp,
              static_cast<unsigned long long>(tracer.scene().triangle_count()), seconds);
  return 0;
}

const specula::cli::SpeculaCommand kTrace([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("trace", "Ray trace the camera view of a scene (Embree): the ground-truth image");
  auto a = std::make_shared<TraceArgs>();
  cmd->add_option("SCENE", a->scene, "Scene file (scenes/*.json)")->required();
  cmd->add_option("-o,--output", a->output, "Output image: EXR/HDR linear radiance, PNG/JPEG tone-mapped sRGB")->required();
  cmd->add_option("--frame", a->frame, "Frame index (animation time = frame / 30 s)")->capture_default_str();
  cmd->add_option("--spp", a->spp, "Rays per pixel: 1 = the pixel centre, more = jittered")->check(CLI::Range(1u, 4096u))->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--max-depth", a->max_depth, "Mirror bounces traced before a reflection reads the environment")
      ->check(CLI::Range(0, 64))->capture_default_str();
  cmd->add_option("--width", a->width, "Image width (default: the scene extract's)")->check(CLI::Range(1u, 16384u));
  cmd->add_option("--height", a->height, "Image height")->check(CLI::Range(1u, 16384u));
  cmd->callback([a, &exit_code] { exit_code = run_trace(*a); });
});

}  // namespace
