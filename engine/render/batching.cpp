#include "render/batching.h"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "gpu/device.h"

namespace specula::render {

Batching parse_batching(std::string_view text) {
  if (text == "none") return Batching::None;
  if (text == "sorted") return Batching::Sorted;
  if (text == "atlas") return Batching::Atlas;
  throw std::invalid_argument("unknown batching '" + std::string(text) + "' (none, sorted, atlas)");
}

std::string_view to_string(Batching batching) {
  switch (batching) {
    case Batching::None: return "none";
    case Batching::Sorted: return "sorted";
    case Batching::Atlas: return "atlas";
  }
  return "none";
}

std::vector<std::string> bindless_lacks(const gpu::Features& features) {
  std::vector<std::string> lacks;
  for (const auto& [has, name] : {std::pair{features.descriptor_indexing_core, "descriptorIndexing"},
                                  std::pair{features.runtime_descriptor_array, "runtimeDescriptorArray"},
                                  std::pair{features.sampled_image_array_dynamic_indexing, "shaderSampledImageArrayDynamicIndexing"},
                                  std::pair{features.sampled_image_array_non_uniform_indexing,
                                            "shaderSampledImageArrayNonUniformIndexing"}})
    if (!has) lacks.emplace_back(name);
  return lacks;
}

std::string bindless_refusal(const std::string& adapter, const gpu::Features& features) {
  const std::vector<std::string> lacks = bindless_lacks(features);
  if (lacks.empty()) return "--batching bindless is not built (docs/atlases.md); use --batching atlas";
  return fmt::format("--batching bindless: {} lacks {} (specula formats; docs/atlases.md); use --batching atlas", adapter,
                     fmt::join(lacks, ", "));
}

}  // namespace specula::render
