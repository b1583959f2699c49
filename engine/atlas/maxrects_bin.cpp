#include "atlas/maxrects_bin.h"

#include <algorithm>
#include <tuple>

namespace specula::atlas {

namespace {

bool intersects(const CellRect& a, const CellRect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

bool contains(const CellRect& outer, const CellRect& inner) {
  return inner.x >= outer.x && inner.y >= outer.y && inner.right() <= outer.right() && inner.bottom() <= outer.bottom();
}

}  // namespace

bool MaxRectsFit::better_than(const MaxRectsFit& o) const {
  return std::tie(short_leftover, long_leftover, y, x) < std::tie(o.short_leftover, o.long_leftover, o.y, o.x);
}

MaxRectsBin::MaxRectsBin(uint32_t width, uint32_t height) : width_(width), height_(height) {
  if (width > 0 && height > 0) free_.push_back({0, 0, width, height});
}

std::optional<MaxRectsFit> MaxRectsBin::best_fit(uint32_t width, uint32_t height, FitRule rule) const {
  std::optional<MaxRectsFit> best;
  uint64_t best_area = 0;
  for (const CellRect& f : free_) {
    if (f.width < width || f.height < height) continue;
    const uint32_t dw = f.width - width, dh = f.height - height;
    const MaxRectsFit fit{f.x, f.y, std::min(dw, dh), std::max(dw, dh)};
    const uint64_t area = uint64_t(f.width) * f.height;
    bool better = !best;
    if (best) switch (rule) {
        case FitRule::BestShortSide: better = fit.better_than(*best); break;
        case FitRule::BottomLeft: better = std::pair{fit.y, fit.x} < std::pair{best->y, best->x}; break;
        case FitRule::BestArea: better = area < best_area || (area == best_area && fit.better_than(*best)); break;
      }
    if (better) best = fit, best_area = area;
  }
  return best;
}

void MaxRectsBin::place(const CellRect& used) {
  fresh_.clear();
  for (size_t i = 0; i < free_.size();) {
    const CellRect f = free_[i];
    if (!intersects(f, used)) {
      ++i;
      continue;
    }
    // The maximal free rectangles left of, right of, above and below the used one.
    if (used.x > f.x) fresh_.push_back({f.x, f.y, used.x - f.x, f.height});
    if (used.right() < f.right()) fresh_.push_back({used.right(), f.y, f.right() - used.right(), f.height});
    if (used.y > f.y) fresh_.push_back({f.x, f.y, f.width, used.y - f.y});
    if (used.bottom() < f.bottom()) fresh_.push_back({f.x, used.bottom(), f.width, f.bottom() - used.bottom()});
    free_[i] = free_.back();
    free_.pop_back();
  }
  // The free rectangles contain none of each other (each is maximal). The untouched ones still
  // do not; only the new pieces need checking, against them and against each other (of equal
  // pieces the first is kept).
  const size_t old_count = free_.size();
  for (size_t n = 0; n < fresh_.size(); ++n) {
    const CellRect& piece = fresh_[n];
    bool redundant = false;
    for (size_t i = 0; i < old_count && !redundant; ++i) redundant = contains(free_[i], piece);
    for (size_t m = 0; m < fresh_.size() && !redundant; ++m)
      redundant = m != n && contains(fresh_[m], piece) && (m < n || !contains(piece, fresh_[m]));
    if (!redundant) free_.push_back(piece);
  }
  // No old rectangle can lie inside a new piece: the piece lies inside the rectangle it was cut
  // from, which contained no other free rectangle.
}

}  // namespace specula::atlas
