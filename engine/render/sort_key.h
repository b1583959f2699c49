#pragma once
// The 64-bit draw sort key (bgfx's SortKey habit). Sorting keys in ascending order groups draws
// by pass, then pipeline, then material bind group, and orders each group front to back, so the
// submit loop changes the most expensive state least often (docs/rendering.md).
//
//   63    60 59       50 49                      32 31                                   0
//   +-------+-----------+-------------------------+--------------------------------------+
//   | pass  | pipeline  | material (bind group 1) | depth: bits of the float view depth  |
//   | 4 bit | 10 bit    | 18 bit                  | 32 bit, >= 0, so the bits sort as it |
//   +-------+-----------+-------------------------+--------------------------------------+
//
// Pass is the most significant field: every draw of pass 0 precedes every draw of pass 1. Depth
// is a non-negative IEEE-754 float reinterpreted as uint32: for x, y >= 0, x < y exactly when
// bits(x) < bits(y), so ascending keys are front to back.
#include <bit>
#include <cstdint>

namespace specula::render {

struct SortKeyFields {
  uint32_t pass = 0;      // < 2^4
  uint32_t pipeline = 0;  // < 2^10
  uint32_t material = 0;  // < 2^18
  float depth = 0.0f;     // metres along the view axis; negative values are clamped to 0
  friend bool operator==(const SortKeyFields&, const SortKeyFields&) = default;
};

namespace sort_key {
inline constexpr int kDepthShift = 0, kDepthBits = 32;
inline constexpr int kMaterialShift = 32, kMaterialBits = 18;
inline constexpr int kPipelineShift = 50, kPipelineBits = 10;
inline constexpr int kPassShift = 60, kPassBits = 4;

constexpr uint64_t mask(int shift, int bits) { return ((uint64_t{1} << bits) - 1) << shift; }
inline constexpr uint64_t kDepthMask = mask(kDepthShift, kDepthBits);
inline constexpr uint64_t kMaterialMask = mask(kMaterialShift, kMaterialBits);
inline constexpr uint64_t kPipelineMask = mask(kPipelineShift, kPipelineBits);
inline constexpr uint64_t kPassMask = mask(kPassShift, kPassBits);

// The fields do not overlap and together cover all 64 bits.
static_assert((kDepthMask & kMaterialMask) == 0 && (kDepthMask & kPipelineMask) == 0 && (kDepthMask & kPassMask) == 0);
static_assert((kMaterialMask & kPipelineMask) == 0 && (kMaterialMask & kPassMask) == 0);
static_assert((kPipelineMask & kPassMask) == 0);
static_assert((kDepthMask | kMaterialMask | kPipelineMask | kPassMask) == ~uint64_t{0});
static_assert(kPassShift + kPassBits == 64);

inline constexpr uint32_t kMaxPasses = 1u << kPassBits;
inline constexpr uint32_t kMaxPipelines = 1u << kPipelineBits;
inline constexpr uint32_t kMaxMaterials = 1u << kMaterialBits;
}  // namespace sort_key

// Throws std::out_of_range when pass, pipeline or material does not fit its field.
uint64_t encode_sort_key(const SortKeyFields& fields);
// The fields back; depth is exact for the non-negative depth that was encoded.
SortKeyFields decode_sort_key(uint64_t key);

}  // namespace specula::render
