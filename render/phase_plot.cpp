#include "render/phase_plot.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <tuple>

#include "render/figure.hpp"
#include "render/robot_series.hpp"
#include "render/simplify.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox::render {

namespace {

// Path points within this distance (output px) of the simplified line are dropped: invisible,
// and it keeps the draw list of 10,000 robots x thousands of samples small.
constexpr double kSimplifyPx = 0.25;
// Footprints are drawn to scale but never smaller than this radius, px, so they stay visible
// (half of it for swarms, where they would otherwise cover the paths).
constexpr double kMinFootprintPx = 4.0;

double marker_radius_px(int robot_count) {
  return robot_count <= 20 ? 5.5 : robot_count <= 200 ? 3.5 : 2.0;
}

Point rotate(Point body, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * body.x - s * body.y, s * body.x + c * body.y};
}

}  // namespace

namespace {

double body_extent(double radius, const std::vector<Point>& footprint) {
  if (footprint.empty()) return radius;
  double extent = 0.0;
  for (Point v : footprint) extent = std::max(extent, std::hypot(v.x, v.y));
  return extent;
}

/// The smallest robot's extent (mixed robots), m.
double smallest_extent(const RenderScene& scene) {
  if (scene.bodies.empty()) return body_extent(scene.robot_radius, scene.footprint);
  double extent = std::numeric_limits<double>::infinity();
  for (const RenderScene::Body& b : scene.bodies)
    extent = std::min(extent, body_extent(b.radius, b.footprint));
  return extent;
}

}  // namespace

double footprint_extent(const RenderScene& scene) {
  if (scene.bodies.empty()) return body_extent(scene.robot_radius, scene.footprint);
  double extent = 0.0;
  for (const RenderScene::Body& b : scene.bodies)
    extent = std::max(extent, body_extent(b.radius, b.footprint));
  return extent;
}

namespace {

Box data_bounds(const Recording& recording, const RenderScene& scene,
                const RenderOptions& options) {
  Box box;
  for (const RobotSample& s : recording.samples)
    if (std::isfinite(s.x) && std::isfinite(s.y)) box.include({s.x, s.y});
  const int last = recording.sample_count() - 1;
  const double extent = footprint_extent(scene);
  for (int i = 0; i < recording.robot_count; ++i) {
    const RobotSample& s = recording.at(last, i);
    if (std::isfinite(s.x) && std::isfinite(s.y)) box.include({s.x, s.y}, 1.8 * extent);
  }
  if (options.fit_robots_only && !box.empty()) return box;
  for (const RenderObstacle& o : scene.obstacles) {
    if (o.kind == RenderObstacle::Kind::circle) box.include(o.center, o.radius);
    for (Point v : o.vertices) box.include(v);
  }
  return box;
}

/// One robot's path split into runs of equal mode; neighbouring runs share their end point.
struct ModeRun {
  Mode mode;
  std::vector<Point> points;
};

std::vector<ModeRun> mode_runs(std::span<const RobotSample> samples, double tolerance) {
  std::vector<ModeRun> runs;
  for (const RobotSample& s : samples) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) continue;
    const Point p{s.x, s.y};
    if (runs.empty()) {
      runs.push_back({s.mode, {p}});
    } else if (runs.back().mode != s.mode) {
      runs.back().points.push_back(p);  // the previous run ends where this one starts
      runs.push_back({s.mode, {p}});
    } else {
      runs.back().points.push_back(p);
    }
  }
  // A mode switch at the last step leaves a one-point run; it has nothing to draw.
  if (!runs.empty() && runs.back().points.size() < 2) runs.pop_back();
  for (ModeRun& run : runs) {
    std::vector<Point> simplified;
    for (std::size_t index : simplify_polyline(run.points, tolerance))
      simplified.push_back(run.points[index]);
    run.points = std::move(simplified);
  }
  return runs;
}

Stroke avoid_stroke(Colour colour, double width) {
  return Stroke{colour, width,
                Dash{5.0 * std::max(1.0, width / 1.8), 3.5 * std::max(1.0, width / 1.8)}};
}

