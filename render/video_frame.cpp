#include "render/video_frame.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/phase_plot.hpp"
#include "render/simplify.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox::render {

namespace {

constexpr int kTrailBands = 6;       // a trail fades in this many steps (few: GIFs stay small)
constexpr double kTrailFade = 0.82;  // the oldest band is this far towards the background
constexpr double kSimplifyPx = 0.25;
constexpr double kMinBodyPx = 6.0;  // smallest body radius drawn, px at ui = 1

bool finite(const RobotSample& s) {
  return std::isfinite(s.x) && std::isfinite(s.y);
}

Box motion_bounds(const Recording& recording, const RenderScene& scene) {
  Box box;
  for (const RobotSample& s : recording.samples)
    if (finite(s)) box.include({s.x, s.y}, 1.8 * footprint_extent(scene));
  for (const RenderObstacle& o : scene.obstacles) {
    if (o.kind == RenderObstacle::Kind::circle) box.include(o.center, o.radius);
    for (Point v : o.vertices) box.include(v);
  }
  return box;
}

/// For each sample, the box a following camera shows: every robot's position over the samples
/// within half a trail before and after (so the view glides instead of jumping), widened to
/// half its size again (at least 2 footprints) so the trail and the nearby obstacles show.
std::vector<Box> follow_boxes(const Recording& recording, const RenderScene& scene,
                              double trail_seconds) {
  const int samples = recording.sample_count();
  std::vector<Box> at(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k)
    for (int i = 0; i < recording.robot_count; ++i) {
      const RobotSample& s = recording.at(k, i);
      if (finite(s)) at[static_cast<std::size_t>(k)].include({s.x, s.y});
    }
  const double half_window = 0.5 * trail_seconds;
  const double margin_min = 2.0 * footprint_extent(scene);
  std::vector<Box> boxes(static_cast<std::size_t>(samples));
  int lo = 0, hi = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = recording.time[static_cast<std::size_t>(k)];
    while (recording.time[static_cast<std::size_t>(lo)] < t - half_window) ++lo;
    while (hi + 1 < samples && recording.time[static_cast<std::size_t>(hi + 1)] <= t + half_window)
      ++hi;
    Box box;
    for (int j = lo; j <= hi; ++j) {
      const Box& b = at[static_cast<std::size_t>(j)];
      if (b.empty()) continue;
      box.include({b.x_min, b.y_min});
      box.include({b.x_max, b.y_max});
    }
    if (!box.empty()) {
      const double margin = std::max(margin_min, 0.25 * std::max(box.width(), box.height()));
      box.include({box.x_min, box.y_min}, margin);
      box.include({box.x_max, box.y_max}, margin);
    }
    boxes[static_cast<std::size_t>(k)] = box;
  }
  return boxes;
}

Colour edge_colour() {
  return mix(palette::kNeutral, palette::kBackground, 0.55);
}

Stroke avoid_ring_stroke(Colour colour, double ui) {
  return Stroke{mix(colour, Colour{0, 0, 0}, 0.25), 1.6 * ui, Dash{4.0 * ui, 3.0 * ui}};
}

Stroke halo(Colour colour, double width) {
  return Stroke{mix(colour, palette::kBackground, 0.68), 3.6 * width, std::nullopt};
}

std::vector<LegendItem> motion_legend(const Recording& recording, const MotionScene& motion,
                                      double line_px) {
  const int n = recording.robot_count;
  std::vector<LegendItem> legend;
  if (n <= kMaxDiscreteRobotColours)
    for (int i = 0; i < n; ++i) {
      const Colour colour = robot_colour(i, n);
      legend.push_back({"robot " + std::to_string(i),
                        [colour, line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
                          swatch::line(l, b, Stroke{colour, 1.4 * line_px, std::nullopt});
                        }});
    }
  const Colour neutral = palette::kNeutral;
  legend.push_back(
      {"trail (fades)", [neutral, line_px](DrawList& l, const PixelRect& b, const FigureStyle&) {
         const double y = 0.5 * (b.top + b.bottom);
         for (int k = 0; k < kTrailBands; ++k) {
           const double x0 = b.left + b.width() * k / kTrailBands;
           const double x1 = b.left + b.width() * (k + 1) / kTrailBands;
           const double fade = kTrailFade * (kTrailBands - 1 - k) / (kTrailBands - 1);
           l.overlay.push_back(Polyline{
               {{x0, y}, {x1, y}},
               Stroke{mix(neutral, palette::kBackground, fade), 1.4 * line_px, std::nullopt},
               false});
         }
       }});
  bool any_avoid = false;
  for (const RobotSample& s : recording.samples) any_avoid = any_avoid || s.mode == Mode::avoid;
  if (any_avoid)
    legend.push_back(
        {"avoidance mode", [neutral](DrawList& l, const PixelRect& b, const FigureStyle& st) {
           const Point c{0.5 * (b.left + b.right), 0.5 * (b.top + b.bottom)};
           const double r = 0.28 * b.height();
           swatch::line(l, b, halo(neutral, 1.4));
           l.overlay.push_back(Circle{c, r, true, mix(neutral, palette::kBackground, 0.55),
                                      Stroke{neutral, 1.2 * st.ui, std::nullopt}});
           l.overlay.push_back(
               Circle{c, 1.9 * r, true, std::nullopt, avoid_ring_stroke(neutral, st.ui)});
         }});
  if (motion.edges_at)
    legend.push_back(
        {"graph: " + motion.graph_name, [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
           swatch::line(l, b, Stroke{edge_colour(), 1.2 * st.ui, std::nullopt});
         }});
  if (!motion.scene.obstacles.empty())
    legend.push_back({"obstacle", [](DrawList& l, const PixelRect& b, const FigureStyle& st) {
                        swatch::patch(
                            l, b, palette::kObstacleFill,
                            Stroke{palette::kObstacleEdge, st.grid_width_px, std::nullopt});
                      }});
  return legend;
}

}  // namespace

