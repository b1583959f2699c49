// specula evaluate SCENE.json -o DIR: every probe method x size x parallax on one frame, against
// the Embree reference and bakes; DIR/results.json, DIR/results.csv and DIR/tradeoff.png
// (docs/commands/evaluate.md, docs/probes.md).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.h"
#include "probe_budget_options.h"
#include "core/error.h"
#include "gpu/instance.h"
#include "profile/pareto.h"
#include "profile/probe_evaluation.h"
#include "profile/results_file.h"
#include "profile/tradeoff_plot.h"

namespace {

namespace profile = specula::profile;

struct EvaluateArgs {
  std::string scene, out;
  uint64_t frame = 0;
  std::string sizes = "64,128,256,512";
  std::string methods;  // empty: all
  std::string parallax = "both";
  float turn_degrees = 0.0f;
  uint32_t width = 320, height = 180, trace_spp = 1, bake_spp = 1;
  int threads = 0;
  bool frames = false;
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

int run_evaluate(const EvaluateArgs& a) {
  profile::EvaluationOptions o{.scene = a.scene, .frame = a.frame, .width = a.width, .height = a.height};
  o.sizes = specula::cli::parse_size_list(a.sizes, "--sizes");
  if (!a.methods.empty()) {
    o.methods.clear();
    for (const std::string& m : split(a.methods)) {
      try {
        o.methods.push_back(profile::parse_probe_method(m));
      } catch (const std::invalid_argument& e) {
        throw specula::InputError("--methods", e.what());
      }
    }
  }
  if (o.methods.empty()) throw specula::InputError("--methods", "no method given");
  o.parallax = a.parallax == "both" ? std::vector<bool>{false, true} : std::vector<bool>{a.parallax == "on"};
  o.turn_degrees = a.turn_degrees;
  o.trace_spp = a.trace_spp;
  o.bake_spp = a.bake_spp;
  o.threads = a.threads;
  const std::filesystem::path out = a.out;
  // The output directory first, so a bad -o fails before minutes of work, not after.
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw specula::InputError(out.string(), "cannot create the output directory" + (ec ? ": " + ec.message() : std::string()));
  if (a.frames) o.frames_dir = out / "frames";

  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "evaluate"});
  const std::vector<profile::MethodResult> results = profile::evaluate_probe_methods(device, queue, o);

  profile::write_results_json(out / "results.json", results);
  profile::write_results_csv(out / "results.csv", results);
  profile::plot_tradeoff(out / "tradeoff.png", results,
                         fmt::format("{} frame {}: reflection error against probe update time", a.scene, a.frame));
  fmt::print("{:<24} {:>5} {:>8} {:>9} {:>8} {:>10} {:>10} {:>12} {}\n", "method", "size", "parallax", "psnr_db", "rmse",
             "map_psnr", "update_ms", "memory", "pareto");
  const std::vector<size_t> front = profile::pareto_front(results);
  for (size_t i = 0; i < results.size(); ++i) {
    const profile::MethodResult& r = results[i];
    const bool on_front = std::find(front.begin(), front.end(), i) != front.end();
    fmt::print("{:<24} {:>5} {:>8} {:>9.2f} {:>8.4f} {:>10.2f} {:>10.3f} {:>12} {}\n", r.mapping, r.size,
               r.parallax ? "on" : "off", r.psnr_db, r.rmse, r.map_psnr_db, r.update_ms, r.memory_bytes,
               on_front ? "*" : "");
  }
  fmt::print("wrote {}/results.json, results.csv, tradeoff.png\n", out.string());
  return 0;
}

const specula::cli::SpeculaCommand kEvaluate([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("evaluate", "Measure every probe method and size against the ray-traced truth");
  auto a = std::make_shared<EvaluateArgs>();
  cmd->add_option("SCENE", a->scene, "Scene file with a probe and a mirror that reads it")->required();
  cmd->add_option("-o,--output", a->out, "Output directory (results.json, results.csv, tradeoff.png)")->required();
  cmd->add_option("--frame", a->frame, "Frame index (animation time = frame / 30 s)")->capture_default_str();
  cmd->add_option("--sizes", a->sizes, "Probe sizes N, comma separated")->capture_default_str();
  cmd->add_option("--methods", a->methods, "Methods, comma separated (default: all: the seven mappings and "
                                           "dual-paraboloid-direct; also dual-paraboloid-auto)");
  cmd->add_option("--parallax", a->parallax, "Box parallax: off, on or both")
      ->check(CLI::IsMember({"off", "on", "both"}))->capture_default_str();
  cmd->add_option("--turn", a->turn_degrees, "Camera yaw in degrees after the probe update (view dependence)")
      ->check(CLI::Range(-180.0f, 180.0f))->capture_default_str();
  cmd->add_option("--width", a->width, "Image width")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--height", a->height, "Image height")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--trace-spp", a->trace_spp, "Reference rays per pixel")->check(CLI::Range(1u, 1024u))->capture_default_str();
  cmd->add_option("--bake-spp", a->bake_spp, "Bake rays S (S x S per texel)")->check(CLI::Range(1u, 64u))->capture_default_str();
  cmd->add_option("--threads", a->threads, "Ray-tracing threads (0: all)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_flag("--frames", a->frames, "Also write DIR/frames/: the reference and every rendered frame (PNG)");
  cmd->callback([a, &exit_code] { exit_code = run_evaluate(*a); });
});

}  // namespace
