#include "render/figure.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>

#include "sim/base/number_text.hpp"

namespace swarmbox::render {

namespace {

/// A tick's text; a power of ten carries its exponent separately (drawn raised and smaller).
struct TickText {
  std::string base;
  std::string superscript;
};

struct AxisTicks {
  std::vector<double> values;  ///< world units of the axis
  std::vector<TickText> texts;
  std::vector<double> minor;  ///< unlabelled short ticks (2..9 x 10^k on a log axis)
};

constexpr double kSuperscriptScale = 0.72;

double text_width(const TickText& t, double size_px, const TextMeasure& text) {
  double width = text.width_px(t.base, size_px);
  if (!t.superscript.empty()) width += text.width_px(t.superscript, size_px * kSuperscriptScale);
  return width;
}

std::string with_minus(int value) {
  std::string digits = std::to_string(std::abs(value));
  return value < 0 ? "\xE2\x88\x92" + digits : digits;
}

std::string pi_fraction(long halves) {
  if (halves == 0) return "0";
  const std::string sign = halves < 0 ? "\xE2\x88\x92" : "";
  const long n = std::labs(halves);
  const std::string pi = "\xCF\x80";
  if (n % 2 == 0) return sign + (n == 2 ? "" : std::to_string(n / 2)) + pi;
  return sign + (n == 1 ? "" : std::to_string(n)) + pi + "/2";
}

/// A log axis (world = log10(value)) spanning about a decade or less: plain-number ticks, always
/// at least two: 1, 2, 5 x 10^k; else 1 .. 9 x 10^k; else evenly spaced values (a range within
/// one 1-2-5 step, e.g. 0.31 .. 0.47), each at its log10.
AxisTicks sub_decade_ticks(double lo, double hi, double wanted) {
  AxisTicks ticks;
  const auto mantissas = [&](std::initializer_list<double> ms) {
    ticks = {};
    for (int k = static_cast<int>(std::floor(lo)) - 1; k <= static_cast<int>(std::ceil(hi)); ++k)
      for (double m : ms) {
        const double v = std::log10(m) + k;
        if (v < lo - 1e-9 || v > hi + 1e-9) continue;
        ticks.values.push_back(v);
        ticks.texts.push_back({significant_number(m * std::pow(10.0, k), 6), ""});
      }
    // Too dense for the axis (labels would overlap): not this set.
    for (std::size_t k = 1; k < ticks.values.size(); ++k)
      if (ticks.values[k] - ticks.values[k - 1] < 0.5 * wanted) return false;
    return ticks.values.size() >= 2;
  };
  if (mantissas({1.0, 2.0, 5.0})) return ticks;
  if (mantissas({1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0})) return ticks;
  // Linear steps in the value: the range is narrow, so they are nearly even on the log axis.
  ticks = {};
  const double v_lo = std::pow(10.0, lo), v_hi = std::pow(10.0, hi);
  double step = nice_step((v_hi - v_lo) / 4.0);
  std::vector<double> values = ticks_in(v_lo, v_hi, step);
  // x 0.4 then up to the next 1-2-5 step: 1 -> 0.5 -> 0.2 -> 0.1, always smaller.
  for (int k = 0; k < 60 && values.size() < 2; ++k) {
    step = nice_step(step * 0.4);
    values = ticks_in(v_lo, v_hi, step);
  }
  for (double v : values) {
    if (!(v > 0)) continue;
    ticks.values.push_back(std::log10(v));
    ticks.texts.push_back({tick_label(v, step), ""});
  }
  return ticks;
}

AxisTicks make_ticks(TickFormat format, double lo, double hi, double units_per_px,
                     double target_spacing_px) {
  AxisTicks ticks;
  const double wanted = target_spacing_px * units_per_px;
  switch (format) {
    case TickFormat::decimal: {
      const double step = nice_step(wanted);
      ticks.values = ticks_in(lo, hi, step);
      for (double v : ticks.values) ticks.texts.push_back({tick_label(v, step), ""});
      break;
    }
    case TickFormat::power_of_ten: {
      if (hi - lo >= 1.0) {  // whole decades
        const double step = std::max(1.0, std::round(nice_step(wanted)));
        ticks.values = ticks_in(lo, hi, step);
        for (double v : ticks.values)
          ticks.texts.push_back({"10", with_minus(static_cast<int>(std::lround(v)))});
        if (step == 1.0 && hi - lo <= 12.0)
          for (int k = static_cast<int>(std::floor(lo)); k <= static_cast<int>(std::ceil(hi)); ++k)
            for (int m = 2; m <= 9; ++m) {
              const double v = k + std::log10(m);
              if (v >= lo && v <= hi) ticks.minor.push_back(v);
            }
        if (ticks.values.size() >= 2) break;
        ticks = {};  // one decade mark only (e.g. 0.05 .. 1.1): label 1, 2, 5 x 10^k instead
      }
      ticks = sub_decade_ticks(lo, hi, wanted);
      break;
    }
    case TickFormat::pi_multiples: {
      const double half_pi = std::numbers::pi / 2;
      const double step = half_pi * std::max(1.0, std::ceil(wanted / half_pi));
      for (double v : ticks_in(lo, hi, step)) {
        ticks.values.push_back(v);
        ticks.texts.push_back({pi_fraction(std::lround(v / half_pi)), ""});
      }
      break;
    }
  }
  return ticks;
}

/// Places a tick text (with its optional superscript) as labels.
void add_tick_text(DrawList& list, const TickText& t, Point at, HAlign h, VAlign v, double size_px,
                   const TextMeasure& text) {
  const double sup_px = size_px * kSuperscriptScale;
  const double total = text_width(t, size_px, text);
  double left = at.x;
  if (h == HAlign::centre) left -= 0.5 * total;
  if (h == HAlign::right) left -= total;
  list.labels.push_back({t.base, {left, at.y}, size_px, palette::kText, HAlign::left, v, false});
  if (t.superscript.empty()) return;
  // Raise the exponent by about half a cap height of the base text.
  double baseline_shift = 0.45 * size_px;
  list.labels.push_back({t.superscript,
                         {left + text.width_px(t.base, size_px), at.y - baseline_shift},
                         sup_px,
                         palette::kText,
                         HAlign::left,
                         v,
                         false});
}

Polyline segment(Point a, Point b, Colour colour, double width) {
  return Polyline{{a, b}, Stroke{colour, width, std::nullopt}, false};
}

/// Fixed ticks, every `stride`-th labelled so that neighbouring texts keep `gap` between them.
AxisTicks fixed_ticks(const FixedTicks& fixed, double px_per_unit, bool along_x, double size_px,
                      double gap, const TextMeasure& text) {
  std::vector<std::size_t> order(fixed.values.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return fixed.values[a] < fixed.values[b]; });
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < order.size(); ++k)
    spacing =
        std::min(spacing, (fixed.values[order[k]] - fixed.values[order[k - 1]]) * px_per_unit);
  double needed = size_px * 1.4;
  if (along_x)
    for (const std::string& label : fixed.labels)
      needed = std::max(needed, text.width_px(label, size_px) + 2 * gap);
  const std::size_t stride =
      spacing > 0 && std::isfinite(spacing)
          ? std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(needed / spacing - 1e-9)))
          : 1;
  AxisTicks ticks;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double value = fixed.values[order[k]];
    if (k % stride == 0) {
      ticks.values.push_back(value);
      ticks.texts.push_back({order[k] < fixed.labels.size() ? fixed.labels[order[k]] : "", ""});
    } else {
      ticks.minor.push_back(value);
    }
  }
  return ticks;
}

