// Hand-made runs for the renderer's tests: small, exact, and with every feature the phase plot
// draws (an avoidance stretch, a circle and a box obstacle).
#pragma once

#include <cmath>

#include "render/render_scene.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox::render::testing {

/// Three robots driving left to right along y = -5, ~0, +5 from x = -8 to x = 8 over 10 s;
/// robot 1 bulges up over a circular obstacle at the origin, in avoidance mode while |x| < 2.5.
inline Recording three_robots_past_an_obstacle() {
  Recording rec;
  rec.robot_count = 3;
  const int samples = 201;
  for (int k = 0; k < samples; ++k) {
    const double t = 10.0 * k / (samples - 1);
    const double x = -8.0 + 1.6 * t;
    rec.time.push_back(t);
    rec.formation_error.push_back(2.0 * std::exp(-t / 2));
    for (int i = 0; i < 3; ++i) {
      double y = -5.0 + 5.0 * i, slope = 0.0;
      if (i == 1) {
        y = 3.0 * std::exp(-(x / 3) * (x / 3));
        slope = y * (-2 * x / 9);
      }
      const Mode mode = (i == 1 && std::abs(x) < 2.5) ? Mode::avoid : Mode::formation;
      rec.samples.push_back({x, y, std::atan(slope), 1.6, 0.0, mode, 1.6, 0.0, 0.0});
    }
  }
  return rec;
}

inline RenderScene scene_with_obstacles() {
  RenderScene scene;
  scene.title = "test/three_robots \xE2\x80\x94 formation_travel (11), kinematic";
  scene.robot_radius = 0.3;
  scene.obstacles.push_back({RenderObstacle::Kind::circle, {0.0, 0.0}, 1.5, {}});
  scene.obstacles.push_back({RenderObstacle::Kind::polygon,
                             {},
                             0.0,
                             {{3.5, -3.0}, {4.5, -3.0}, {4.5, -2.0}, {3.5, -2.0}}});
  scene.tolerance = 0.1;
  scene.convergence_time = 5.99;
  scene.heading_reference = 0.0;
  return scene;
}

}  // namespace swarmbox::render::testing
