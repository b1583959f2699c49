#include "frame/probe_override.h"

namespace specula::frame {

void apply_probe_overrides(FrameData& frame, std::span<const ProbeOverride> overrides) {
  for (const ProbeOverride& o : overrides)
    for (size_t p = 0; p < frame.probes.size(); ++p) {
      ProbeData& probe = frame.probes[p];
      if (!o.probe.empty() && o.probe != probe.name) continue;
      probe.probe.mapping = o.mapping;
      probe.probe.size = o.size;
      probe.probe.render = o.render;
      if (o.update) probe.probe.update = *o.update;
      if (!o.parallax) continue;
      for (DrawItem& d : frame.draws)
        if (d.reflective && d.probe == int(p)) d.reflective->box_parallax = *o.parallax && probe.probe.parallax_box;
    }
}

}  // namespace specula::frame