Stroke halo_stroke(Colour colour, double width) {
  return Stroke{mix(colour, palette::kBackground, 0.68), 3.6 * width, std::nullopt};
}

}  // namespace

void add_footprint(std::vector<Shape>& out, const RenderScene& scene, Point at, double theta,
                   double scale, double min_radius_px, Colour colour, double line_px, int robot) {
  const bool own = robot >= 0 && static_cast<std::size_t>(robot) < scene.bodies.size();
  const double radius =
      own ? scene.bodies[static_cast<std::size_t>(robot)].radius : scene.robot_radius;
  const std::vector<Point>& footprint =
      own ? scene.bodies[static_cast<std::size_t>(robot)].footprint : scene.footprint;
  const double extent = body_extent(radius, footprint);
  const double grow =
      std::max(1.0, min_radius_px / std::max(smallest_extent(scene) * scale, 1e-12));
  const Colour fill = mix(colour, palette::kBackground, 0.55);
  const Stroke outline{colour, line_px, std::nullopt};
  if (footprint.empty()) {
    out.push_back(Circle{at, radius * grow, false, fill, outline});
  } else {
    Polygon body{{}, fill, outline};
    for (Point v : footprint) {
      const Point r = rotate({v.x * grow, v.y * grow}, theta);
      body.vertices.push_back({at.x + r.x, at.y + r.y});
    }
    out.push_back(std::move(body));
  }
  // The heading tick, darker than the body so it reads against a path arriving from behind.
  const Point tip = rotate({1.7 * extent * grow, 0.0}, theta);
  out.push_back(Polyline{{at, {at.x + tip.x, at.y + tip.y}},
                         Stroke{mix(colour, Colour{0, 0, 0}, 0.45), 1.3 * line_px, std::nullopt},
                         false});
}

namespace {

/// Legend rows: one per robot (small groups; large ones get a colour bar instead), then the
/// marker and mode styles that appear in the figure.
std::vector<LegendItem> phase_plot_legend(int n, bool any_avoid, bool has_obstacles, double line_px,
                                          double marker_px) {
  std::vector<LegendItem> legend;
  const Colour neutral = palette::kNeutral;
  if (n <= kMaxDiscreteRobotColours) {
    for (int i = 0; i < n; ++i) {
      const Colour colour = robot_colour(i, n);
      legend.push_back({"robot " + std::to_string(i),
                        [colour, line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
                          swatch::line(l, b, Stroke{colour, 1.4 * line_px, std::nullopt});
                        }});
    }
  }
  legend.push_back(
      {"start", [neutral, marker_px, line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
         l.overlay.push_back(Circle{{0.5 * (b.left + b.right), 0.5 * (b.top + b.bottom)},
                                    std::max(marker_px, 4.5),
                                    true,
                                    std::nullopt,
                                    Stroke{neutral, std::max(line_px, 1.4), std::nullopt}});
       }});
  legend.push_back(
      {"final pose", [neutral, line_px](DrawList& l, const PixelRect& b, const FigureStyle& st) {
         const Point c{b.left + 0.38 * b.width(), 0.5 * (b.top + b.bottom)};
         const double r = 0.3 * b.height();
         l.overlay.push_back(Circle{c, r, true, mix(neutral, palette::kBackground, 0.55),
                                    Stroke{neutral, std::max(line_px, 1.2 * st.ui), std::nullopt}});
         l.overlay.push_back(Polyline{{c, {c.x + 1.6 * r, c.y}},
                                      Stroke{neutral, std::max(line_px, 1.2 * st.ui), std::nullopt},
                                      false});
       }});
  if (any_avoid) {
    legend.push_back(
        {"formation mode", [neutral, line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
           swatch::line(l, b, Stroke{neutral, std::max(line_px, 1.4), std::nullopt});
         }});
    legend.push_back(
        {"avoidance mode", [neutral, line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
           const double w = std::max(line_px, 1.4);
           swatch::line(l, b, halo_stroke(neutral, w));
           swatch::line(l, b, avoid_stroke(neutral, w));
         }});
  }
  if (has_obstacles) {
    legend.push_back({"obstacle", [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
                        swatch::patch(
                            l, b, palette::kObstacleFill,
                            Stroke{palette::kObstacleEdge, st.grid_width_px, std::nullopt});
                      }});
  }

  return legend;
}

}  // namespace