/// Height of a value colour bar next to a plot of `plot_h` px.
double value_bar_height(double plot_h, double ui) {
  return std::clamp(plot_h * 0.6, 100.0 * ui, 480.0 * ui);
}

/// The bar's axis: lo..hi, or log10(lo)..log10(hi).
struct BarAxis {
  double lo = 0.0;
  double hi = 1.0;
};

BarAxis bar_axis(const ValueScale& scale) {
  if (scale.log10) return {std::log10(scale.lo), std::log10(scale.hi)};
  return {scale.lo, scale.hi};
}

AxisTicks value_bar_ticks(const ValueScale& scale, double bar_h, double ui) {
  const BarAxis axis = bar_axis(scale);
  AxisTicks ticks = make_ticks(scale.log10 ? TickFormat::power_of_ten : TickFormat::decimal,
                               axis.lo, axis.hi, (axis.hi - axis.lo) / bar_h, 40.0 * ui);
  if (ticks.values.size() < 2) {  // a narrow log range: name both ends
    ticks = {};
    for (double v : {axis.lo, axis.hi}) {
      ticks.values.push_back(v);
      ticks.texts.push_back({significant_number(scale.log10 ? std::pow(10.0, v) : v, 3), ""});
    }
  }
  return ticks;
}

/// Where the frame's parts go, px: the plot area's edges (before the y tick labels are measured)
/// and the legend column right of it.
struct FrameLayout {
  double gap = 0.0;         ///< the spacing unit between parts
  double swatch_w = 0.0;    ///< legend swatch width
  double legend_pad = 0.0;  ///< inner padding of the legend box
  double row_h = 0.0;       ///< legend row height
  double bar_w = 0.0;       ///< colour bar width
  double legend_w = 0.0;    ///< legend box width, padding included; 0 without a legend
  bool has_legend = false;
  double top = 0.0;     ///< plot top: below the title
  double bottom = 0.0;  ///< plot bottom: above the x tick labels and the x label
  double right = 0.0;   ///< plot right: left of the legend column
  double value_bar_h = 0.0;
  AxisTicks value_ticks;  ///< the value colour bar's ticks (empty without one)
};

