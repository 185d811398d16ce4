// The draw list: everything a figure shows, as plain primitives (no GL, no fonts loaded). The
// plot builders (phase_plot.hpp, time_series.hpp) fill it; raster.hpp turns it into pixels.
// Sizes of strokes and markers are in output pixels, so a figure reads the same at any zoom.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "render/colour.hpp"
#include "render/geometry.hpp"
#include "render/viewport.hpp"

namespace swarmbox::render {

struct Dash {
  double on_px = 6.0;   ///< drawn length, px
  double off_px = 4.0;  ///< gap length, px
};

struct Stroke {
  Colour colour;
  double width_px = 1.0;
  std::optional<Dash> dash;  ///< absent = solid
};

struct Polyline {
  std::vector<Point> points;
  Stroke stroke;
  bool closed = false;
};

/// A simple (possibly concave) polygon.
struct Polygon {
  std::vector<Point> vertices;
  std::optional<Colour> fill;
  std::optional<Stroke> outline;
};

struct Circle {
  Point centre;
  double radius = 1.0;
  bool radius_in_pixels = false;  ///< markers keep their size; footprints scale with the world
  std::optional<Colour> fill;
  std::optional<Stroke> outline;
};

using Shape = std::variant<Polyline, Polygon, Circle>;

enum class HAlign { left, centre, right };
enum class VAlign { top, middle, baseline, bottom };

/// Text in output pixels. `vertical` text reads bottom to top (a y-axis label), centred on at.y
/// with its capitals' tops at at.x; the aligns then do not apply.
struct Label {
  std::string text;  ///< UTF-8
  Point at;          ///< px
  double size_px = 14.0;
  Colour colour;
  HAlign h_align = HAlign::left;
  VAlign v_align = VAlign::baseline;
  bool vertical = false;
};

struct DrawList {
  int width = 0;   ///< px
  int height = 0;  ///< px
  Colour background = {255, 255, 255};
  Viewport viewport;           ///< world -> px of the `data` layer
  std::vector<Shape> data;     ///< world coordinates, clipped to viewport.pixels()
  std::vector<Shape> overlay;  ///< px, drawn after `data` (axes, ticks, legend)
  std::vector<Label> labels;   ///< px, drawn last
};

/// Width of a text at a size; the real one is the loaded font, tests may use a stand-in.
class TextMeasure {
 public:
  virtual ~TextMeasure() = default;
  virtual double width_px(std::string_view utf8, double size_px) const = 0;
};

}  // namespace swarmbox::render