double path_width_px(int robot_count) {
  return robot_count <= 20 ? 1.9 : robot_count <= 200 ? 1.2 : 0.7;
}

void check_render_options(const RenderOptions& options) {
  std::vector<std::string> problems;
  if (options.width < 200 || options.width > 16384)
    problems.push_back("render: width must be 200 to 16384 px, got " +
                       std::to_string(options.width));
  if (options.height < 150 || options.height > 16384)
    problems.push_back("render: height must be 150 to 16384 px, got " +
                       std::to_string(options.height));
  if (options.supersample < 1 || options.supersample > 4)
    problems.push_back("render: supersample must be 1 to 4, got " +
                       std::to_string(options.supersample));
  if (!problems.empty()) throw InputError(problems);
}

void check_recording(const Recording& recording) {
  if (recording.robot_count <= 0)
    throw InputError("render: the recording has no robots (robot_count = " +
                     std::to_string(recording.robot_count) + ")");
  if (recording.sample_count() == 0) throw InputError("render: the recording has no samples");
  const std::size_t expected =
      static_cast<std::size_t>(recording.sample_count()) * recording.robot_count;
  if (recording.samples.size() != expected)
    throw InputError("render: the recording has " + std::to_string(recording.samples.size()) +
                     " robot samples, expected " + std::to_string(recording.sample_count()) +
                     " times x " + std::to_string(recording.robot_count) + " robots");
}