/// The legend column's width from its rows, colour bar and value bar (their widest text).
double legend_width(const FrameSpec& spec, const FigureStyle& style, const TextMeasure& text,
                    const FrameLayout& layout) {
  double legend_w = 0.0;
  for (const LegendItem& item : spec.legend)
    legend_w = std::max(legend_w,
                        layout.swatch_w + layout.gap + text.width_px(item.text, style.legend_px));
  if (spec.colour_bar) {
    const std::string widest = std::to_string(std::max(0, spec.colour_bar->count - 1));
    legend_w =
        std::max(legend_w, layout.bar_w + layout.gap + text.width_px(widest, style.legend_px));
    legend_w = std::max(legend_w, text.width_px(spec.colour_bar->title, style.legend_px));
  }
  if (spec.value_bar) {
    double widest = 0.0;
    for (const TickText& t : layout.value_ticks.texts)
      widest = std::max(widest, text_width(t, style.legend_px, text));
    legend_w = std::max(legend_w, layout.bar_w + layout.gap + widest);
    legend_w = std::max(legend_w, text.width_px(spec.value_bar->title, style.legend_px));
  }
  return legend_w;
}

FrameLayout lay_out_frame(const DrawList& list, const FrameSpec& spec, const FigureStyle& style,
                          const TextMeasure& text) {
  const double ui = style.ui;
  FrameLayout layout;
  layout.gap = 8.0 * ui;
  layout.swatch_w = 36.0 * ui;
  layout.legend_pad = 10.0 * ui;
  layout.row_h = std::max(style.legend_px * 1.6, 18.0 * ui);
  layout.bar_w = 18.0 * ui;
  layout.top = style.margin_px + (spec.title.empty() ? 0.0 : style.title_px * 1.9);
  layout.bottom = list.height - style.margin_px - style.label_px * 1.25 - layout.gap -
                  style.tick_px * 1.2 - style.tick_length_px - 0.5 * layout.gap;
  // The value bar's ticks depend only on its height, which depends only on the plot's height.
  layout.value_bar_h = value_bar_height(layout.bottom - layout.top, ui);
  if (spec.value_bar)
    layout.value_ticks = value_bar_ticks(spec.value_bar->scale, layout.value_bar_h, ui);
  layout.legend_w = legend_width(spec, style, text, layout);
  layout.has_legend = layout.legend_w > 0;
  if (layout.has_legend) layout.legend_w += 2 * layout.legend_pad;
  layout.right =
      list.width - style.margin_px - (layout.has_legend ? layout.legend_w + 2.0 * layout.gap : 0.0);
  return layout;
}

