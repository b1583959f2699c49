#pragma once
// Finding things by name in an extracted frame, for the tests of the tracer and of the renderer.
// Header-only: it needs the frame's types, which the CLI helpers (cli.h) do not link.
#include <cstddef>
#include <stdexcept>
#include <string>

#include "frame/frame_data.h"

namespace specula::test_support {

// The index in frame.probes of the probe named `name` (the numbering of DrawItem::probe); throws
// when the frame has no such probe.
inline int probe_index(const frame::FrameData& frame, const std::string& name) {
  for (std::size_t i = 0; i < frame.probes.size(); ++i)
    if (frame.probes[i].name == name) return int(i);
  throw std::runtime_error("no probe " + name);
}

}  // namespace specula::test_support