namespace {

Colour final_edge_colour() {
  return mix(palette::kNeutral, palette::kBackground, 0.3);
}
Colour earlier_edge_colour() {
  return mix(palette::kNeutral, palette::kBackground, 0.45);
}
Colour hull_fill() {
  return mix(palette::kNeutral, palette::kBackground, 0.93);
}
Stroke hull_stroke(double ui) {
  return Stroke{mix(palette::kNeutral, palette::kBackground, 0.35), 1.2 * ui,
                Dash{6.0 * ui, 4.0 * ui}};
}

bool finite_position(const RobotSample& s) {
  return std::isfinite(s.x) && std::isfinite(s.y);
}

/// Convex hull (counter-clockwise, Andrew's monotone chain) of the robots' positions at `sample`.
std::vector<Point> hull_at(const Recording& recording, int sample) {
  std::vector<Point> points;
  for (int i = 0; i < recording.robot_count; ++i) {
    const RobotSample& s = recording.at(sample, i);
    if (finite_position(s)) points.push_back({s.x, s.y});
  }
  std::sort(points.begin(), points.end(),
            [](Point a, Point b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  if (points.size() < 3) return {};
  const auto turn = [](Point o, Point a, Point b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Point> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull.size() >= 3 ? hull : std::vector<Point>{};
}

std::string seconds_text(double t) {
  std::string text = significant_number(t, 3);
  return text + " s";
}

/// Legend rows of the overlays: the graph at the end and at earlier times, the final hull.
void add_overlay_legend(std::vector<LegendItem>& legend, const Recording& recording,
                        const RenderScene& scene, bool draw_graph) {
  const int last = recording.sample_count() - 1;
  std::string earlier;
  bool final_graph = false;
  if (draw_graph)
    for (const GraphSnapshot& snap : scene.graph) {
      if (snap.sample < 0 || snap.sample > last) continue;
      if (snap.sample == last) {
        final_graph = true;
      } else {
        if (!earlier.empty()) earlier += ", ";
        earlier += significant_number(recording.time[static_cast<std::size_t>(snap.sample)], 3);
      }
    }
  const std::string name = scene.graph_name.empty() ? "graph" : "graph (" + scene.graph_name + ")";
  if (final_graph)
    legend.push_back(
        {name + " at the end", [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
           swatch::line(l, b, Stroke{final_edge_colour(), 1.3 * st.ui, std::nullopt});
         }});
  if (!earlier.empty())
    legend.push_back(
        {"graph at t = " + earlier + " s",
         [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
           swatch::line(l, b,
                        Stroke{earlier_edge_colour(), 1.2 * st.ui, Dash{2.0 * st.ui, 2.5 * st.ui}});
         }});
  if (!hull_at(recording, last).empty())
    legend.push_back(
        {"final formation (hull)", [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
           swatch::patch(l, b, hull_fill(), hull_stroke(st.ui));
         }});
}

/// Time spent per area in square cells of `cell` m over `world`: every robot sample weighs half
/// the time to its neighbouring samples (robot-seconds per m^2).
struct DensityGrid {
  Box world;
  double cell = 1.0;
  int nx = 0, ny = 0;
  std::vector<double> value;  ///< nx * ny, row y first
  double max_value = 0.0;
  double min_positive = 0.0;
};

DensityGrid density_grid(const Recording& recording, const Box& world, double cell,
                         const std::function<void(double)>& progress) {
  DensityGrid grid;
  grid.world = world;
  grid.cell = cell;
  grid.nx = std::max(1, static_cast<int>(std::ceil(world.width() / cell)));
  grid.ny = std::max(1, static_cast<int>(std::ceil(world.height() / cell)));
  grid.value.assign(static_cast<std::size_t>(grid.nx) * grid.ny, 0.0);
  const int samples = recording.sample_count();
  const double area = cell * cell;
  for (int k = 0; k < samples; ++k) {
    const std::size_t ks = static_cast<std::size_t>(k);
    double weight = 1.0;
    if (samples > 1) {
      const double before = k > 0 ? recording.time[ks] - recording.time[ks - 1] : 0.0;
      const double after = k + 1 < samples ? recording.time[ks + 1] - recording.time[ks] : 0.0;
      weight = 0.5 * (before + after);
    }
    if (!(weight > 0)) continue;
    for (int i = 0; i < recording.robot_count; ++i) {
      const RobotSample& s = recording.at(k, i);
      if (!finite_position(s)) continue;
      const int ix = static_cast<int>(std::floor((s.x - world.x_min) / cell));
      const int iy = static_cast<int>(std::floor((s.y - world.y_min) / cell));
      if (ix < 0 || iy < 0 || ix >= grid.nx || iy >= grid.ny) continue;
      grid.value[static_cast<std::size_t>(iy) * grid.nx + ix] += weight / area;
    }
    if (progress && k % 64 == 0) progress(0.6 * k / samples);
  }
  grid.min_positive = std::numeric_limits<double>::infinity();
  for (double v : grid.value)
    if (v > 0) {
      grid.max_value = std::max(grid.max_value, v);
      grid.min_positive = std::min(grid.min_positive, v);
    }
  return grid;
}

ValueScale density_scale(const DensityGrid& grid) {
  if (!(grid.max_value > 0)) return {1.0, 10.0, true};
  // Four decades at most: a few cells visited once must not wash the rest out.
  const double lo = std::max(grid.min_positive, grid.max_value * 1e-4);
  const double hi = grid.max_value > lo * 1.0001 ? grid.max_value : lo * 10.0;
  return {lo, hi, true};
}

/// Robot ids next to the final bodies, each moved to a free corner (or stacked below) so that
/// robots that meet keep readable ids.
void add_id_labels(DrawList& list, const Recording& recording, double body_px,
                   const FigureStyle& style, const TextMeasure& text) {
  const int n = recording.robot_count;
  const int last = recording.sample_count() - 1;
  const Viewport& viewport = list.viewport;
  const PixelRect& plot = viewport.pixels();
  const double size = style.tick_px * 0.95;
  struct Placed {
    double left, top, right, bottom;
  };
  std::vector<Placed> placed;
  const auto overlaps = [&](const Placed& box) {
    for (const Placed& p : placed)
      if (box.left < p.right && p.left < box.right && box.top < p.bottom && p.top < box.bottom)
        return true;
    return false;
  };
  for (int i = 0; i < n; ++i) {
    const RobotSample& s = recording.at(last, i);
    if (!finite_position(s)) continue;
    const Point c = viewport.to_pixel({s.x, s.y});
    const std::string id = std::to_string(i);
    const double w = text.width_px(id, size), h = 0.8 * size;
    const double d = 1.05 * body_px + 2.0 * style.ui;
    std::vector<Point> corners{{c.x + d, c.y - d - h},
                               {c.x - d - w, c.y - d - h},
                               {c.x + d, c.y + d},
                               {c.x - d - w, c.y + d}};
    for (int k = 1; k <= 24; ++k) corners.push_back({c.x + d, c.y + d + k * 1.15 * size});
    for (const Point& at : corners) {
      const Placed box{at.x - 1, at.y - 1, at.x + w + 1, at.y + h + 1};
      if (overlaps(box)) continue;
      if (box.left < plot.left || box.right > plot.right || box.top < plot.top ||
          box.bottom > plot.bottom)
        continue;
      placed.push_back(box);
      list.labels.push_back({id,
                             {at.x, at.y + h},
                             size,
                             mix(robot_colour(i, n), Colour{0, 0, 0}, 0.3),
                             HAlign::left,
                             VAlign::baseline,
                             false});
      break;
    }
  }
}

void check_view(const Box& view) {
  if (!(std::isfinite(view.x_min) && std::isfinite(view.x_max) && std::isfinite(view.y_min) &&
        std::isfinite(view.y_max) && view.x_max > view.x_min && view.y_max > view.y_min))
    throw InputError("render: --view must be x0,y0,x1,y1 with x1 > x0 and y1 > y0, got " +
                     significant_number(view.x_min, 6) + "," + significant_number(view.y_min, 6) +
                     "," + significant_number(view.x_max, 6) + "," +
                     significant_number(view.y_max, 6));
}

}  // namespace

DrawList build_phase_plot(const Recording& recording, const RenderScene& scene,
                          const RenderOptions& options, const TextMeasure& text) {
  check_render_options(options);
  check_recording(recording);
  if (options.view) check_view(*options.view);
  const int n = recording.robot_count;
  const int last = recording.sample_count() - 1;
  const bool density = n > options.density_threshold;
  const FigureStyle style = FigureStyle::for_size(options.width, options.height);
  const double line_px = path_width_px(n) * style.ui;
  const double marker_px = marker_radius_px(n) * style.ui;
  bool any_avoid = false;
  for (const RobotSample& s : recording.samples) any_avoid = any_avoid || s.mode == Mode::avoid;
  const auto progress = [&](double f) {
    if (options.progress) options.progress(f);
  };
  progress(0.0);

  FrameSpec frame;
  frame.title = scene.title;
  frame.x_label = "x [m]";
  frame.y_label = "y [m]";
  frame.data = options.view ? *options.view : data_bounds(recording, scene, options);
  frame.equal_aspect = true;
  frame.padding_px = options.view ? 0.0 : std::max(18.0 * style.ui, marker_px + 6.0 * style.ui);
  frame.min_extent = std::max(1.0, 8 * footprint_extent(scene));

  if (density) {
    if (!scene.obstacles.empty())
      frame.legend.push_back(
          {"obstacle", [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
             swatch::patch(l, b, palette::kObstacleFill,
                           Stroke{palette::kObstacleEdge, st.grid_width_px, std::nullopt});
           }});
    // A stand-in scale of the same width for the layout; the real one needs the cells.
    frame.value_bar = ValueColourBar{{1e-3, 1e3, true}, "time spent [robot s/m\xC2\xB2]"};
  } else {
    frame.legend = phase_plot_legend(n, any_avoid, !scene.obstacles.empty(), line_px, marker_px);
    if (n > kMaxDiscreteRobotColours) frame.colour_bar = ColourBar{n, "robot id"};
  }
  add_overlay_legend(frame.legend, recording, scene, !density);

  DrawList list;
  list.width = options.width;
  list.height = options.height;
  if (options.crop_to_content)
    std::tie(list.width, list.height) =
        cropped_size(frame, style, text, options.width, options.height);

  std::optional<DensityGrid> grid;
  if (density) {
    DrawList probe;
    probe.width = list.width;
    probe.height = list.height;
    const Viewport v = add_frame(probe, frame, style, text);
    // Cells of about 4 output px: fine enough to show lanes, coarse enough to fill.
    grid = density_grid(recording, v.world(), 4.0 * style.ui / v.scale_x(), options.progress);
    frame.value_bar->scale = density_scale(*grid);
  }

  const std::vector<Point> hull = hull_at(recording, last);
  const Viewport viewport = add_frame(list, frame, style, text);
  const double scale = viewport.scale_x();
  const double tolerance = kSimplifyPx / scale;

  // The final formation's hull, lightest, under everything but the grid.
  if (!hull.empty()) list.data.push_back(Polygon{hull, hull_fill(), std::nullopt});

  // Obstacles, filled, under the paths.
  const Stroke obstacle_edge{palette::kObstacleEdge, 1.2 * style.grid_width_px, std::nullopt};
  for (const RenderObstacle& o : scene.obstacles) {
    if (o.kind == RenderObstacle::Kind::circle)
      list.data.push_back(Circle{o.center, o.radius, false, palette::kObstacleFill, std::nullopt});
    else if (o.vertices.size() >= 3)
      list.data.push_back(Polygon{o.vertices, palette::kObstacleFill, std::nullopt});
  }

  if (grid) {
    // The density map: one square per visited cell, coloured along the log scale.
    const ValueScale& cells = frame.value_bar->scale;
    for (int iy = 0; iy < grid->ny; ++iy)
      for (int ix = 0; ix < grid->nx; ++ix) {
        const double v = grid->value[static_cast<std::size_t>(iy) * grid->nx + ix];
        if (!(v > 0)) continue;
        const double x0 = grid->world.x_min + ix * grid->cell,
                     y0 = grid->world.y_min + iy * grid->cell;
        const double x1 = x0 + grid->cell, y1 = y0 + grid->cell;
        list.data.push_back(
            Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, cells.colour(v), std::nullopt});
      }
    for (const RenderObstacle& o : scene.obstacles) {
      if (o.kind == RenderObstacle::Kind::circle)
        list.data.push_back(Circle{o.center, o.radius, false, std::nullopt, obstacle_edge});
      else if (o.vertices.size() >= 3)
        list.data.push_back(Polygon{o.vertices, std::nullopt, obstacle_edge});
    }
    if (!hull.empty()) list.data.push_back(Polyline{hull, hull_stroke(style.ui), true});
    progress(0.7);
    return list;
  }
  if (!hull.empty()) list.data.push_back(Polyline{hull, hull_stroke(style.ui), true});

  // Paths: all halos first, so no robot's halo hides another robot's line.
  std::vector<std::vector<ModeRun>> runs(static_cast<std::size_t>(n));
  for_each_robot_series(recording, [&](int robot, std::span<const RobotSample> samples) {
    runs[static_cast<std::size_t>(robot)] = mode_runs(samples, tolerance);
    if (robot % 64 == 0) progress(0.6 * robot / n);
  });
  for (int i = 0; i < n; ++i)
    for (const ModeRun& run : runs[static_cast<std::size_t>(i)])
      if (run.mode == Mode::avoid)
        list.data.push_back(Polyline{run.points, halo_stroke(robot_colour(i, n), line_px), false});
  for (int i = 0; i < n; ++i) {
    for (ModeRun& run : runs[static_cast<std::size_t>(i)]) {
      const Colour colour = robot_colour(i, n);
      list.data.push_back(Polyline{std::move(run.points),
                                   run.mode == Mode::avoid ? avoid_stroke(colour, line_px)
                                                           : Stroke{colour, line_px, std::nullopt},
                                   false});
    }
  }
  runs.clear();

  // Obstacle outlines again over the paths: a dense swarm must not hide an obstacle, and a path
  // that runs through one (kinematic physics has no contacts) must stay visible.
  for (const RenderObstacle& o : scene.obstacles) {
    if (o.kind == RenderObstacle::Kind::circle)
      list.data.push_back(Circle{o.center, o.radius, false, std::nullopt, obstacle_edge});
    else if (o.vertices.size() >= 3)
      list.data.push_back(Polygon{o.vertices, std::nullopt, obstacle_edge});
  }

  // The graph: at earlier times dotted between the robots' positions then (marked by dots and
  // the time), at the end solid between the final poses.
  for (const GraphSnapshot& snap : scene.graph) {
    if (snap.sample < 0 || snap.sample > last) continue;
    const bool final_graph = snap.sample == last;
    const Stroke stroke =
        final_graph ? Stroke{final_edge_colour(), std::max(1.0, 1.3 * style.ui), std::nullopt}
                    : Stroke{earlier_edge_colour(), std::max(1.0, 1.2 * style.ui),
                             Dash{2.0 * style.ui, 2.5 * style.ui}};
    for (const GraphEdge& e : snap.edges) {
      if (e.a < 0 || e.b < 0 || e.a >= n || e.b >= n) continue;
      const RobotSample& p = recording.at(snap.sample, e.a);
      const RobotSample& q = recording.at(snap.sample, e.b);
      if (!finite_position(p) || !finite_position(q)) continue;
      list.data.push_back(Polyline{{{p.x, p.y}, {q.x, q.y}}, stroke, false});
    }
    if (final_graph) continue;
    Point top{0, -std::numeric_limits<double>::infinity()};
    for (int i = 0; i < n; ++i) {
      const RobotSample& s = recording.at(snap.sample, i);
      if (!finite_position(s)) continue;
      list.data.push_back(Circle{
          {s.x, s.y}, std::max(2.0, 0.55 * marker_px), true, robot_colour(i, n), std::nullopt});
      if (s.y > top.y) top = {s.x, s.y};
    }
    if (std::isfinite(top.y)) {
      const Point at = viewport.to_pixel(top);
      const double size = style.tick_px * 0.9;
      const PixelRect& plot = viewport.pixels();
      const std::string label =
          "t = " + seconds_text(recording.time[static_cast<std::size_t>(snap.sample)]);
      const double w = text.width_px(label, size);
      const double x = std::clamp(at.x - 0.5 * w, plot.left + 2, plot.right - w - 2);
      const double y = std::clamp(at.y - marker_px - 4.0 * style.ui, plot.top + size, plot.bottom);
      list.labels.push_back(
          {label, {x, y}, size, palette::kNeutral, HAlign::left, VAlign::baseline, false});
    }
  }
  progress(0.65);

  // Start markers "o", then final footprints on top.
  const double marker_line = std::max(1.0, 0.85 * line_px * (n <= 20 ? 1.0 : 1.3));
  for (int i = 0; i < n; ++i) {
    const RobotSample& s = recording.at(0, i);
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) continue;
    list.data.push_back(Circle{{s.x, s.y},
                               marker_px,
                               true,
                               std::nullopt,
                               Stroke{robot_colour(i, n), marker_line, std::nullopt}});
  }
  const double min_body_px = (n <= 200 ? kMinFootprintPx : 0.5 * kMinFootprintPx) * style.ui;
  for (int i = 0; i < n; ++i) {
    const RobotSample& s = recording.at(last, i);
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.theta)) continue;
    add_footprint(list.data, scene, {s.x, s.y}, s.theta, scale, min_body_px, robot_colour(i, n),
                  std::max(1.0, 0.8 * line_px), i);
  }
  if (n <= kMaxIdLabels)
    add_id_labels(list, recording, std::max(min_body_px, footprint_extent(scene) * scale), style,
                  text);
  progress(0.7);
  return list;
}

}  // namespace swarmbox::render