/// The data viewport and the ticks along its axes.
struct PlotAxes {
  Viewport viewport;
  AxisTicks x_ticks, y_ticks;
};

/// Fits the data into the plot area and picks the ticks. Two passes: the y tick labels' width
/// decides the left edge, which moves the ticks.
PlotAxes fit_axes(const FrameSpec& spec, const FigureStyle& style, const TextMeasure& text,
                  const FrameLayout& layout) {
  const double ui = style.ui;
  const double gap = layout.gap;
  const double ticks_left_of_label = style.margin_px + style.label_px * 1.25 + gap;
  double y_tick_width = text.width_px("0.0", style.tick_px);
  PlotAxes axes;
  for (int pass = 0; pass < 2; ++pass) {
    const PixelRect area{ticks_left_of_label + y_tick_width + 0.75 * gap + style.tick_length_px,
                         layout.top, layout.right, layout.bottom};
    Viewport& viewport = axes.viewport;
    viewport = spec.equal_aspect
                   ? Viewport::fit_equal_aspect(spec.data, area, spec.padding_px, spec.min_extent)
                   : Viewport::fit_independent(spec.data, area, spec.padding_px, spec.min_extent);
    const Box& w = viewport.world();
    const double x_spacing = spec.equal_aspect ? 90.0 * ui : 110.0 * ui;
    const double y_spacing = spec.equal_aspect ? 90.0 * ui : 60.0 * ui;
    axes.x_ticks = make_ticks(spec.x_format, w.x_min, w.x_max, 1.0 / viewport.scale_x(), x_spacing);
    axes.y_ticks = make_ticks(spec.y_format, w.y_min, w.y_max, 1.0 / viewport.scale_y(), y_spacing);
    if (spec.equal_aspect && spec.x_format == TickFormat::decimal &&
        spec.y_format == TickFormat::decimal) {
      // One scale, so one step: the grid is made of squares.
      axes.x_ticks = make_ticks(spec.x_format, w.x_min, w.x_max, 1.0 / viewport.scale_x(),
                                std::max(x_spacing, y_spacing));
      axes.y_ticks = make_ticks(spec.y_format, w.y_min, w.y_max, 1.0 / viewport.scale_x(),
                                std::max(x_spacing, y_spacing));
    }
    if (spec.x_ticks)
      axes.x_ticks = fixed_ticks(*spec.x_ticks, viewport.scale_x(), true, style.tick_px, gap, text);
    if (spec.y_ticks)
      axes.y_ticks =
          fixed_ticks(*spec.y_ticks, viewport.scale_y(), false, style.tick_px, gap, text);
    double widest = 0.0;
    for (const TickText& t : axes.y_ticks.texts)
      widest = std::max(widest, text_width(t, style.tick_px, text));
    if (pass == 0) y_tick_width = widest;
  }
  return axes;
}

/// Grid lines at the major ticks, at the front of the data layer (under everything it draws).
void add_grid(DrawList& list, const FigureStyle& style, const PlotAxes& axes) {
  const Box& world = axes.viewport.world();
  std::vector<Shape> grid;
  for (double x : axes.x_ticks.values)
    grid.push_back(
        segment({x, world.y_min}, {x, world.y_max}, palette::kGrid, style.grid_width_px));
  for (double y : axes.y_ticks.values)
    grid.push_back(
        segment({world.x_min, y}, {world.x_max, y}, palette::kGrid, style.grid_width_px));
  list.data.insert(list.data.begin(), grid.begin(), grid.end());
}

