#include "render/phase_plot.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "render/figure.hpp"
#include "render/robot_series.hpp"
#include "render/simplify.hpp"
#include "sim/base/errors.hpp"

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

double footprint_extent(const RenderScene& scene) {
  if (scene.footprint.empty()) return scene.robot_radius;
  double extent = 0.0;
  for (Point v : scene.footprint) extent = std::max(extent, std::hypot(v.x, v.y));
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
                   double scale, double min_radius_px, Colour colour, double line_px) {
  const double extent = footprint_extent(scene);
  const double grow = std::max(1.0, min_radius_px / std::max(extent * scale, 1e-12));
  const Colour fill = mix(colour, palette::kBackground, 0.55);
  const Stroke outline{colour, line_px, std::nullopt};
  if (scene.footprint.empty()) {
    out.push_back(Circle{at, scene.robot_radius * grow, false, fill, outline});
  } else {
    Polygon body{{}, fill, outline};
    for (Point v : scene.footprint) {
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

DrawList build_phase_plot(const Recording& recording, const RenderScene& scene,
                          const RenderOptions& options, const TextMeasure& text) {
  check_render_options(options);
  check_recording(recording);
  const int n = recording.robot_count;
  const FigureStyle style = FigureStyle::for_size(options.width, options.height);
  const double line_px = path_width_px(n) * style.ui;
  const double marker_px = marker_radius_px(n) * style.ui;
  bool any_avoid = false;
  for (const RobotSample& s : recording.samples) any_avoid = any_avoid || s.mode == Mode::avoid;

  DrawList list;
  list.width = options.width;
  list.height = options.height;

  FrameSpec frame;
  frame.title = scene.title;
  frame.x_label = "x [m]";
  frame.y_label = "y [m]";
  frame.data = data_bounds(recording, scene, options);
  frame.equal_aspect = true;
  frame.padding_px = std::max(18.0 * style.ui, marker_px + 6.0 * style.ui);
  frame.min_extent = std::max(1.0, 8 * footprint_extent(scene));

  frame.legend = phase_plot_legend(n, any_avoid, !scene.obstacles.empty(), line_px, marker_px);
  if (n > kMaxDiscreteRobotColours) frame.colour_bar = ColourBar{n, "robot id"};

  const Viewport viewport = add_frame(list, frame, style, text);
  const double scale = viewport.scale_x();
  const double tolerance = kSimplifyPx / scale;

  // Obstacles, filled, under the paths.
  const Stroke obstacle_edge{palette::kObstacleEdge, 1.2 * style.grid_width_px, std::nullopt};
  for (const RenderObstacle& o : scene.obstacles) {
    if (o.kind == RenderObstacle::Kind::circle)
      list.data.push_back(Circle{o.center, o.radius, false, palette::kObstacleFill, std::nullopt});
    else if (o.vertices.size() >= 3)
      list.data.push_back(Polygon{o.vertices, palette::kObstacleFill, std::nullopt});
  }

  // Paths: all halos first, so no robot's halo hides another robot's line.
  std::vector<std::vector<ModeRun>> runs(static_cast<std::size_t>(n));
  for_each_robot_series(recording, [&](int robot, std::span<const RobotSample> samples) {
    runs[static_cast<std::size_t>(robot)] = mode_runs(samples, tolerance);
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
  const int last = recording.sample_count() - 1;
  for (int i = 0; i < n; ++i) {
    const RobotSample& s = recording.at(last, i);
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.theta)) continue;
    add_footprint(list.data, scene, {s.x, s.y}, s.theta, scale,
                  (n <= 200 ? kMinFootprintPx : 0.5 * kMinFootprintPx) * style.ui,
                  robot_colour(i, n), std::max(1.0, 0.8 * line_px));
  }
  return list;
}

}  // namespace swarmbox::render
