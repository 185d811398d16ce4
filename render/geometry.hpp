// Plain 2-D points and boxes shared by the renderer's stages.
#pragma once

#include <algorithm>
#include <limits>

namespace swarmbox::render {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

/// Axis-aligned box; starts empty (min > max) and grows with include().
struct Box {
  double x_min = std::numeric_limits<double>::infinity();
  double y_min = std::numeric_limits<double>::infinity();
  double x_max = -std::numeric_limits<double>::infinity();
  double y_max = -std::numeric_limits<double>::infinity();

  bool empty() const { return !(x_min <= x_max && y_min <= y_max); }
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
  void include(Point p) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y);
    y_max = std::max(y_max, p.y);
  }
  void include(Point p, double radius) {
    include({p.x - radius, p.y - radius});
    include({p.x + radius, p.y + radius});
  }
  bool contains(Point p) const {
    return p.x >= x_min && p.x <= x_max && p.y >= y_min && p.y <= y_max;
  }
};

/// A rectangle of the output image in pixels; y grows downwards, (left, top) is inclusive.
struct PixelRect {
  double left = 0.0;
  double top = 0.0;
  double right = 0.0;
  double bottom = 0.0;

  double width() const { return right - left; }
  double height() const { return bottom - top; }
};

}  // namespace swarmbox::render