/// The axes box, the major ticks with their texts and the unlabelled minor ticks.
void add_axes(DrawList& list, const FigureStyle& style, const PlotAxes& axes, double gap,
              const TextMeasure& text) {
  const Viewport& viewport = axes.viewport;
  const PixelRect& plot = viewport.pixels();
  list.overlay.push_back(Polyline{{{plot.left, plot.top},
                                   {plot.right, plot.top},
                                   {plot.right, plot.bottom},
                                   {plot.left, plot.bottom}},
                                  Stroke{palette::kAxes, style.axis_width_px, std::nullopt},
                                  true});
  const AxisTicks& x_ticks = axes.x_ticks;
  const AxisTicks& y_ticks = axes.y_ticks;
  for (std::size_t k = 0; k < x_ticks.values.size(); ++k) {
    const double px = viewport.to_pixel({x_ticks.values[k], 0.0}).x;
    list.overlay.push_back(segment({px, plot.bottom}, {px, plot.bottom + style.tick_length_px},
                                   palette::kAxes, style.axis_width_px));
    add_tick_text(list, x_ticks.texts[k], {px, plot.bottom + style.tick_length_px + 0.5 * gap},
                  HAlign::centre, VAlign::top, style.tick_px, text);
  }
  for (std::size_t k = 0; k < y_ticks.values.size(); ++k) {
    const double py = viewport.to_pixel({0.0, y_ticks.values[k]}).y;
    list.overlay.push_back(segment({plot.left - style.tick_length_px, py}, {plot.left, py},
                                   palette::kAxes, style.axis_width_px));
    add_tick_text(list, y_ticks.texts[k], {plot.left - style.tick_length_px - 0.75 * gap, py},
                  HAlign::right, VAlign::middle, style.tick_px, text);
  }
  for (double x : x_ticks.minor) {
    const double px = viewport.to_pixel({x, 0.0}).x;
    list.overlay.push_back(segment({px, plot.bottom},
                                   {px, plot.bottom + 0.55 * style.tick_length_px}, palette::kAxes,
                                   style.axis_width_px));
  }
  for (double y : y_ticks.minor) {
    const double py = viewport.to_pixel({0.0, y}).y;
    list.overlay.push_back(segment({plot.left - 0.55 * style.tick_length_px, py}, {plot.left, py},
                                   palette::kAxes, style.axis_width_px));
  }
}

/// The axis labels and the title (a long title shrinks to the figure's width, never below 10 px,
/// rather than being cut).
void add_axis_labels_and_title(DrawList& list, const FrameSpec& spec, const FigureStyle& style,
                               const PixelRect& plot, const TextMeasure& text) {
  list.labels.push_back({spec.x_label,
                         {0.5 * (plot.left + plot.right), list.height - style.margin_px},
                         style.label_px,
                         palette::kText,
                         HAlign::centre,
                         VAlign::bottom,
                         false});
  list.labels.push_back({spec.y_label,
                         {style.margin_px, 0.5 * (plot.top + plot.bottom)},
                         style.label_px,
                         palette::kText,
                         HAlign::left,
                         VAlign::middle,
                         true});
  if (spec.title.empty()) return;
  const double width = list.width;
  const double room = width - 2 * style.margin_px;
  const double natural = text.width_px(spec.title, style.title_px);
  const double title_px =
      natural > room ? std::max(10.0, style.title_px * room / natural) : style.title_px;
  list.labels.push_back({spec.title,
                         {0.5 * width, style.margin_px},
                         title_px,
                         palette::kText,
                         HAlign::centre,
                         VAlign::top,
                         false});
}

/// The legend column as it is filled top to bottom: its left edge, the next row's top, and what
/// it draws (added to the overlay over the legend box once the box's height is known).
struct LegendColumn {
  double x = 0.0;
  double y = 0.0;
  std::vector<Shape> shapes;
  std::vector<Label> labels;
};

Label legend_text(const std::string& text, Point at, VAlign v_align, const FigureStyle& style) {
  return {text, at, style.legend_px, palette::kText, HAlign::left, v_align, false};
}

