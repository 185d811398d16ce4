// Sweep plots: a metric over the swept grid, as plain numbers (render/ never sees the sweep's
// plan or results; the app converts its SweepSummary into these structs).
//
//   two swept numeric keys -> heatmap: one equal cell per grid point, labelled with the swept
//     values, coloured by
//     the metric's mean over seeds (viridis, colour bar), missing cells hatched grey;
//   one swept numeric key  -> line plot: the mean over seeds with the min..max band, missing
//     points as hatched grey columns.
//
// Errors: inconsistent sizes, non-finite or repeated swept values throw InputError; no font, no
// GL context or an unwritable file throw RenderError.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/draw_list.hpp"
#include "render/figure.hpp"
#include "render/image.hpp"
#include "render/render_scene.hpp"

namespace swarmbox::render {

/// How values map onto the colours (heatmap) or the y axis (line plot).
enum class ValueAxis {
  automatic,  ///< log10 when every value is > 0 and they span at least a factor of 100
  linear,
  log10,  ///< needs every value > 0 (InputError otherwise)
};

struct HeatmapData {
  std::string title;
  std::string x_label;      ///< the first swept key, e.g. "controller.c"
  std::string y_label;      ///< the second swept key
  std::string value_label;  ///< colour bar title, e.g. "formation_error [m]"
  std::vector<double> xs;   ///< swept values of the x key, distinct, any order
  std::vector<double> ys;   ///< swept values of the y key, distinct, any order
  /// Row-major, y then x: values[iy * xs.size() + ix]; nullopt (or non-finite) = no value.
  std::vector<std::optional<double>> values;
  /// Legend text of the hatched "no value" cells (shown only when some cell has none).
  std::string missing_label = "no value";
  ValueAxis scale = ValueAxis::automatic;
  /// Print each cell's value in it when the cells are large enough for the text.
  bool annotate = true;
};

struct LinePoint {
  double x = 0.0;              ///< swept value
  std::optional<double> mean;  ///< nullopt (or non-finite) = no value at this x
  std::optional<double> min;   ///< spread over seeds; absent = the mean
  std::optional<double> max;
};

struct LineData {
  std::string title;
  std::string x_label;            ///< the swept key
  std::string y_label;            ///< the metric, e.g. "convergence_time [s]"
  std::vector<LinePoint> points;  ///< distinct x, any order
  std::string mean_label = "mean";
  /// "min–max"; when every min == max there is no band and the mean's entry says "(min = max)".
  std::string spread_label = "min\xE2\x80\x93max";
  std::string missing_label = "no value";
  ValueAxis scale = ValueAxis::automatic;
};

/// The colour scale of a heatmap's present values: lo = the smallest, hi = the largest (so the
/// largest cell is the map's brightest colour); a single value (or none) gets a range around it.
ValueScale heatmap_scale(const HeatmapData& data);

/// The heatmap's world coordinates are ranks: the cell of the i-th smallest x and the j-th
/// smallest y is centred on (i, j) and 1 x 1 in size, whatever the spacing of the swept values;
/// the ticks at the cell centres name the values.
DrawList build_heatmap(const HeatmapData& data, const RenderOptions& options,
                       const TextMeasure& text);
DrawList build_line_plot(const LineData& data, const RenderOptions& options,
                         const TextMeasure& text);

Image render_heatmap_image(const HeatmapData& data, const RenderOptions& options);
Image render_line_plot_image(const LineData& data, const RenderOptions& options);

/// Write the figure to `path` atomically (see png.hpp).
void render_heatmap_png(const HeatmapData& data, const RenderOptions& options,
                        const std::string& path);
void render_line_plot_png(const LineData& data, const RenderOptions& options,
                          const std::string& path);

/// The fill and hatch colours of a "no value" cell (the hatch lines are darker than the fill).
namespace missing_style {
inline constexpr Colour kFill{222, 222, 222};
inline constexpr Colour kHatch{150, 150, 150};
}  // namespace missing_style

}  // namespace swarmbox::render
