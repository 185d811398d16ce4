#include "render/sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "render/font.hpp"
#include "render/phase_plot.hpp"
#include "render/png.hpp"
#include "render/raster.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox::render {

namespace {

constexpr Colour kMeanColour{0, 114, 178};  // Okabe–Ito blue

bool present(const std::optional<double>& value) {
  return value && std::isfinite(*value);
}

/// Indices of `values` in ascending order; throws InputError for non-finite or repeated values.
std::vector<std::size_t> checked_order(const std::vector<double>& values, const std::string& what) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (double v : values)
    if (!std::isfinite(v))
      throw InputError("render: " + what + " holds a non-finite value (" + std::to_string(v) + ")");
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (values[order[k]] == values[order[k - 1]])
      throw InputError("render: " + what + " holds " + plot_label(values[order[k]], 6) +
                       " twice; each swept value must appear once");
  return order;
}

/// Cell edges around ascending values: midway between neighbours, the outer cells as wide as
/// their inner half. One value gets a cell of +-25 % of itself (or +-0.5 around 0).
std::vector<double> cell_edges(const std::vector<double>& sorted) {
  std::vector<double> edges(sorted.size() + 1);
  if (sorted.size() == 1) {
    const double half = sorted[0] != 0.0 ? 0.25 * std::abs(sorted[0]) : 0.5;
    return {sorted[0] - half, sorted[0] + half};
  }
  for (std::size_t k = 1; k < sorted.size(); ++k) edges[k] = 0.5 * (sorted[k - 1] + sorted[k]);
  edges.front() = sorted.front() - (edges[1] - sorted.front());
  edges.back() = sorted.back() + (sorted.back() - edges[sorted.size() - 1]);
  return edges;
}

std::vector<double> sorted_by(const std::vector<double>& values,
                              const std::vector<std::size_t>& order) {
  std::vector<double> sorted;
  for (std::size_t k : order) sorted.push_back(values[k]);
  return sorted;
}

/// Whether `values` are drawn on a log scale.
bool use_log(ValueAxis axis, const std::vector<double>& values, const std::string& where) {
  const bool positive = std::all_of(values.begin(), values.end(), [](double v) { return v > 0.0; });
  if (axis == ValueAxis::log10) {
    if (!positive) throw InputError("render: " + where + ": a log scale needs every value > 0");
    return !values.empty();
  }
  if (axis == ValueAxis::linear || values.empty() || !positive) return false;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return *hi >= 100.0 * *lo;
}

/// The "no value" pattern in output px: a light grey fill with dark diagonal hatching. The
/// hatch lines sit on one grid across the image, so neighbouring cells read as one area.
std::vector<Shape> missing_pattern(const PixelRect& box, double ui) {
  std::vector<Shape> shapes;
  shapes.push_back(Polygon{
      {{box.left, box.top}, {box.right, box.top}, {box.right, box.bottom}, {box.left, box.bottom}},
      missing_style::kFill,
      std::nullopt});
  const double spacing = 9.0 * ui;
  const Stroke stroke{missing_style::kHatch, std::max(1.0, 1.1 * ui), std::nullopt};
  // Lines x + y = c ("/" on screen), clipped to the box.
  for (double c = std::ceil((box.left + box.top) / spacing) * spacing; c < box.right + box.bottom;
       c += spacing) {
    const double x0 = std::max(box.left, c - box.bottom);
    const double x1 = std::min(box.right, c - box.top);
    if (x1 - x0 < 0.5) continue;
    shapes.push_back(Polyline{{{x0, c - x0}, {x1, c - x1}}, stroke, false});
  }
  return shapes;
}

/// The pattern in the data layer (world coordinates), so the plot's clip applies.
void add_missing(DrawList& list, const PixelRect& box, double ui) {
  for (Shape shape : missing_pattern(box, ui)) {
    const auto to_world = [&](std::vector<Point>& points) {
      for (Point& p : points) p = list.viewport.to_world(p);
    };
    if (auto* line = std::get_if<Polyline>(&shape)) to_world(line->points);
    if (auto* polygon = std::get_if<Polygon>(&shape)) to_world(polygon->vertices);
    list.data.push_back(std::move(shape));
  }
}

LegendItem missing_legend(const std::string& text) {
  return {
      text, [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
        const double inset = 0.18 * b.height();
        const PixelRect box{b.left + 4, b.top + inset, b.right - 4, b.bottom - inset};
        for (Shape& shape : missing_pattern(box, st.ui)) l.overlay.push_back(std::move(shape));
        l.overlay.push_back(Polyline{{{box.left, box.top},
                                      {box.right, box.top},
                                      {box.right, box.bottom},
                                      {box.left, box.bottom}},
                                     Stroke{missing_style::kHatch, st.grid_width_px, std::nullopt},
                                     true});
      }};
}