/// The continuous value colour bar: title, viridis bands (dark end at the bottom, like a y axis),
/// outline and ticks. Its tick texts go straight to list.labels.
void add_value_bar(DrawList& list, LegendColumn& column, const ValueColourBar& value_bar,
                   const FrameLayout& layout, const FigureStyle& style, const TextMeasure& text) {
  const double ui = style.ui;
  const double bar_w = layout.bar_w;
  const double bx = column.x + layout.legend_pad;
  double& y = column.y;
  column.labels.push_back(legend_text(value_bar.title, {bx, y}, VAlign::top, style));
  y += style.legend_px * 1.6;
  const double bar_h = layout.value_bar_h;
  constexpr int bands = 128;
  for (int b = 0; b < bands; ++b) {
    // Bands overlap a little so no seam shows.
    const double y1 = y + bar_h - bar_h * b / bands;
    const double y0 = std::max(y, y + bar_h - bar_h * (b + 1) / bands - 0.5);
    column.shapes.push_back(Polygon{{{bx, y0}, {bx + bar_w, y0}, {bx + bar_w, y1}, {bx, y1}},
                                    viridis((b + 0.5) / bands),
                                    std::nullopt});
  }
  column.shapes.push_back(
      Polyline{{{bx, y}, {bx + bar_w, y}, {bx + bar_w, y + bar_h}, {bx, y + bar_h}},
               Stroke{palette::kAxes, style.grid_width_px, std::nullopt},
               true});
  const BarAxis axis = bar_axis(value_bar.scale);
  const auto bar_y = [&](double v) {
    return y + bar_h * (1.0 - (v - axis.lo) / (axis.hi - axis.lo));
  };
  const AxisTicks& ticks = layout.value_ticks;
  for (std::size_t k = 0; k < ticks.values.size(); ++k) {
    const double py = bar_y(ticks.values[k]);
    column.shapes.push_back(
        segment({bx + bar_w - 5 * ui, py}, {bx + bar_w, py}, palette::kAxes, style.grid_width_px));
    add_tick_text(list, ticks.texts[k], {bx + bar_w + layout.gap, py}, HAlign::left, VAlign::middle,
                  style.legend_px, text);
  }
  for (double v : ticks.minor) {
    const double py = bar_y(v);
    column.shapes.push_back(
        segment({bx + bar_w - 3 * ui, py}, {bx + bar_w, py}, palette::kAxes, style.grid_width_px));
  }
  y += bar_h + 0.8 * layout.row_h;
}

/// The robot-id colour bar: title, one band per id (at most 128; id 0 at the bottom, like a y
/// axis), outline and a few labelled ids, the last id always among them.
void add_colour_bar(LegendColumn& column, const ColourBar& colour_bar, const PixelRect& plot,
                    const FrameLayout& layout, const FigureStyle& style) {
  const double ui = style.ui;
  const double lx = column.x;
  const double legend_pad = layout.legend_pad;
  const double bar_w = layout.bar_w;
  double& y = column.y;
  const int count = std::max(1, colour_bar.count);
  column.labels.push_back(legend_text(colour_bar.title, {lx + legend_pad, y}, VAlign::top, style));
  y += style.legend_px * 1.6;
  const double bar_h = std::clamp(plot.height() * 0.35, 80.0 * ui, 260.0 * ui);
  const int bands = std::min(count, 128);
  for (int b = 0; b < bands; ++b) {
    const double y1 = y + bar_h - bar_h * b / bands;
    const double y0 = y + bar_h - bar_h * (b + 1) / bands;
    const int id = static_cast<int>((static_cast<long>(b) * count + count / (2 * bands)) / bands);
    column.shapes.push_back(Polygon{{{lx + legend_pad, y0},
                                     {lx + legend_pad + bar_w, y0},
                                     {lx + legend_pad + bar_w, y1},
                                     {lx + legend_pad, y1}},
                                    robot_colour(std::min(id, count - 1), count),
                                    std::nullopt});
  }
  column.shapes.push_back(Polyline{{{lx + legend_pad, y},
                                    {lx + legend_pad + bar_w, y},
                                    {lx + legend_pad + bar_w, y + bar_h},
                                    {lx + legend_pad, y + bar_h}},
                                   Stroke{palette::kAxes, style.grid_width_px, std::nullopt},
                                   true});
  const double step = nice_step(std::max(1.0, (count - 1) / 4.0));
  std::vector<double> ids = ticks_in(0, count - 1, step);
  if (ids.empty() || ids.back() < count - 1 - 0.35 * step)
    ids.push_back(count - 1);
  else
    ids.back() = count - 1;
  for (double id : ids) {
    const double py = y + bar_h - bar_h * (id + 0.5) / count;
    column.labels.push_back(legend_text(std::to_string(static_cast<long>(id)),
                                        {lx + legend_pad + bar_w + layout.gap, py}, VAlign::middle,
                                        style));
    column.shapes.push_back(segment({lx + legend_pad + bar_w - 4 * ui, py},
                                    {lx + legend_pad + bar_w, py}, palette::kAxes,
                                    style.grid_width_px));
  }
  y += bar_h + 0.8 * layout.row_h;
}

