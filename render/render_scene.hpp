// What the renderer needs to know about a run besides its Recording. render/ never sees the
// Scenario (that would drag in the physics side); the app converts a Scenario into a RenderScene.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/geometry.hpp"

namespace swarmbox::render {

/// An undirected edge of the communication graph between robots a < b.
struct GraphEdge {
  int a = 0;
  int b = 0;
  friend bool operator==(const GraphEdge&, const GraphEdge&) = default;
};

/// The communication graph's edges at one recorded sample, drawn on trajectory.png between the
/// robots' positions at that sample.
struct GraphSnapshot {
  int sample = 0;
  std::vector<GraphEdge> edges;
};

struct RenderObstacle {
  enum class Kind { circle, polygon };
  Kind kind = Kind::circle;
  Point center;                 ///< circle: m
  double radius = 0.0;          ///< circle: m
  std::vector<Point> vertices;  ///< polygon, world frame, m (a box arrives as its 4 corners)
};

struct RenderScene {
  /// Figure title, e.g. "paper/fig3 — formation_travel (11), box2d".
  std::string title;
  double robot_radius = 0.2;  ///< circular footprint radius, m
  /// Optional footprint polygon in the body frame (x forward), m; empty = circle of robot_radius.
  std::vector<Point> footprint;
  /// Each robot's own body with mixed robots (robots.groups), by robot id; empty = every robot is
  /// robot_radius / footprint.
  struct Body {
    double radius = 0.2;           ///< m
    std::vector<Point> footprint;  ///< body frame, m; empty = circle of radius
  };
  std::vector<Body> bodies;
  std::vector<RenderObstacle> obstacles;
  /// formation_error tolerance, m; drawn as a band on formation_error.png. Absent = no band.
  std::optional<double> tolerance;
  /// Earliest time after which formation_error stays within tolerance, s. Absent = never.
  std::optional<double> convergence_time;
  /// Heading every robot should reach (theta_d, or 0), rad; drawn on headings.png. Absent = none.
  std::optional<double> heading_reference;
  /// The graph at chosen samples (the app fills these: render/ never sees the sensing layer). A
  /// snapshot at the last sample is drawn between the final poses, the others as lighter dotted
  /// lines with the robots' positions at that time. Empty = no edges drawn.
  std::vector<GraphSnapshot> graph;
  /// The graph as the legend names it, e.g. "ring" or "k_nearest, k = 3".
  std::string graph_name;
};

struct RenderOptions {
  int width = 1200;  ///< output image width, px
  int height = 900;  ///< output image height, px
  /// The app's `--plots` switch: whether to call render_time_series_pngs as well (the render
  /// functions themselves do not read it).
  bool plots = false;
  /// Each output pixel is the mean of supersample x supersample rendered pixels (anti-aliasing),
  /// lowered automatically when the off-screen buffer would exceed the GL size limit.
  int supersample = 3;
  /// TrueType font for labels; empty = search the standard Debian/Fedora/Arch locations
  /// (and $SWARMBOX_FONT first).
  std::string font_path;
  /// Zoom to the robots' paths and let obstacles outside them be clipped (e.g. a far arena).
  bool fit_robots_only = false;
  /// Show exactly this world box (m) instead of fitting the data (`render --view x0,y0,x1,y1`).
  std::optional<Box> view;
  /// Shrink the image (its height, or its width) so the equal-aspect trajectory map has no blank
  /// band beside the content: width x height is then the largest size. Time series keep the
  /// size.
  bool crop_to_content = true;
  /// Above this many robots, trajectory.png is a density map (time spent per cell) and the
  /// headings plot shows the median and percentile bands instead of one line per robot.
  int density_threshold = 200;
  /// Called with the fraction of the figure done (0..1) while it is built and drawn; may be
  /// empty.
  std::function<void(double)> progress;
};

}  // namespace swarmbox::render
