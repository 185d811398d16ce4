#include "app/figures.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <algorithm>

#include "app/motion_outputs.hpp"
#include "render/render.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox::app {

namespace {

render::Point point(const Eigen::Vector2d& p) {
  return {p.x(), p.y()};
}

render::RenderObstacle box_polygon(Eigen::Vector2d center, Eigen::Vector2d size, double angle) {
  render::RenderObstacle box;
  box.kind = render::RenderObstacle::Kind::polygon;
  const Eigen::Vector2d u(std::cos(angle), std::sin(angle)), v(-std::sin(angle), std::cos(angle));
  for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    box.vertices.push_back(point(center + 0.5 * (a * size.x() * u + b * size.y() * v)));
  return box;
}

}  // namespace

render::RenderScene render_scene_of(const Scenario& scenario, const Metrics& metrics) {
  render::RenderScene scene;
  scene.title = scenario.name + " \xe2\x80\x94 " + law_label(scenario.controller.law()) + ", " +
                to_string(scenario.physics) +
                (!scenario.avoidance.enabled                               ? ""
                 : scenario.avoidance.strategy == AvoidanceStrategy::paper ? ", avoidance (14)"
                                                                           : ", cbf avoidance");
  scene.robot_radius = scenario.model.radius;
  for (const Eigen::Vector2d& v : scenario.model.footprint) scene.footprint.push_back(point(v));
  if (scenario.mixed())  // each robot drawn at its own size
    for (int i = 0; i < scenario.robot_count(); ++i) {
      const RobotModel& m = scenario.robot_model(i);
      render::RenderScene::Body body;
      body.radius = m.radius;
      for (const Eigen::Vector2d& v : m.footprint) body.footprint.push_back(point(v));
      scene.bodies.push_back(std::move(body));
    }
  for (const Obstacle& o : scenario.obstacles) {
    switch (o.shape) {
      case ObstacleShape::circle: {
        render::RenderObstacle circle;
        circle.center = point(o.center);
        circle.radius = o.radius;
        scene.obstacles.push_back(circle);
        break;
      }
      case ObstacleShape::box:
        scene.obstacles.push_back(box_polygon(o.center, o.size, o.angle));
        break;
      case ObstacleShape::polygon: {
        render::RenderObstacle polygon;
        polygon.kind = render::RenderObstacle::Kind::polygon;
        for (const Eigen::Vector2d& v : o.vertices) polygon.vertices.push_back(point(v));
        scene.obstacles.push_back(polygon);
        break;
      }
    }
  }
  if (scenario.arena.enabled) {
    const ArenaSpec& a = scenario.arena;
    const double t = a.wall_thickness;
    const Eigen::Vector2d mid = 0.5 * (a.min + a.max), span = a.max - a.min;
    scene.obstacles.push_back(box_polygon({mid.x(), a.min.y() - t / 2}, {span.x() + 2 * t, t}, 0));
    scene.obstacles.push_back(box_polygon({mid.x(), a.max.y() + t / 2}, {span.x() + 2 * t, t}, 0));
    scene.obstacles.push_back(box_polygon({a.min.x() - t / 2, mid.y()}, {t, span.y()}, 0));
    scene.obstacles.push_back(box_polygon({a.max.x() + t / 2, mid.y()}, {t, span.y()}, 0));
  }
  scene.tolerance = metrics.tolerance;
  scene.convergence_time = metrics.convergence_time;
  scene.heading_reference = heading_reference(scenario.controller.parameters);
  return scene;
}

void check_overlay_times(const std::vector<double>& times, const Recording& recording) {
  if (recording.time.empty()) return;
  std::vector<std::string> problems;
  for (double t : times)
    if (!(t >= recording.time.front() - 1e-9 && t <= recording.time.back() + 1e-9))
      problems.push_back(
          "render: --edges-at " + significant_number(t, 6) +
          " s is outside the run (t = " + significant_number(recording.time.front(), 6) + " to " +
          significant_number(recording.time.back(), 6) + " s)");
  if (!problems.empty()) throw InputError(problems);
}

void add_graph_overlays(render::RenderScene& scene, const Scenario& scenario,
                        const Recording& recording, const std::vector<double>& times,
                        const render::RenderOptions& options) {
  if (recording.robot_count > options.density_threshold || recording.time.empty()) return;
  const render::MotionScene motion = motion_scene_of(scenario, recording, {});
  if (!motion.edges_at) return;
  scene.graph_name = motion.graph_name;
  std::vector<int> samples;
  for (double t : times) {
    const auto after = std::upper_bound(recording.time.begin(), recording.time.end(), t + 1e-9);
    samples.push_back(static_cast<int>(
        std::max<std::ptrdiff_t>(0, std::distance(recording.time.begin(), after) - 1)));
  }
  samples.push_back(recording.sample_count() - 1);
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
  scene.graph.clear();
  for (int sample : samples) {
    render::GraphSnapshot snapshot;
    snapshot.sample = sample;
    motion.edges_at(sample, snapshot.edges);
    scene.graph.push_back(std::move(snapshot));
  }
}

std::string write_figures(const std::string& dir, const Scenario& scenario, const Metrics& metrics,
                          const Recording& recording, const render::RenderOptions& options) {
  render::RenderScene scene = render_scene_of(scenario, metrics);
  add_graph_overlays(scene, scenario, recording, {}, options);
  const std::filesystem::path folder(dir);
  // One progress bar over the figures: the trajectory map, then the two time series.
  render::RenderOptions map_options = options, plot_options = options;
  if (options.progress) {
    const double share = options.plots ? 1.0 / 3.0 : 1.0;
    map_options.progress = [&options, share](double f) { options.progress(share * f); };
    plot_options.progress = [&options, share](double f) {
      options.progress(share + (1.0 - share) * f);
    };
  }
  render::render_trajectory_png(recording, scene, map_options,
                                (folder / "trajectory.png").string());
  std::string written = "trajectory.png";
  if (options.plots) {
    const render::TimeSeriesFiles files =
        render::render_time_series_pngs(recording, scene, plot_options, dir);
    for (const std::string& path : files.written) {
      written += ',';
      written += std::filesystem::path(path).filename().string();
    }
    for (const std::string& why : files.skipped) std::fprintf(stderr, "note: %s\n", why.c_str());
  }
  return written;
}

}  // namespace swarmbox::app