PixelRect pixel_rect(const Viewport& viewport, Point a, Point b) {
  const Point p = viewport.to_pixel(a);
  const Point q = viewport.to_pixel(b);
  return {std::min(p.x, q.x), std::min(p.y, q.y), std::max(p.x, q.x), std::max(p.y, q.y)};
}

/// A heatmap axis: cell k spans k - 0.5 .. k + 0.5 (k = rank of the swept value).
std::vector<double> rank_edges(std::size_t count) {
  std::vector<double> edges;
  for (std::size_t k = 0; k <= count; ++k) edges.push_back(static_cast<double>(k) - 0.5);
  return edges;
}

/// A tick at each cell's centre, labelled with its swept value.
FixedTicks rank_ticks(const std::vector<double>& sorted) {
  FixedTicks ticks;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    ticks.values.push_back(static_cast<double>(k));
    ticks.labels.push_back(plot_label(sorted[k], 6));
  }
  return ticks;
}

}  // namespace

ValueScale heatmap_scale(const HeatmapData& data) {
  std::vector<double> values;
  for (const auto& v : data.values)
    if (present(v)) values.push_back(*v);
  ValueScale scale;
  scale.log10 = use_log(data.scale, values, "heatmap \"" + data.title + "\"");
  if (values.empty()) return scale;  // 0..1, nothing is coloured by it
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  scale.lo = *lo;
  scale.hi = *hi;
  if (!(scale.hi > scale.lo)) {  // one value: put it in the middle of the map
    if (scale.log10) {
      scale.lo /= 2.0;
      scale.hi *= 2.0;
    } else {
      const double half = scale.lo != 0.0 ? 0.5 * std::abs(scale.lo) : 0.5;
      scale.lo -= half;
      scale.hi += half;
    }
  }
  return scale;
}

DrawList build_heatmap(const HeatmapData& data, const RenderOptions& options,
                       const TextMeasure& text) {
  check_render_options(options);
  if (data.xs.empty() || data.ys.empty())
    throw InputError("render: heatmap \"" + data.title + "\" needs at least one x and one y value");
  if (data.values.size() != data.xs.size() * data.ys.size())
    throw InputError("render: heatmap \"" + data.title + "\" has " +
                     std::to_string(data.values.size()) + " values for " +
                     std::to_string(data.xs.size()) + " x " + std::to_string(data.ys.size()) +
                     " cells");
  const auto x_order = checked_order(data.xs, "heatmap x values (" + data.x_label + ")");
  const auto y_order = checked_order(data.ys, "heatmap y values (" + data.y_label + ")");
  // Equal cells whatever the spacing of the values (4, 8, 16 reads as well as 0.25, 0.5, 0.75).
  const std::vector<double> x_edges = rank_edges(x_order.size());
  const std::vector<double> y_edges = rank_edges(y_order.size());
  const ValueScale scale = heatmap_scale(data);
  const bool any_missing = std::any_of(data.values.begin(), data.values.end(),
                                       [](const auto& v) { return !present(v); });
  const FigureStyle style = FigureStyle::for_size(options.width, options.height);

  DrawList list;
  list.width = options.width;
  list.height = options.height;
  FrameSpec frame;
  frame.title = data.title;
  frame.x_label = data.x_label;
  frame.y_label = data.y_label;
  frame.data.include({x_edges.front(), y_edges.front()});
  frame.data.include({x_edges.back(), y_edges.back()});
  frame.padding_px = 0.0;
  frame.grid = false;
  frame.x_ticks = rank_ticks(sorted_by(data.xs, x_order));
  frame.y_ticks = rank_ticks(sorted_by(data.ys, y_order));
  const bool any_value =
      std::any_of(data.values.begin(), data.values.end(), [](const auto& v) { return present(v); });
  if (any_value) frame.value_bar = ValueColourBar{scale, data.value_label};  // else nothing to read
  if (any_missing) frame.legend.push_back(missing_legend(data.missing_label));
  const Viewport viewport = add_frame(list, frame, style, text);

  // Cells, then the white lines between them.
  const std::size_t nx = data.xs.size();
  struct Cell {
    PixelRect px;
    double value;
  };
  std::vector<Cell> filled;
  for (std::size_t j = 0; j < y_order.size(); ++j)
    for (std::size_t i = 0; i < x_order.size(); ++i) {
      const auto& value = data.values[y_order[j] * nx + x_order[i]];
      const Point a{x_edges[i], y_edges[j]};
      const Point b{x_edges[i + 1], y_edges[j + 1]};
      if (!present(value)) {
        add_missing(list, pixel_rect(viewport, a, b), style.ui);
        continue;
      }
      list.data.push_back(
          Polygon{{a, {b.x, a.y}, b, {a.x, b.y}}, scale.colour(*value), std::nullopt});
      filled.push_back({pixel_rect(viewport, a, b), *value});
    }
  const Stroke separator{palette::kBackground, std::max(1.0, 1.2 * style.ui), std::nullopt};
  const Box& world = viewport.world();
  for (std::size_t i = 1; i + 1 < x_edges.size(); ++i)
    list.data.push_back(
        Polyline{{{x_edges[i], world.y_min}, {x_edges[i], world.y_max}}, separator, false});
  for (std::size_t j = 1; j + 1 < y_edges.size(); ++j)
    list.data.push_back(
        Polyline{{{world.x_min, y_edges[j]}, {world.x_max, y_edges[j]}}, separator, false});

  // Each cell's value printed in it, when every text fits its cell.
  if (data.annotate && !filled.empty()) {
    const double size_px = std::max(10.0, 0.95 * style.tick_px);
    bool fits = true;
    for (const Cell& cell : filled)
      fits =
          fits &&
          text.width_px(plot_label(cell.value, 3), size_px) + 10.0 * style.ui <= cell.px.width() &&
          1.8 * size_px <= cell.px.height();
    if (fits)
      for (const Cell& cell : filled)
        list.labels.push_back(
            {plot_label(cell.value, 3),
             {0.5 * (cell.px.left + cell.px.right), 0.5 * (cell.px.top + cell.px.bottom)},
             size_px,
             scale.fraction(cell.value) < 0.6 ? palette::kBackground : palette::kText,
             HAlign::centre,
             VAlign::middle,
             false});
  }
  return list;
}

