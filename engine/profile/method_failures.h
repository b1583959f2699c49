#pragma once
// The known failure of each probe method: what goes wrong, and where it shows in a frame. One
// table, so `specula report` and the docs (docs/probes.md, docs/mappings.md) quote the same words.
#include <span>
#include <string_view>

namespace specula::profile {

struct MethodFailure {
  std::string_view method;    // a ProbeMethod name (profile/probe_evaluation.h)
  std::string_view failure;   // what the method gets wrong
  std::string_view shows_as;  // where to look for it in a frame or error map
};

// Every method of all_probe_methods(), in that order.
std::span<const MethodFailure> known_method_failures();

// The entry of `method`, or nullptr for a name the table does not know.
const MethodFailure* known_failure(std::string_view method);

}  // namespace specula::profile
