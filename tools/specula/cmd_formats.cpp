// specula formats [--json] [--all]: which texture formats the adapter supports and how.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "gpu/device.h"
#include "gpu/instance.h"
#include "gpu/queue.h"
#include "render/batching.h"

namespace {

int run_formats(bool json, bool all) {
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  nlohmann::json rows = nlohmann::json::array();
  if (!json) {
    fmt::print("adapter: {} ({})\n", adapter.info().name, adapter.info().driver);
    fmt::print("{:<24} {:>5} {:>7} {:>10} {:>10} {:>9} {:>7}\n", "format", "block", "sampled", "filterable",
               "attachment", "blendable", "storage");
  }
  auto yes = [](bool b) { return b ? "yes" : "-"; };
  for (const auto& f : specula::gpu::all_formats()) {
    const auto caps = adapter.format_capabilities(f.format);
    if (!all && !caps.any() && !f.compressed()) continue;  // compressed formats are listed even when absent
    const std::string block = fmt::format("{}x{}", f.block_width, f.block_height);
    if (json) {
      rows.push_back({{"format", f.name}, {"block", block}, {"bytes_per_block", f.block_bytes},
                      {"compressed", f.compressed()}, {"supported", caps.any()}, {"sampled", caps.sampled},
                      {"filterable", caps.filterable}, {"attachment", caps.attachment},
                      {"blendable", caps.blendable}, {"storage", caps.storage}});
    } else {
      fmt::print("{:<24} {:>5} {:>7} {:>10} {:>10} {:>9} {:>7}{}\n", f.name, block, yes(caps.sampled),
                 yes(caps.filterable), yes(caps.attachment), yes(caps.blendable), yes(caps.storage),
                 caps.any() ? "" : "   (not supported)");
    }
  }
  // The optional features batching can use (docs/atlases.md), as the device enables them.
  auto [device, queue] = adapter.request_device({.label = "formats"});
  const specula::gpu::Features& features = device.features();
  const nlohmann::json feature_json = {{"multi_draw_indirect", features.multi_draw_indirect},
                                       {"draw_indirect_first_instance", features.draw_indirect_first_instance},
                                       {"descriptor_indexing", features.descriptor_indexing}};
  // A bindless strategy is not built; say what of its needs this device lacks (docs/atlases.md).
  const std::vector<std::string> bindless_lacks = specula::render::bindless_lacks(features);
  const nlohmann::json bindless_json = {{"lacks", bindless_lacks},
                                        {"max_per_stage_sampled_images", device.limits().max_per_stage_sampled_images}};
  if (json) {
    fmt::print("{}\n", nlohmann::json{{"adapter", adapter.info().name}, {"driver", adapter.info().driver},
                                      {"features", feature_json}, {"bindless", bindless_json}, {"formats", rows}}.dump(2));
    return 0;
  }
  fmt::print("features: multi_draw_indirect {}, draw_indirect_first_instance {}, descriptor_indexing {}\n",
             yes(features.multi_draw_indirect), yes(features.draw_indirect_first_instance), yes(features.descriptor_indexing));
  fmt::print("bindless: {}; at most {} sampled images per shader stage (maxPerStageDescriptorSampledImages)\n",
             bindless_lacks.empty() ? std::string("has every feature it needs (not built)")
                                    : fmt::format("lacks {}", fmt::join(bindless_lacks, ", ")),
             device.limits().max_per_stage_sampled_images);
  return 0;
}

const specula::cli::SpeculaCommand kFormats([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("formats", "List texture formats and what the adapter can do with each");
  auto json = std::make_shared<bool>(false), all = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print JSON: {adapter, driver, features, bindless, formats: [{format, block, sampled, ...}]}");
  cmd->add_flag("--all", *all, "Also list uncompressed formats the adapter does not support");
  cmd->callback([json, all, &exit_code] { exit_code = run_formats(*json, *all); });
});

}  // namespace
