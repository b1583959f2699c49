#pragma once
// A dense id and a readable name for every component or resource type, without RTTI
// registration: the first use of a type gives it the next id.
#include <cstddef>
#include <string_view>
#include <type_traits>

namespace specula::ecs {

namespace detail {
// Defined in component_type.cpp so that every translation unit shares one counter.
std::size_t next_type_id();

template <class T>
constexpr std::string_view pretty_type_name() {
  // GCC and Clang spell the template argument inside __PRETTY_FUNCTION__ as "[with T = Name]"
  // or "[T = Name]"; error messages only need the Name part.
  constexpr std::string_view full = __PRETTY_FUNCTION__;
  constexpr std::string_view marker = "T = ";
  constexpr std::size_t begin = full.find(marker);
  if constexpr (begin == std::string_view::npos) {
    return full;
  } else {
    constexpr std::size_t start = begin + marker.size();
    constexpr std::size_t end = full.find_first_of(";]", start);
    return full.substr(start, end - start);
  }
}
}  // namespace detail

// Strips const and references so that `const Transform&` and `Transform` share one storage.
template <class T>
using ComponentOf = std::remove_cvref_t<T>;

namespace detail {
template <class T>
std::size_t type_id_of() {
  static const std::size_t id = next_type_id();
  return id;
}
}  // namespace detail

// `const T` and `T` get the same id.
template <class T>
std::size_t type_id() {
  return detail::type_id_of<ComponentOf<T>>();
}

template <class T>
constexpr std::string_view type_name() {
  return detail::pretty_type_name<ComponentOf<T>>();
}

}  // namespace specula::ecs
