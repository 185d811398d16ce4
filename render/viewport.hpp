// World (metres, seconds, ...) to image pixels, and "nice" axis ticks.
#pragma once

#include <string>
#include <vector>

#include "render/geometry.hpp"

namespace swarmbox::render {

/// Maps the world box `world` onto the pixel rectangle `pixels` (y flipped: world y grows up,
/// pixel y grows down). The phase plot uses equal_aspect, so a circle stays a circle.
class Viewport {
 public:
  Viewport() = default;
  Viewport(Box world, PixelRect pixels);

  /// The pixel rectangle `area` shows `data` as large as possible at ONE scale for x and y,
  /// leaving at least `padding_px` between the data and the rectangle's edges; the world box
  /// grows along the slack direction so the data sits in the middle. A degenerate `data` (a
  /// point, a line) is given a `min_extent` (m) so the scale stays finite.
  static Viewport fit_equal_aspect(const Box& data, const PixelRect& area, double padding_px,
                                   double min_extent = 1.0);
  /// Independent x and y scales (time series), same padding rule.
  static Viewport fit_independent(const Box& data, const PixelRect& area, double padding_px,
                                  double min_extent = 1.0);

  Point to_pixel(Point world) const;
  Point to_world(Point pixel) const;
  double scale_x() const { return scale_x_; }  ///< px per world unit along x
  double scale_y() const { return scale_y_; }  ///< px per world unit along y
  const Box& world() const { return world_; }
  const PixelRect& pixels() const { return pixels_; }

 private:
  Box world_{0, 0, 1, 1};
  PixelRect pixels_{0, 0, 1, 1};
  double scale_x_ = 1.0;
  double scale_y_ = 1.0;
};

/// Smallest 1, 2 or 5 x 10^k that is >= `at_least` (> 0).
double nice_step(double at_least);

/// Multiples of `step` inside [lo, hi] (with a little slack for rounding), ascending.
std::vector<double> ticks_in(double lo, double hi, double step);

/// `value` printed with as many decimals as `step` needs, a real minus sign, and no "-0".
std::string tick_label(double value, double step);

}  // namespace swarmbox::render
