#include "render/time_series.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "render/figure.hpp"
#include "render/phase_plot.hpp"
#include "render/robot_series.hpp"
#include "render/simplify.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox::render {

namespace {

constexpr double kSimplifyPx = 0.25;  ///< output px, see simplify.hpp

std::string with_unit(double value, const char* unit) {
  return significant_number(value, 3) + " " + unit;
}

Stroke convergence_stroke(double ui) {
  return Stroke{palette::kConvergence, 1.6 * ui, Dash{7.0 * ui, 4.0 * ui}};
}

Colour band_edge() {
  return mix(palette::kToleranceBand, Colour{0, 90, 0}, 0.45);
}

/// A vertical line across the whole plot at time t (world), in the data layer.
void add_time_marker(DrawList& list, double t, const Stroke& stroke) {
  const Box& w = list.viewport.world();
  list.data.push_back(Polyline{{{t, w.y_min}, {t, w.y_max}}, stroke, false});
}

LegendItem convergence_legend(double t) {
  return {"converged at t = " + with_unit(t, "s"),
          [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
            const double x = 0.5 * (b.left + b.right);
            l.overlay.push_back(
                Polyline{{{x, b.top + 2}, {x, b.bottom - 2}},
                         Stroke{palette::kConvergence, 1.6 * st.ui, Dash{4.0 * st.ui, 2.5 * st.ui}},
                         false});
          }};
}

/// Appends `points` (world) as a polyline, simplified to kSimplifyPx on screen.
void add_simplified(DrawList& list, const std::vector<Point>& points, const Stroke& stroke) {
  if (points.size() < 2) return;
  std::vector<Point> px;
  px.reserve(points.size());
  for (Point p : points) px.push_back(list.viewport.to_pixel(p));
  Polyline line{{}, stroke, false};
  for (std::size_t index : simplify_polyline(px, kSimplifyPx)) line.points.push_back(points[index]);
  list.data.push_back(std::move(line));
}

void check_time_axis(const Recording& recording) {
  check_recording(recording);
  for (std::size_t k = 1; k < recording.time.size(); ++k)
    if (!(recording.time[k] >= recording.time[k - 1]))
      throw InputError("render: sample times must not decrease (sample " + std::to_string(k) +
                       ": t = " + std::to_string(recording.time[k]) + " after " +
                       std::to_string(recording.time[k - 1]) + ")");
}

/// A large group's headings at each sample as the spread about their circular mean: the mean
/// (unwrapped along time, so it never jumps by 2 pi) plus the 5, 25, 50, 75 and 95 % points of
/// wrap(theta_i - mean). Samples with no finite heading are left out.
struct HeadingBands {
  std::vector<double> t;
  std::array<std::vector<double>, 5> q;  ///< 5, 25, 50, 75, 95 %
};

HeadingBands heading_bands(const Recording& recording, const RenderOptions& options) {
  HeadingBands bands;
  std::vector<double> headings, deviation;
  double previous = 0.0;
  const int samples = recording.sample_count();
  for (int k = 0; k < samples; ++k) {
    headings.clear();
    double sx = 0.0, sy = 0.0;
    for (int i = 0; i < recording.robot_count; ++i) {
      const double theta = recording.at(k, i).theta;
      if (!std::isfinite(theta)) continue;
      headings.push_back(theta);
      sx += std::cos(theta);
      sy += std::sin(theta);
    }
    if (headings.empty()) continue;
    const double mean = std::atan2(sy, sx);
    // The first centre in (-pi, pi]; later ones continue from the previous (unwrapped).
    const double centre = bands.t.empty() ? mean : previous + wrap_angle(mean - previous);
    previous = centre;
    deviation.clear();
    for (double theta : headings) deviation.push_back(wrap_angle(theta - centre));
    std::sort(deviation.begin(), deviation.end());
    bands.t.push_back(recording.time[static_cast<std::size_t>(k)]);
    const double fractions[5] = {0.05, 0.25, 0.5, 0.75, 0.95};
    for (int b = 0; b < 5; ++b) {
      // Linear interpolation between order statistics.
      const double at = fractions[b] * static_cast<double>(deviation.size() - 1);
      const auto lo = static_cast<std::size_t>(std::floor(at));
      const std::size_t hi = std::min(lo + 1, deviation.size() - 1);
      const double value = deviation[lo] + (deviation[hi] - deviation[lo]) * (at - lo);
      bands.q[static_cast<std::size_t>(b)].push_back(centre + value);
    }
    if (options.progress && k % 64 == 0) options.progress(0.6 * k / samples);
  }
  return bands;
}

const Colour kBandColour{0, 114, 178};

Colour outer_band() {
  return mix(kBandColour, palette::kBackground, 0.82);
}
Colour inner_band() {
  return mix(kBandColour, palette::kBackground, 0.6);
}

/// The bands (as one quad per sample interval, so no polygon gets large) and the median, each
/// shifted by the multiples of 2 pi that bring a part into [-pi, pi].
void add_heading_bands(DrawList& list, const HeadingBands& bands, double line_px) {
  if (bands.t.empty()) return;
  double extreme = 0.0;
  for (const auto& q : bands.q)
    for (double v : q) extreme = std::max(extreme, std::abs(v));
  const int turns =
      static_cast<int>(std::ceil((extreme + std::numbers::pi) / (2 * std::numbers::pi)));
  const auto band = [&](std::size_t lo, std::size_t hi, Colour colour) {
    const auto& a = bands.q[lo];
    const auto& b = bands.q[hi];
    for (int j = -turns; j <= turns; ++j) {
      const double shift = 2 * std::numbers::pi * j;
      for (std::size_t k = 0; k + 1 < bands.t.size(); ++k) {
        const double y_min = std::min(a[k], a[k + 1]) + shift;
        const double y_max = std::max(b[k], b[k + 1]) + shift;
        if (y_max < -std::numbers::pi || y_min > std::numbers::pi) continue;
        // A sliver of overlap with the next quad, so no seam shows.
        const double t1 = bands.t[k + 1] + 1e-6 * (bands.t.back() - bands.t.front());
        list.data.push_back(Polygon{{{bands.t[k], a[k] + shift},
                                     {t1, a[k + 1] + shift},
                                     {t1, b[k + 1] + shift},
                                     {bands.t[k], b[k] + shift}},
                                    colour,
                                    std::nullopt});
      }
      if (bands.t.size() == 1)
        list.data.push_back(Polyline{{{bands.t[0], a[0] + shift}, {bands.t[0], b[0] + shift}},
                                     Stroke{colour, 2 * line_px, std::nullopt},
                                     false});
    }
  };
  band(0, 4, outer_band());
  band(1, 3, inner_band());
  for (int j = -turns; j <= turns; ++j) {
    const double shift = 2 * std::numbers::pi * j;
    std::vector<Point> median;
    for (std::size_t k = 0; k < bands.t.size(); ++k)
      median.push_back({bands.t[k], bands.q[2][k] + shift});
    bool inside = false;
    for (const Point& p : median) inside = inside || std::abs(p.y) <= std::numbers::pi;
    if (inside) add_simplified(list, median, Stroke{kBandColour, line_px, std::nullopt});
  }
}

}  // namespace