DrawList build_line_plot(const LineData& data, const RenderOptions& options,
                         const TextMeasure& text) {
  check_render_options(options);
  if (data.points.empty())
    throw InputError("render: line plot \"" + data.title + "\" needs at least one point");
  std::vector<double> xs;
  for (const LinePoint& p : data.points) xs.push_back(p.x);
  const auto order = checked_order(xs, "line plot x values (" + data.x_label + ")");
  std::vector<LinePoint> points;
  for (std::size_t k : order) points.push_back(data.points[k]);

  // Each present point's (mean, low, high); the spread defaults to the mean.
  struct Span {
    double mean, low, high;
  };
  std::vector<std::optional<Span>> spans;
  std::vector<double> values;
  bool has_spread = false;
  for (const LinePoint& p : points) {
    if (!present(p.mean)) {
      spans.emplace_back();
      continue;
    }
    const double low = present(p.min) ? std::min(*p.min, *p.mean) : *p.mean;
    const double high = present(p.max) ? std::max(*p.max, *p.mean) : *p.mean;
    spans.push_back(Span{*p.mean, low, high});
    has_spread = has_spread || high > low;
    values.insert(values.end(), {*p.mean, low, high});
  }
  const bool log_y = use_log(data.scale, values, "line plot \"" + data.title + "\"");
  const auto y_of = [log_y](double v) { return log_y ? std::log10(v) : v; };
  const bool any_missing = values.size() < 3 * points.size();
  const FigureStyle style = FigureStyle::for_size(options.width, options.height);
  const double line_px = 2.0 * style.ui;
  const double marker_px = 4.0 * style.ui;
  const Colour band_colour = mix(kMeanColour, palette::kBackground, 0.75);

  DrawList list;
  list.width = options.width;
  list.height = options.height;
  FrameSpec frame;
  frame.title = data.title;
  frame.x_label = data.x_label;
  frame.y_label = data.y_label;
  const std::vector<double> sorted_x = sorted_by(xs, order);
  const std::vector<double> edges = cell_edges(sorted_x);
  // Every x (a missing point's column too), the y range of the present values only.
  const double some_y = values.empty() ? 0.0 : y_of(values.front());
  for (std::size_t k = 0; k < points.size(); ++k) {
    frame.data.include({sorted_x[k], spans[k] ? y_of(spans[k]->low) : some_y});
    if (spans[k]) frame.data.include({sorted_x[k], y_of(spans[k]->high)});
  }
  if (values.empty()) frame.data.include({sorted_x.front(), 1.0});
  frame.y_format = log_y ? TickFormat::power_of_ten : TickFormat::decimal;
  // A tiny range (e.g. 1e-4 .. 3e-4 on a linear axis) still spans the plot.
  frame.min_extent = values.empty() ? 1.0 : std::max(1e-12, 0.1 * std::abs(frame.data.y_max));
  if (sorted_x.size() == 1) frame.min_extent = std::max(frame.min_extent, edges[1] - edges[0]);
  // A spread was given but is zero everywhere (e.g. seeds that do not change the run): say so
  // rather than leave the reader looking for a band.
  const bool spread_given = std::any_of(points.begin(), points.end(), [](const LinePoint& p) {
    return present(p.min) || present(p.max);
  });
  const std::string mean_text =
      !has_spread && spread_given ? data.mean_label + " (min = max)" : data.mean_label;
  frame.legend.push_back(
      {mean_text, [line_px, marker_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
         swatch::line_with_marker(l, b, Stroke{kMeanColour, line_px, std::nullopt}, marker_px);
       }});
  if (has_spread)
    frame.legend.push_back(
        {data.spread_label, [band_colour](DrawList& l, const PixelRect& b, const FigureStyle&) {
           swatch::patch(l, b, band_colour, std::nullopt);
         }});
  if (any_missing) frame.legend.push_back(missing_legend(data.missing_label));
  const Viewport viewport = add_frame(list, frame, style, text);
  const Box& world = viewport.world();

  // Missing points: hatched columns half way to each neighbour, over the grid.
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!spans[k]) {
      const double left = sorted_x[k] - 0.5 * (sorted_x[k] - edges[k]);
      const double right = sorted_x[k] + 0.5 * (edges[k + 1] - sorted_x[k]);
      add_missing(list,
                  pixel_rect(viewport, {std::max(left, world.x_min), world.y_min},
                             {std::min(right, world.x_max), world.y_max}),
                  style.ui);
    }

  // Runs of consecutive present points: band, then line, then markers on top.
  std::vector<std::vector<std::size_t>> runs;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!spans[k]) continue;
    if (runs.empty() || runs.back().back() + 1 != k) runs.emplace_back();
    runs.back().push_back(k);
  }
  for (const auto& run : runs) {
    if (!has_spread) break;
    if (run.size() == 1) {  // a lone point: its spread as a bar
      const Span& s = *spans[run[0]];
      list.data.push_back(
          Polyline{{{sorted_x[run[0]], y_of(s.low)}, {sorted_x[run[0]], y_of(s.high)}},
                   Stroke{band_colour, 3.0 * marker_px, std::nullopt},
                   false});
      continue;
    }
    Polygon band{{}, band_colour, std::nullopt};
    for (std::size_t k : run) band.vertices.push_back({sorted_x[k], y_of(spans[k]->high)});
    for (auto k = run.rbegin(); k != run.rend(); ++k)
      band.vertices.push_back({sorted_x[*k], y_of(spans[*k]->low)});
    list.data.push_back(std::move(band));
  }
  for (const auto& run : runs) {
    Polyline line{{}, Stroke{kMeanColour, line_px, std::nullopt}, false};
    for (std::size_t k : run) line.points.push_back({sorted_x[k], y_of(spans[k]->mean)});
    if (line.points.size() >= 2) list.data.push_back(std::move(line));
  }
  for (const auto& run : runs)
    for (std::size_t k : run)
      list.data.push_back(Circle{{sorted_x[k], y_of(spans[k]->mean)},
                                 marker_px,
                                 true,
                                 kMeanColour,
                                 Stroke{palette::kBackground, 0.8 * line_px, std::nullopt}});
  return list;
}

Image render_heatmap_image(const HeatmapData& data, const RenderOptions& options) {
  const Font font(find_font(options.font_path));
  return rasterize(build_heatmap(data, options, font), font, options.supersample);
}

Image render_line_plot_image(const LineData& data, const RenderOptions& options) {
  const Font font(find_font(options.font_path));
  return rasterize(build_line_plot(data, options, font), font, options.supersample);
}

void render_heatmap_png(const HeatmapData& data, const RenderOptions& options,
                        const std::string& path) {
  write_png(render_heatmap_image(data, options), path);
}

void render_line_plot_png(const LineData& data, const RenderOptions& options,
                          const std::string& path) {
  write_png(render_line_plot_image(data, options), path);
}

}  // namespace swarmbox::render
