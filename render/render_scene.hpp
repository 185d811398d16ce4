// What the renderer needs to know about a run besides its Recording. render/ never sees the
// Scenario (that would drag in the physics side); the app converts a Scenario into a RenderScene.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/geometry.hpp"

namespace swarmbox::render {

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
  std::vector<RenderObstacle> obstacles;
  /// formation_error tolerance, m; drawn as a band on formation_error.png. Absent = no band.
  std::optional<double> tolerance;
  /// Earliest time after which formation_error stays within tolerance, s. Absent = never.
  std::optional<double> convergence_time;
  /// Heading every robot should reach (theta_d, or 0), rad; drawn on headings.png. Absent = none.
  std::optional<double> heading_reference;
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
};

}  // namespace swarmbox::render
