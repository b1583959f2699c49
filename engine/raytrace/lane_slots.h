#pragma once
// Per-lane storage of a packet (kCoherentRays values), left uninitialised until a lane writes it.
// A packet's arrays of Reflection or SampleIndex, each with default member initialisers, would be
// zeroed whole for every packet (rep stos of kilobytes per 16 rays), though every lane that is
// read is written first. Only for implicit-lifetime types (trivially copyable and destructible):
// their objects begin in the byte storage as soon as a lane is written (C++20, P0593).
#include <cstddef>
#include <new>
#include <type_traits>

#include "raytrace/trace_scene.h"

namespace specula::raytrace {

template <typename T>
class LaneSlots {
  static_assert(std::is_trivially_destructible_v<T> && std::is_trivially_copyable_v<T>);

 public:
  // Lane `lane`, to be written before it is read (it holds no object until then).
  T& operator[](size_t lane) { return *std::launder(reinterpret_cast<T*>(bytes_ + lane * sizeof(T))); }
  const T& operator[](size_t lane) const { return *std::launder(reinterpret_cast<const T*>(bytes_ + lane * sizeof(T))); }
  // Starts lane `lane`'s object as a copy of `value`.
  T& emplace(size_t lane, const T& value) { return *new (bytes_ + lane * sizeof(T)) T(value); }

 private:
  alignas(T) unsigned char bytes_[kCoherentRays * sizeof(T)];
};

}  // namespace specula::raytrace