double wrap_angle(double theta) {
  double wrapped = std::remainder(theta, 2 * std::numbers::pi);  // [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += 2 * std::numbers::pi;
  return wrapped;
}

DrawList build_formation_error_plot(const Recording& recording, const RenderScene& scene,
                                    const RenderOptions& options, const TextMeasure& text) {
  check_render_options(options);
  check_time_axis(recording);
  if (recording.formation_error.size() != recording.time.size())
    throw InputError("render: formation_error has " +
                     std::to_string(recording.formation_error.size()) + " values for " +
                     std::to_string(recording.time.size()) + " samples");
  const FigureStyle style = FigureStyle::for_size(options.width, options.height);

  // Log scale: zeros (a perfect formation) are drawn at a floor below the smallest value.
  double smallest = std::numeric_limits<double>::infinity();
  for (double e : recording.formation_error)
    if (e > 0 && std::isfinite(e)) smallest = std::min(smallest, e);
  if (!std::isfinite(smallest)) smallest = scene.tolerance.value_or(1.0) * 1e-3;
  const double floor_value = smallest * 0.5;
  std::vector<Point> series;
  series.reserve(recording.time.size());
  Box data;
  for (std::size_t k = 0; k < recording.time.size(); ++k) {
    const double e = recording.formation_error[k];
    if (!std::isfinite(e)) continue;
    const Point p{recording.time[k], std::log10(std::max(e, floor_value))};
    series.push_back(p);
    data.include(p);
  }
  if (scene.tolerance && *scene.tolerance > 0)
    data.include({recording.time.front(), std::log10(*scene.tolerance)});

  DrawList list;
  list.width = options.width;
  list.height = options.height;
  FrameSpec frame;
  frame.title = scene.title;
  frame.x_label = "t [s]";
  frame.y_label = "formation error [m]";
  frame.data = data;
  frame.y_format = TickFormat::power_of_ten;
  const Colour series_colour{0, 114, 178};
  const double line_px = 1.9 * style.ui;
  frame.legend.push_back(
      {"formation error",
       [series_colour, line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
         swatch::line(l, b, Stroke{series_colour, line_px, std::nullopt});
       }});
  if (scene.tolerance && *scene.tolerance > 0)
    frame.legend.push_back({"within tolerance (" + with_unit(*scene.tolerance, "m") + ")",
                            [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
                              swatch::patch(l, b, palette::kToleranceBand,
                                            Stroke{band_edge(), st.grid_width_px, std::nullopt});
                            }});
  if (scene.convergence_time) frame.legend.push_back(convergence_legend(*scene.convergence_time));
  const Viewport viewport = add_frame(list, frame, style, text);

  if (scene.tolerance && *scene.tolerance > 0) {
    const Box& w = viewport.world();
    const double level = std::log10(*scene.tolerance);
    // Under the grid, so the grid still reads through the band.
    list.data.insert(
        list.data.begin(),
        Polygon{{{w.x_min, w.y_min}, {w.x_max, w.y_min}, {w.x_max, level}, {w.x_min, level}},
                palette::kToleranceBand,
                std::nullopt});
    list.data.push_back(Polyline{{{w.x_min, level}, {w.x_max, level}},
                                 Stroke{band_edge(), 1.2 * style.ui, std::nullopt},
                                 false});
  }
  if (scene.convergence_time)
    add_time_marker(list, *scene.convergence_time, convergence_stroke(style.ui));
  add_simplified(list, series, Stroke{series_colour, line_px, std::nullopt});
  return list;
}

