// specula bench-malloc: measures what the in-program malloc tuning (core/malloc_tuning.h) buys.
// It runs the same steady-state frame loop (a scene file, scenes/probe-field.json by default: its
// probe and the camera view every frame; resources created once) in
// child processes of this one binary, alternating three configurations in one run:
//   defaults  SPECULA_MALLOC_TUNING=0                         glibc's defaults
//   tuned     (nothing set)                                   what every user gets
//   tunables  SPECULA_MALLOC_TUNING=0 + GLIBC_TUNABLES=...    the environment fix of docs/lavapipe.md
// and reports the median milliseconds per frame, minor page faults per frame, and the ratios.
#include <fmt/format.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bundled_scenes.h"
#include "command_registry.h"
#include "core/measurement.h"
#include "gpu/instance.h"
#include "render/scene_session.h"

extern char** environ;

namespace {

// The heaviest bundled scene (71k triangles in view, a probe of 166k triangles per update): the
// large per-frame blocks lavapipe allocates for it are what the tuning is about.
const std::string kDefaultScene = (bundled_scenes() / "probe-field.json").string();
constexpr const char* kTunables =
    "GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=1073741824:glibc.malloc.arena_max=1";

// Child: render `frames` frames after one warm-up frame; print JSON with ms per frame.
int run_frames(uint32_t frames, uint32_t width, uint32_t height, const std::string& scene) {
  specula::gpu::Instance instance;
  auto [device, queue] = instance.request_adapter().request_device({.label = "bench"});
  specula::render::SceneSession session(device, queue, scene, {.width = width, .height = height});
  const specula::render::RenderOptions options{.probe_faces = specula::render::ProbeFaces::Multiview, .read_back = false};
  session.render(0, options);  // warm-up: pipeline caches, first-touch of every allocation
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  const auto start = std::chrono::steady_clock::now();
  for (uint32_t i = 0; i < frames; ++i) session.render(1 + i, options);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  fmt::print("{}\n", nlohmann::json{{"ms_per_frame", ms / frames},
                                    {"minor_faults_per_frame", double(after.ru_minflt - before.ru_minflt) / frames}}.dump());
  return 0;
}

struct ChildResult {
  double ms_per_frame = 0, faults_per_frame = 0;
};

ChildResult spawn_child(const std::vector<std::string>& extra_env, const std::vector<std::string>& args) {
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    const std::string s = *e;
    if (s.rfind("SPECULA_MALLOC_TUNING=", 0) == 0 || s.rfind("GLIBC_TUNABLES=", 0) == 0) continue;
    env_strings.push_back(s);
  }
  env_strings.insert(env_strings.end(), extra_env.begin(), extra_env.end());
  std::vector<char*> envp, argv;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string exe = "/proc/self/exe";
  std::vector<std::string> arg_strings = {"specula"};
  arg_strings.insert(arg_strings.end(), args.begin(), args.end());
  for (auto& s : arg_strings) argv.push_back(s.data());
  argv.push_back(nullptr);

  int out[2];
  if (pipe(out) != 0) throw std::runtime_error("bench-malloc: pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  if (rc != 0) throw std::runtime_error(fmt::format("bench-malloc: cannot start a child: {}", std::strerror(rc)));
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;) text.append(buf, size_t(n));
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("bench-malloc: a child run failed");
  const auto j = nlohmann::json::parse(text);
  return {j.at("ms_per_frame").get<double>(), j.at("minor_faults_per_frame").get<double>()};
}

using specula::median;

