#pragma once
// The options `specula render` and `specula profile` share for probes with an accuracy budget
// (docs/probes.md, "Error budgets"), the choices they make before the first frame, and how the
// choices are printed (a line each) and written (JSON, docs/commands/render.md).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "gpu/device.h"
#include "gpu/queue.h"
#include "profile/probe_calibration.h"

namespace specula::cli {

struct BudgetArgs {
  bool no_calibrate = false;
  bool recalibrate = false;
  std::string cache;  // empty: profile::default_calibration_cache(); "none": no cache
  std::string sizes = "32,64,128,256,512";
};

void add_budget_options(CLI::App* command, BudgetArgs& args);

// "64,128" -> {64, 128}; throws InputError naming `option` for anything but sizes in 1..4096.
std::vector<int> parse_size_list(const std::string& list, const std::string& option);

struct BudgetFrame {  // the frame the budget is measured on: the first one the command renders
  std::string scene, adapter, camera;
  uint64_t frame = 0;
  uint32_t width = 0, height = 0;
};
// The calibration options of `args` for that frame (what choose_budgeted_probes measures with).
// `render`: the command's own render options, which the calibration renders with.
profile::CalibrationOptions calibration_options(const BudgetFrame& frame, const BudgetArgs& args,
                                                const render::RenderOptions& render);
std::vector<profile::ProbeChoice> choose_budgeted_probes(const gpu::Device& device, gpu::Queue& queue,
                                                         const BudgetFrame& frame, const BudgetArgs& args,
                                                         const render::RenderOptions& render);

// "probe 'NAME': budget 35 dB: REASON (SOURCE)", one per choice.
void print_choices(std::FILE* out, const std::vector<profile::ProbeChoice>& choices);
nlohmann::json choices_json(const std::vector<profile::ProbeChoice>& choices);

}  // namespace specula::cli
