#include "render/viewport.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sim/base/number_text.hpp"

namespace swarmbox::render {

namespace {

// Gives a degenerate box a finite size around its centre.
Box with_min_extent(Box data, double min_extent) {
  if (data.empty())
    data = Box{-0.5 * min_extent, -0.5 * min_extent, 0.5 * min_extent, 0.5 * min_extent};
  const auto widen = [min_extent](double& lo, double& hi) {
    if (hi - lo >= min_extent * 1e-9 && hi - lo > 0) return;
    const double centre = 0.5 * (lo + hi);
    lo = centre - 0.5 * min_extent;
    hi = centre + 0.5 * min_extent;
  };
  widen(data.x_min, data.x_max);
  widen(data.y_min, data.y_max);
  return data;
}

}  // namespace

Viewport::Viewport(Box world, PixelRect pixels) : world_(world), pixels_(pixels) {
  assert(!world.empty() && world.width() > 0 && world.height() > 0);
  scale_x_ = pixels.width() / world.width();
  scale_y_ = pixels.height() / world.height();
}

Viewport Viewport::fit_equal_aspect(const Box& data_in, const PixelRect& area, double padding_px,
                                    double min_extent) {
  const Box data = with_min_extent(data_in, min_extent);
  const double inner_w = std::max(1.0, area.width() - 2 * padding_px);
  const double inner_h = std::max(1.0, area.height() - 2 * padding_px);
  const double scale = std::min(inner_w / data.width(), inner_h / data.height());
  const double cx = 0.5 * (data.x_min + data.x_max);
  const double cy = 0.5 * (data.y_min + data.y_max);
  const double half_w = 0.5 * area.width() / scale;
  const double half_h = 0.5 * area.height() / scale;
  return Viewport(Box{cx - half_w, cy - half_h, cx + half_w, cy + half_h}, area);
}

Viewport Viewport::fit_independent(const Box& data_in, const PixelRect& area, double padding_px,
                                   double min_extent) {
  const Box data = with_min_extent(data_in, min_extent);
  const double inner_w = std::max(1.0, area.width() - 2 * padding_px);
  const double inner_h = std::max(1.0, area.height() - 2 * padding_px);
  const double pad_x = padding_px * data.width() / inner_w;
  const double pad_y = padding_px * data.height() / inner_h;
  return Viewport(
      Box{data.x_min - pad_x, data.y_min - pad_y, data.x_max + pad_x, data.y_max + pad_y}, area);
}

Point Viewport::to_pixel(Point world) const {
  return {pixels_.left + (world.x - world_.x_min) * scale_x_,
          pixels_.bottom - (world.y - world_.y_min) * scale_y_};
}

Point Viewport::to_world(Point pixel) const {
  return {world_.x_min + (pixel.x - pixels_.left) / scale_x_,
          world_.y_min + (pixels_.bottom - pixel.y) / scale_y_};
}

double nice_step(double at_least) {
  assert(at_least > 0 && std::isfinite(at_least));
  const double decade = std::pow(10.0, std::floor(std::log10(at_least)));
  for (double mantissa : {1.0, 2.0, 5.0, 10.0}) {
    // The relative slack keeps 0.3 / 0.1 = 2.9999... from skipping the step 2 x 0.1... etc.
    if (mantissa * decade >= at_least * (1 - 1e-9)) return mantissa * decade;
  }
  return 10 * decade;
}

std::vector<double> ticks_in(double lo, double hi, double step) {
  assert(step > 0);
  std::vector<double> ticks;
  const double slack = 1e-9 * step;
  for (double k = std::ceil((lo - slack) / step); k * step <= hi + slack; k += 1) {
    ticks.push_back(k * step);
    if (ticks.size() > 1000) break;  // a misuse (step far too small), not worth more ticks
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::abs(value) < 0.5 * step * 1e-6) value = 0.0;
  return with_minus_sign(fixed_number(value, decimals));  // U+2212 MINUS SIGN, never "-0"
}

}  // namespace swarmbox::render