DrawList build_headings_plot(const Recording& recording, const RenderScene& scene,
                             const RenderOptions& options, const TextMeasure& text) {
  check_render_options(options);
  check_time_axis(recording);
  const int n = recording.robot_count;
  const bool bands = n > options.density_threshold;
  const FigureStyle style = FigureStyle::for_size(options.width, options.height);
  const double line_px = bands ? 1.9 * style.ui : path_width_px(n) * style.ui;

  DrawList list;
  list.width = options.width;
  list.height = options.height;
  FrameSpec frame;
  frame.title = scene.title;
  frame.x_label = "t [s]";
  frame.y_label = "heading \xCE\xB8 [rad]";
  frame.data.include({recording.time.front(), -std::numbers::pi});
  frame.data.include({recording.time.back(), std::numbers::pi});
  frame.y_format = TickFormat::pi_multiples;
  if (bands) {
    frame.legend.push_back({"median (about the mean heading)",
                            [line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
                              swatch::line(l, b, Stroke{kBandColour, line_px, std::nullopt});
                            }});
    frame.legend.push_back(
        {"middle 50 % of robots", [](DrawList& l, const PixelRect& b, const FigureStyle&) {
           swatch::patch(l, b, inner_band(), std::nullopt);
         }});
    frame.legend.push_back(
        {"middle 90 % of robots", [](DrawList& l, const PixelRect& b, const FigureStyle&) {
           swatch::patch(l, b, outer_band(), std::nullopt);
         }});
  } else if (n <= kMaxDiscreteRobotColours) {
    for (int i = 0; i < n; ++i) {
      const Colour colour = robot_colour(i, n);
      frame.legend.push_back(
          {"robot " + std::to_string(i),
           [colour, line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
             swatch::line(l, b, Stroke{colour, 1.4 * line_px, std::nullopt});
           }});
    }
  } else {
    frame.colour_bar = ColourBar{n, "robot id"};
  }
  const Stroke reference_stroke{palette::kNeutral, 1.4 * style.ui,
                                Dash{2.5 * style.ui, 3.0 * style.ui}};
  if (scene.heading_reference)
    frame.legend.push_back(
        {"reference heading (" + with_unit(wrap_angle(*scene.heading_reference), "rad") + ")",
         [reference_stroke](DrawList& l, const PixelRect& b, const FigureStyle&) {
           swatch::line(l, b, reference_stroke);
         }});
  if (scene.convergence_time) frame.legend.push_back(convergence_legend(*scene.convergence_time));
  const Viewport viewport = add_frame(list, frame, style, text);

  if (bands) add_heading_bands(list, heading_bands(recording, options), line_px);
  // Each robot's wrapped heading; the line breaks where it wraps around +-pi.
  std::vector<Point> piece;
  if (!bands)
    for_each_robot_series(recording, [&](int robot, std::span<const RobotSample> samples) {
      const Stroke stroke{robot_colour(robot, n), line_px, std::nullopt};
      piece.clear();
      double previous = 0.0;
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const double theta = samples[k].theta;
        if (!std::isfinite(theta)) continue;
        const double wrapped = wrap_angle(theta);
        if (!piece.empty() && std::abs(wrapped - previous) > std::numbers::pi) {
          add_simplified(list, piece, stroke);
          piece.clear();
        }
        piece.push_back({recording.time[k], wrapped});
        previous = wrapped;
      }
      add_simplified(list, piece, stroke);
    });
  // Reference and convergence time over the robots' lines: thin dashes hide little.
  if (scene.heading_reference) {
    const Box& w = viewport.world();
    const double ref = wrap_angle(*scene.heading_reference);
    list.data.push_back(Polyline{{{w.x_min, ref}, {w.x_max, ref}}, reference_stroke, false});
  }
  if (scene.convergence_time)
    add_time_marker(list, *scene.convergence_time, convergence_stroke(style.ui));
  return list;
}

}  // namespace swarmbox::render