double default_trail_seconds(double duration) {
  return std::max(2.0, duration / 5.0);
}

MotionFrames::MotionFrames(const Recording& recording, const MotionScene& motion,
                           const MotionFrameOptions& options, const TextMeasure& text)
    : recording_(recording), motion_(motion), options_(options), text_(text) {
  RenderOptions checked;
  checked.width = options.width;
  checked.height = options.height;
  check_render_options(checked);
  check_recording(recording);
  const int n = recording.robot_count;
  const double duration = recording.time.back() - recording.time.front();
  trail_seconds_ =
      options.trail_seconds > 0.0 ? options.trail_seconds : default_trail_seconds(duration);
  style_ = FigureStyle::for_size(options.width, options.height);
  line_px_ = path_width_px(n) * style_.ui;

  spec_.title = motion.scene.title;
  spec_.x_label = "x [m]";
  spec_.y_label = "y [m]";
  spec_.equal_aspect = true;
  spec_.padding_px = std::max(18.0 * style_.ui, kMinBodyPx * 2.0 * style_.ui);
  spec_.min_extent = std::max(1.0, 8 * footprint_extent(motion.scene));
  spec_.legend = motion_legend(recording, motion, line_px_);
  if (n > kMaxDiscreteRobotColours) spec_.colour_bar = ColourBar{n, "robot id"};
  if (options.follow) {
    follow_ = follow_boxes(recording, motion.scene, trail_seconds_);
  } else {
    spec_.data = motion_bounds(recording, motion.scene);
    base_ = make_base(spec_.data);
  }
}

DrawList MotionFrames::make_base(const Box& data) const {
  DrawList base;
  base.width = options_.width;
  base.height = options_.height;
  FrameSpec spec = spec_;
  spec.data = data;
  add_frame(base, spec, style_, text_);
  for (const RenderObstacle& o : motion_.scene.obstacles) {
    if (o.kind == RenderObstacle::Kind::circle)
      base.data.push_back(Circle{o.center, o.radius, false, palette::kObstacleFill, std::nullopt});
    else if (o.vertices.size() >= 3)
      base.data.push_back(Polygon{o.vertices, palette::kObstacleFill, std::nullopt});
  }
  return base;
}

DrawList MotionFrames::frame(int sample) {
  sample = std::clamp(sample, 0, recording_.sample_count() - 1);
  DrawList list = options_.follow ? make_base(follow_[static_cast<std::size_t>(sample)]) : base_;
  add_edges(list, sample);
  add_trails(list, sample);
  const Stroke obstacle_edge{palette::kObstacleEdge, 1.2 * style_.grid_width_px, std::nullopt};
  for (const RenderObstacle& o : motion_.scene.obstacles) {
    if (o.kind == RenderObstacle::Kind::circle)
      list.data.push_back(Circle{o.center, o.radius, false, std::nullopt, obstacle_edge});
    else if (o.vertices.size() >= 3)
      list.data.push_back(Polygon{o.vertices, std::nullopt, obstacle_edge});
  }
  add_robots(list, sample);
  add_time_stamp(list, sample);
  return list;
}

void MotionFrames::add_edges(DrawList& list, int sample) {
  if (!motion_.edges_at) return;
  if (motion_.edges_time_varying || !static_edges_loaded_) {
    edges_.clear();
    motion_.edges_at(sample, edges_);
    static_edges_loaded_ = true;
  }
  const Stroke stroke{edge_colour(), std::max(1.0, 0.9 * style_.ui), std::nullopt};
  for (const GraphEdge& e : edges_) {
    if (e.a < 0 || e.b < 0 || e.a >= recording_.robot_count || e.b >= recording_.robot_count)
      continue;
    const RobotSample& p = recording_.at(sample, e.a);
    const RobotSample& q = recording_.at(sample, e.b);
    if (!finite(p) || !finite(q)) continue;
    list.data.push_back(Polyline{{{p.x, p.y}, {q.x, q.y}}, stroke, false});
  }
}

