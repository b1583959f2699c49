#include "atlas/skyline_bin.h"

#include <algorithm>
#include <tuple>

namespace specula::atlas {

bool SkylineFit::better_than(const SkylineFit& o) const {
  return std::tie(y, waste, x) < std::tie(o.y, o.waste, o.x);
}

SkylineBin::SkylineBin(uint32_t width, uint32_t height) : width_(width), height_(height) {
  if (width > 0) skyline_.push_back({0, width, 0});
}

std::optional<SkylineFit> SkylineBin::best_fit(uint32_t width, uint32_t height) const {
  std::optional<SkylineFit> best;
  for (size_t i = 0; i < skyline_.size(); ++i) {
    const uint32_t x = skyline_[i].x;
    if (uint64_t(x) + width > width_) break;
    // The tile rests on the lowest used row among the segments under it.
    uint32_t y = 0;
    for (size_t j = i; j < skyline_.size() && skyline_[j].x < x + width; ++j) y = std::max(y, skyline_[j].y);
    if (uint64_t(y) + height > height_) continue;
    uint64_t waste = 0;
    for (size_t j = i; j < skyline_.size() && skyline_[j].x < x + width; ++j) {
      const uint32_t covered = std::min(skyline_[j].x + skyline_[j].width, x + width) - skyline_[j].x;
      waste += uint64_t(y - skyline_[j].y) * covered;
    }
    const SkylineFit fit{x, y, waste};
    if (!best || fit.better_than(*best)) best = fit;
  }
  return best;
}

void SkylineBin::place(const SkylineFit& fit, uint32_t width, uint32_t height) {
  placed_.push_back({fit.x, fit.y, width, height});
  const uint32_t right = fit.x + width;
  std::vector<SkylineSegment> next;
  next.reserve(skyline_.size() + 2);
  bool inserted = false;
  for (const SkylineSegment& s : skyline_) {
    const uint32_t s_right = s.x + s.width;
    if (s_right <= fit.x || s.x >= right) {  // untouched by the tile
      if (s.x >= right && !inserted) next.push_back({fit.x, width, fit.y + height}), inserted = true;
      next.push_back(s);
      continue;
    }
    if (s.x < fit.x) next.push_back({s.x, fit.x - s.x, s.y});  // the part left of the tile
    if (!inserted) next.push_back({fit.x, width, fit.y + height}), inserted = true;
    if (s_right > right) next.push_back({right, s_right - right, s.y});  // the part right of it
  }
  if (!inserted) next.push_back({fit.x, width, fit.y + height});
  skyline_.clear();
  for (const SkylineSegment& s : next) {  // neighbours at one height become one segment
    if (!skyline_.empty() && skyline_.back().y == s.y) skyline_.back().width += s.width;
    else skyline_.push_back(s);
  }
}

std::string SkylineBin::check() const {
  uint32_t column = 0;
  for (size_t i = 0; i < skyline_.size(); ++i) {
    const SkylineSegment& s = skyline_[i];
    const std::string at = "skyline segment " + std::to_string(i);
    if (s.x != column) return at + " starts at column " + std::to_string(s.x) + ", expected " + std::to_string(column);
    if (s.width == 0) return at + " is empty";
    if (s.y > height_) return at + " is below the page";
    if (i > 0 && skyline_[i - 1].y == s.y) return at + " has its left neighbour's height";
    column += s.width;
  }
  if (column != width_) return "the skyline covers " + std::to_string(column) + " of " + std::to_string(width_) + " columns";
  for (size_t t = 0; t < placed_.size(); ++t) {
    const CellRect& r = placed_[t];
    const std::string at = "tile " + std::to_string(t);
    if (r.right() > width_ || r.bottom() > height_) return at + " leaves the page";
    for (const SkylineSegment& s : skyline_)
      if (s.x < r.right() && r.x < s.x + s.width && s.y < r.bottom()) return at + " reaches below the skyline";
    for (size_t u = 0; u < t; ++u) {
      const CellRect& o = placed_[u];
      if (r.x < o.right() && o.x < r.right() && r.y < o.bottom() && o.y < r.bottom())
        return at + " overlaps tile " + std::to_string(u);
    }
  }
  return {};
}

}  // namespace specula::atlas
