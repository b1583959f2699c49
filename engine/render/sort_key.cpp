#include "render/sort_key.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace specula::render {

uint64_t encode_sort_key(const SortKeyFields& f) {
  using namespace sort_key;
  if (f.pass >= kMaxPasses) throw std::out_of_range("sort key: pass " + std::to_string(f.pass) + " needs more than 4 bits");
  if (f.pipeline >= kMaxPipelines)
    throw std::out_of_range("sort key: pipeline " + std::to_string(f.pipeline) + " needs more than 10 bits");
  if (f.material >= kMaxMaterials)
    throw std::out_of_range("sort key: material " + std::to_string(f.material) + " needs more than 18 bits");
  // NaN and negative depths (behind the eye, only for boxes that straddle it) sort first.
  const float depth = std::isnan(f.depth) || f.depth < 0.0f ? 0.0f : f.depth;
  return (uint64_t{f.pass} << kPassShift) | (uint64_t{f.pipeline} << kPipelineShift) |
         (uint64_t{f.material} << kMaterialShift) | (uint64_t{std::bit_cast<uint32_t>(depth)} << kDepthShift);
}

SortKeyFields decode_sort_key(uint64_t key) {
  using namespace sort_key;
  return {uint32_t((key & kPassMask) >> kPassShift), uint32_t((key & kPipelineMask) >> kPipelineShift),
          uint32_t((key & kMaterialMask) >> kMaterialShift),
          std::bit_cast<float>(uint32_t((key & kDepthMask) >> kDepthShift))};
}

}  // namespace specula::render
