#include "render/batching.h"

#include <stdexcept>
#include <string>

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

}  // namespace specula::render