int run_bench(uint32_t repeats, uint32_t frames, uint32_t width, uint32_t height, const std::string& scene, bool json) {
  const std::vector<std::string> args = {"bench-frames", "--frames", std::to_string(frames), "--width", std::to_string(width),
                                         "--height", std::to_string(height), "--scene", scene};
  const std::vector<std::pair<std::string, std::vector<std::string>>> configs = {
      {"defaults", {"SPECULA_MALLOC_TUNING=0"}}, {"tuned", {}}, {"tunables", {"SPECULA_MALLOC_TUNING=0", kTunables}}};
  std::map<std::string, std::vector<double>> ms, faults;
  for (uint32_t r = 0; r < repeats; ++r)
    for (const auto& [name, env] : configs) {  // interleaved, so machine noise hits every config alike
      const ChildResult c = spawn_child(env, args);
      ms[name].push_back(c.ms_per_frame);
      faults[name].push_back(c.faults_per_frame);
      fmt::print(stderr, "bench-malloc: run {}/{} {:<9} {:8.2f} ms/frame {:9.0f} faults/frame\n", r + 1, repeats, name,
                 c.ms_per_frame, c.faults_per_frame);
    }
  nlohmann::json result = {{"frames_per_run", frames}, {"runs_per_config", repeats}, {"width", width}, {"height", height},
                           {"scene", scene}};
  for (const auto& [name, env] : configs) {
    result[name + "_ms_per_frame"] = median(ms[name]);
    result[name + "_minor_faults_per_frame"] = median(faults[name]);
  }
  result["speedup_tuned_vs_defaults"] = median(ms["defaults"]) / median(ms["tuned"]);
  result["speedup_tunables_vs_defaults"] = median(ms["defaults"]) / median(ms["tunables"]);
  result["tuned_vs_tunables"] = median(ms["tuned"]) / median(ms["tunables"]);
  if (json) {
    fmt::print("{}\n", result.dump(2));
  } else {
    for (const auto& [name, env] : configs)
      fmt::print("{:<9} {:8.2f} ms/frame  {:9.0f} minor faults/frame\n", name, median(ms[name]), median(faults[name]));
    fmt::print("speedup of the in-program tuning over glibc defaults: {:.2f}x (GLIBC_TUNABLES: {:.2f}x)\n",
               result["speedup_tuned_vs_defaults"].get<double>(), result["speedup_tunables_vs_defaults"].get<double>());
  }
  return 0;
}

const specula::cli::SpeculaCommand kBenchFrames([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench-frames", "Render steady-state demo frames and print ms per frame (used by bench-malloc)");
  auto frames = std::make_shared<uint32_t>(20), width = std::make_shared<uint32_t>(960), height = std::make_shared<uint32_t>(540);
  auto scene = std::make_shared<std::string>(kDefaultScene);
  cmd->add_option("--frames", *frames)->check(CLI::Range(1u, 100000u));
  cmd->add_option("--scene", *scene);
  cmd->add_option("--width", *width)->check(CLI::Range(16u, 8192u));
  cmd->add_option("--height", *height)->check(CLI::Range(16u, 8192u));
  cmd->callback([=, &exit_code] { exit_code = run_frames(*frames, *width, *height, *scene); });
});

const specula::cli::SpeculaCommand kBenchMalloc([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench-malloc", "Compare frame time with glibc malloc defaults, the in-program tuning and GLIBC_TUNABLES");
  auto repeats = std::make_shared<uint32_t>(3), frames = std::make_shared<uint32_t>(20);
  auto width = std::make_shared<uint32_t>(960), height = std::make_shared<uint32_t>(540);
  auto scene = std::make_shared<std::string>(kDefaultScene);
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--runs", *repeats, "Runs per configuration (median is reported)")->check(CLI::Range(1u, 100u))->capture_default_str();
  cmd->add_option("--frames", *frames, "Frames per run")->check(CLI::Range(1u, 100000u))->capture_default_str();
  cmd->add_option("--width", *width)->check(CLI::Range(16u, 8192u))->capture_default_str();
  cmd->add_option("--height", *height)->check(CLI::Range(16u, 8192u))->capture_default_str();
  cmd->add_option("--scene", *scene, "Scene file rendered (its probes every frame, as the scene says)")->capture_default_str();
  cmd->add_flag("--json", *json, "Print JSON");
  cmd->callback([=, &exit_code] { exit_code = run_bench(*repeats, *frames, *width, *height, *scene, *json); });
});

}  // namespace