/// One row per legend item: the builder's swatch, then its text.
void add_legend_rows(LegendColumn& column, const std::vector<LegendItem>& items,
                     const FrameLayout& layout, const FigureStyle& style) {
  const double lx = column.x;
  for (const LegendItem& item : items) {
    const PixelRect box{lx + layout.legend_pad, column.y, lx + layout.legend_pad + layout.swatch_w,
                        column.y + layout.row_h};
    DrawList swatch_list;
    item.draw_swatch(swatch_list, box, style);
    column.shapes.insert(column.shapes.end(), swatch_list.overlay.begin(),
                         swatch_list.overlay.end());
    column.labels.push_back(legend_text(
        item.text, {box.right + layout.gap, column.y + 0.5 * layout.row_h}, VAlign::middle, style));
    column.y += layout.row_h;
  }
}

/// The legend box right of the plot: value bar first, then the colour bar, then one row per
/// item, on a background box as tall as they need.
double add_legend(DrawList& list, const FrameSpec& spec, const FrameLayout& layout,
                  const PixelRect& plot, const FigureStyle& style, const TextMeasure& text) {
  LegendColumn column;
  column.x = layout.right + 2.0 * layout.gap;
  column.y = plot.top + layout.legend_pad;
  if (spec.value_bar) add_value_bar(list, column, *spec.value_bar, layout, style, text);
  if (spec.colour_bar) add_colour_bar(column, *spec.colour_bar, plot, layout, style);
  add_legend_rows(column, spec.legend, layout, style);
  const double lx = column.x;
  const double legend_w = layout.legend_w;
  const double y = column.y + layout.legend_pad;
  list.overlay.push_back(
      Polygon{{{lx, plot.top}, {lx + legend_w, plot.top}, {lx + legend_w, y}, {lx, y}},
              palette::kBackground,
              Stroke{palette::kLegendEdge, style.grid_width_px, std::nullopt}});
  list.overlay.insert(list.overlay.end(), column.shapes.begin(), column.shapes.end());
  list.labels.insert(list.labels.end(), column.labels.begin(), column.labels.end());
  return y;
}

}  // namespace

FigureStyle FigureStyle::for_size(int width, int height) {
  FigureStyle s;
  s.ui = std::clamp(std::min(width / 1200.0, height / 900.0), 0.4, 6.0);
  // Text stays readable in small images: never below ~10 px.
  const auto text = [&](double base) { return std::max(10.0, base * s.ui); };
  s.title_px = text(22.0);
  s.label_px = text(18.0);
  s.tick_px = text(15.0);
  s.legend_px = text(15.0);
  s.axis_width_px = std::max(1.0, 1.3 * s.ui);
  s.grid_width_px = std::max(0.8, 1.0 * s.ui);
  s.tick_length_px = 6.0 * s.ui;
  s.margin_px = 16.0 * s.ui;
  return s;
}

