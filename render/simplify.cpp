#include "render/simplify.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmbox::render {

std::vector<std::size_t> simplify_polyline(std::span<const Point> points, double tolerance) {
  std::vector<std::size_t> kept;
  const std::size_t n = points.size();
  if (n == 0) return kept;
  kept.push_back(0);
  // The sleeve: directions from the anchor that stay within `tolerance` of every point since
  // the anchor, as an interval [low, high] of angles relative to `base`.
  std::size_t anchor = 0, last = 0;
  bool have_sleeve = false;
  double base = 0.0, low = 0.0, high = 0.0;
  double farthest = 0.0;  // a path turning back along the sleeve must not be cut short
  for (std::size_t k = 1; k < n; ++k) {
    const double dx = points[k].x - points[anchor].x, dy = points[k].y - points[anchor].y;
    const double distance = std::hypot(dx, dy);
    if (distance <= tolerance) {  // within reach of the anchor whatever the direction
      last = k;
      continue;
    }
    const double angle = std::atan2(dy, dx);
    const double half = std::asin(tolerance / distance);
    if (!have_sleeve) {
      have_sleeve = true;
      farthest = distance;
      base = angle;
      low = -half;
      high = half;
      last = k;
      continue;
    }
    const double relative = std::remainder(angle - base, 2 * std::numbers::pi);
    if (relative < low || relative > high || distance < farthest - tolerance) {
      // Off the sleeve: the previous point becomes the new anchor, and this point starts its
      // sleeve.
      kept.push_back(last);
      anchor = last;
      have_sleeve = false;
      --k;  // look at this point again from the new anchor
      continue;
    }
    farthest = std::max(farthest, distance);
    low = std::max(low, relative - half);
    high = std::min(high, relative + half);
    last = k;
  }
  if (kept.back() != n - 1) kept.push_back(n - 1);
  return kept;
}

}  // namespace swarmbox::render
