// The frame every figure shares: title, axes with nice ticks and a light grid, axis labels and a
// legend to the right of the axes (never over the data). Plot builders describe the frame in a
// FrameSpec; add_frame() lays it out and returns the data viewport.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/draw_list.hpp"

namespace swarmbox::render {

/// Sizes of text and strokes for an output size, scaled from the 1200 x 900 default.
struct FigureStyle {
  double ui = 1.0;          ///< scale factor relative to 1200 x 900
  double title_px = 22.0;   ///< title text size
  double label_px = 18.0;   ///< axis label size
  double tick_px = 15.0;    ///< tick label size
  double legend_px = 15.0;  ///< legend text size
  double axis_width_px = 1.3;
  double grid_width_px = 1.0;
  double tick_length_px = 6.0;
  double margin_px = 16.0;  ///< empty border around the figure

  static FigureStyle for_size(int width, int height);
};

enum class TickFormat {
  decimal,       ///< 1, 2 or 5 x 10^k steps
  power_of_ten,  ///< the axis holds log10(value); labels read 10^k
  pi_multiples,  ///< radians; labels read −π, −π/2, 0, π/2, π
};

/// One legend row: a swatch drawn by the plot builder into `box` (px) and a text.
struct LegendItem {
  std::string text;
  std::function<void(DrawList&, const PixelRect& box, const FigureStyle&)> draw_swatch;
};

/// A colour bar for many robots: ids 0 .. count-1 along robot_colour().
struct ColourBar {
  int count = 0;
  std::string title = "robot id";
};

/// A continuous colour scale: viridis from `lo` (bottom of the bar, darkest) to `hi` (top,
/// brightest), linear or logarithmic in the value. A heatmap colours its cells with it.
struct ValueScale {
  double lo = 0.0;  ///< value at the dark end (> 0 when log10)
  double hi = 1.0;  ///< value at the bright end (> lo)
  bool log10 = false;
  /// 0 at lo, 1 at hi, clamped; along log10(value) when log10.
  double fraction(double value) const;
  /// viridis(fraction(value)), the full map (bright yellow at hi).
  Colour colour(double value) const;
};

/// The legend's continuous colour bar: `scale` with nice ticks (10^k on a log scale).
struct ValueColourBar {
  ValueScale scale;
  std::string title;  ///< what the colour means, e.g. "formation_error [m]"
};

/// Ticks at given world values with given texts (a heatmap's swept values), in place of the
/// automatic ones. Texts that would overlap are thinned to every k-th; the others keep a short
/// unlabelled tick.
struct FixedTicks {
  std::vector<double> values;
  std::vector<std::string> labels;  ///< one per value
};

struct FrameSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  Box data;                   ///< everything the data layer will draw, world units
  bool equal_aspect = false;  ///< one scale for x and y (phase plots)
  double padding_px = 18.0;   ///< free space between the data and the axes box
  double min_extent = 1.0;    ///< smallest world extent shown along an axis
  TickFormat x_format = TickFormat::decimal;
  TickFormat y_format = TickFormat::decimal;
  std::optional<ColourBar> colour_bar;
  std::optional<ValueColourBar> value_bar;  ///< drawn first in the legend column when set
  std::optional<FixedTicks> x_ticks;        ///< absent = automatic ticks along x_format
  std::optional<FixedTicks> y_ticks;
  bool grid = true;  ///< light grid lines at the ticks, under the data
  std::vector<LegendItem> legend;
};

/// Adds title, grid (front of `list.data`), axes box, ticks and labels (overlay, labels) and the
/// legend for `list.width` x `list.height`; sets and returns list.viewport. `legend_bottom_px`,
/// when given, receives the legend box's bottom edge (the plot's top without a legend).
Viewport add_frame(DrawList& list, const FrameSpec& spec, const FigureStyle& style,
                   const TextMeasure& text, double* legend_bottom_px = nullptr);

/// spec.data as the frame fits it (an empty or flat box given spec.min_extent).
Box shown_data_box(const FrameSpec& spec);

/// The largest size within width x height at which an equal-aspect frame leaves no blank band
/// beside its data: the height (or the width) shrinks by the slack, but never below what the
/// legend column needs, 150 px tall or 200 px wide. Other frames keep width x height.
std::pair<int, int> cropped_size(const FrameSpec& spec, const FigureStyle& style,
                                 const TextMeasure& text, int width, int height);

/// Legend swatches shared by the plots.
namespace swatch {
void line(DrawList& list, const PixelRect& box, Stroke stroke);
void patch(DrawList& list, const PixelRect& box, Colour fill, std::optional<Stroke> outline);
/// A marker (filled circle of `radius_px`) on a line, centred in `box`.
void line_with_marker(DrawList& list, const PixelRect& box, Stroke stroke, double radius_px);
}  // namespace swatch

}  // namespace swarmbox::render