void MotionFrames::add_trails(DrawList& list, int sample) const {
  const int n = recording_.robot_count;
  const double now = recording_.time[static_cast<std::size_t>(sample)];
  const auto first = std::lower_bound(recording_.time.begin(), recording_.time.begin() + sample,
                                      now - trail_seconds_);
  const int k0 = static_cast<int>(std::distance(recording_.time.begin(), first));
  const double tolerance = kSimplifyPx / list.viewport.scale_x();
  // One polyline per run of equal (age band, mode); halos of avoidance runs go under all lines.
  struct Run {
    int band;
    Mode mode;
    std::vector<Point> points;
  };
  std::vector<Shape> halos, lines;
  std::vector<Run> runs;
  for (int i = 0; i < n; ++i) {
    runs.clear();
    for (int k = k0; k <= sample; ++k) {
      const RobotSample& s = recording_.at(k, i);
      if (!finite(s)) continue;
      const double age = now - recording_.time[static_cast<std::size_t>(k)];
      const int band =
          std::min(kTrailBands - 1, static_cast<int>(age / trail_seconds_ * kTrailBands));
      const Point p{s.x, s.y};
      if (runs.empty() || runs.back().band != band || runs.back().mode != s.mode) {
        if (!runs.empty()) runs.back().points.push_back(p);  // runs join without a gap
        runs.push_back({band, s.mode, {p}});
      } else {
        runs.back().points.push_back(p);
      }
    }
    const Colour colour = robot_colour(i, n);
    for (Run& run : runs) {
      if (run.points.size() < 2) continue;
      std::vector<Point> simplified;
      for (std::size_t index : simplify_polyline(run.points, tolerance))
        simplified.push_back(run.points[index]);
      const double fade = kTrailFade * run.band / (kTrailBands - 1);
      const Colour faded = mix(colour, palette::kBackground, fade);
      if (run.mode == Mode::avoid)
        halos.push_back(Polyline{simplified, halo(faded, line_px_), false});
      lines.push_back(
          Polyline{std::move(simplified), Stroke{faded, line_px_, std::nullopt}, false});
    }
  }
  for (Shape& s : halos) list.data.push_back(std::move(s));
  for (Shape& s : lines) list.data.push_back(std::move(s));
}

void MotionFrames::add_robots(DrawList& list, int sample) const {
  const int n = recording_.robot_count;
  const Viewport& viewport = list.viewport;
  const double scale = viewport.scale_x();
  const double min_px = (n <= 200 ? kMinBodyPx : 0.5 * kMinBodyPx) * style_.ui;
  const double body_px = std::max(min_px, footprint_extent(motion_.scene) * scale);
  for (int i = 0; i < n; ++i) {
    const RobotSample& s = recording_.at(sample, i);
    if (!finite(s) || !std::isfinite(s.theta)) continue;
    const Colour colour = robot_colour(i, n);
    if (s.mode == Mode::avoid)
      list.data.push_back(Circle{
          {s.x, s.y}, 1.9 * body_px, true, std::nullopt, avoid_ring_stroke(colour, style_.ui)});
    add_footprint(list.data, motion_.scene, {s.x, s.y}, s.theta, scale, min_px, colour,
                  std::max(1.0, 0.8 * line_px_), i);
  }
  if (n > options_.max_id_labels) return;
  const double size = style_.tick_px * 0.85;
  const PixelRect& plot = viewport.pixels();
  for (int i = 0; i < n; ++i) {
    const RobotSample& s = recording_.at(sample, i);
    if (!finite(s)) continue;
    const Point p = viewport.to_pixel({s.x, s.y});
    const Point at{p.x + 1.2 * body_px + 2.0 * style_.ui, p.y - 1.2 * body_px};
    if (at.x < plot.left || at.x > plot.right - size || at.y < plot.top + size ||
        at.y > plot.bottom)
      continue;
    list.labels.push_back({std::to_string(i), at, size,
                           mix(robot_colour(i, n), Colour{0, 0, 0}, 0.35), HAlign::left,
                           VAlign::baseline, false});
  }
}

void MotionFrames::add_time_stamp(DrawList& list, int sample) const {
  const double t = recording_.time[static_cast<std::size_t>(sample)];
  const double end = recording_.time.back();
  const int decimals = end - recording_.time.front() >= 100.0 ? 0 : 1;
  // Slow playback shows one more decimal, so the stamp visibly runs.
  std::string text = "t = ";
  append_fixed(text, t, decimals + (options_.speed > 0 && options_.speed < 2 ? 1 : 0));
  text += " s / ";
  append_fixed(text, end, decimals);
  text += " s";
  if (options_.speed > 0.0) {
    text += "   ";
    text += significant_number(options_.speed, 3);
    text += "\xC3\x97";  // multiplication sign
  }
  const PixelRect& plot = list.viewport.pixels();
  const double size = style_.legend_px;
  const double pad = 6.0 * style_.ui;
  const double w = text_.width_px(text, size) + 2 * pad;
  const double h = size * 1.45 + pad;
  const double x0 = plot.left + pad, y0 = plot.top + pad;
  list.overlay.push_back(Polygon{{{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}},
                                 palette::kBackground,
                                 Stroke{palette::kLegendEdge, style_.grid_width_px, std::nullopt}});
  list.labels.push_back(
      {text, {x0 + pad, y0 + 0.5 * h}, size, palette::kText, HAlign::left, VAlign::middle, false});
}

}  // namespace swarmbox::render