Viewport add_frame(DrawList& list, const FrameSpec& spec, const FigureStyle& style,
                   const TextMeasure& text, double* legend_bottom_px) {
  const FrameLayout layout = lay_out_frame(list, spec, style, text);
  const PlotAxes axes = fit_axes(spec, style, text, layout);
  list.viewport = axes.viewport;
  if (spec.grid) add_grid(list, style, axes);
  add_axes(list, style, axes, layout.gap, text);
  add_axis_labels_and_title(list, spec, style, axes.viewport.pixels(), text);
  double bottom = axes.viewport.pixels().top;
  if (layout.has_legend)
    bottom = add_legend(list, spec, layout, axes.viewport.pixels(), style, text);
  if (legend_bottom_px != nullptr) *legend_bottom_px = bottom;
  return axes.viewport;
}

Box shown_data_box(const FrameSpec& spec) {
  Box data = spec.data;
  if (data.empty())
    data = Box{-0.5 * spec.min_extent, -0.5 * spec.min_extent, 0.5 * spec.min_extent,
               0.5 * spec.min_extent};
  const auto widen = [&](double& lo, double& hi) {
    if (hi - lo >= spec.min_extent * 1e-9 && hi - lo > 0) return;
    const double centre = 0.5 * (lo + hi);
    lo = centre - 0.5 * spec.min_extent;
    hi = centre + 0.5 * spec.min_extent;
  };
  widen(data.x_min, data.x_max);
  widen(data.y_min, data.y_max);
  return data;
}

std::pair<int, int> cropped_size(const FrameSpec& spec, const FigureStyle& style,
                                 const TextMeasure& text, int width, int height) {
  if (!spec.equal_aspect) return {width, height};
  DrawList probe;
  probe.width = width;
  probe.height = height;
  double legend_bottom = 0.0;
  const Viewport viewport = add_frame(probe, spec, style, text, &legend_bottom);
  const Box data = shown_data_box(spec);
  const double scale = viewport.scale_x();
  const PixelRect& plot = viewport.pixels();
  const double slack_w = plot.width() - (data.width() * scale + 2 * spec.padding_px);
  const double slack_h = plot.height() - (data.height() * scale + 2 * spec.padding_px);
  int w = width, h = height;
  if (slack_h > 2.0) {
    // Never shorter than the legend column (plus the frame's bottom border) needs.
    const double legend_floor = legend_bottom + (height - plot.bottom);
    h = static_cast<int>(std::ceil(std::max({height - slack_h, legend_floor, 150.0})));
  } else if (slack_w > 2.0) {
    w = static_cast<int>(std::ceil(std::max(width - slack_w, 200.0)));
  }
  return {std::min(w, width), std::min(h, height)};
}

namespace swatch {

void line(DrawList& list, const PixelRect& box, Stroke stroke) {
  const double y = 0.5 * (box.top + box.bottom);
  list.overlay.push_back(Polyline{{{box.left + 2, y}, {box.right - 2, y}}, stroke, false});
}

void patch(DrawList& list, const PixelRect& box, Colour fill, std::optional<Stroke> outline) {
  const double inset_y = 0.22 * box.height();
  list.overlay.push_back(Polygon{{{box.left + 4, box.top + inset_y},
                                  {box.right - 4, box.top + inset_y},
                                  {box.right - 4, box.bottom - inset_y},
                                  {box.left + 4, box.bottom - inset_y}},
                                 fill,
                                 outline});
}

void line_with_marker(DrawList& list, const PixelRect& box, Stroke stroke, double radius_px) {
  line(list, box, stroke);
  list.overlay.push_back(Circle{{0.5 * (box.left + box.right), 0.5 * (box.top + box.bottom)},
                                radius_px,
                                true,
                                stroke.colour,
                                Stroke{palette::kBackground, 0.8 * stroke.width_px, std::nullopt}});
}

}  // namespace swatch

double ValueScale::fraction(double value) const {
  if (log10) {
    if (!(value > 0)) return 0.0;
    return std::clamp((std::log10(value) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)), 0.0,
                      1.0);
  }
  return std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
}

Colour ValueScale::colour(double value) const {
  return viridis(fraction(value));
}

}  // namespace swarmbox::render
