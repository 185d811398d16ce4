#include "sim/run/formation_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/laws.hpp"
#include "sim/geometry/geometry.hpp"

namespace swarmbox {

namespace {

/// Turn of o -> a -> b: > 0 counter-clockwise.
double turn(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return cross(a - o, b - o);
}

}  // namespace

double group_diameter(std::span<const Eigen::Vector2d> points) {
  if (points.size() < 2) return 0.0;
  std::vector<Eigen::Vector2d> sorted(points.begin(), points.end());
  std::sort(sorted.begin(), sorted.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  // Andrew's monotone chain.
  std::vector<Eigen::Vector2d> hull(2 * sorted.size());
  std::size_t k = 0;
  for (const auto& p : sorted) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = sorted.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(hull[k - 2], hull[k - 1], sorted[i]) <= 0) --k;
    hull[k++] = sorted[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  double best = 0.0;
  for (std::size_t a = 0; a < hull.size(); ++a)
    for (std::size_t b = a + 1; b < hull.size(); ++b)
      best = std::max(best, (hull[a] - hull[b]).squaredNorm());
  return std::sqrt(best);
}

double formation_error(const Scenario& scenario, const CommunicationGraph& graph,
                       std::span<const Eigen::Vector2d> positions, std::span<const int> nearest) {
  const ControllerSpec& controller = scenario.controller;
  switch (*controller.law().error_kind) {
    case FormationErrorKind::group_diameter:
      return group_diameter(positions);
    case FormationErrorKind::edge_spacing:
      break;
  }
  double worst = 0.0;
  const int n = static_cast<int>(positions.size());
  if (controller.sensing == Sensing::nearest) {
    const double spacing = std::sqrt(controller.c);
    for (int i = 0; i < n && i < static_cast<int>(nearest.size()); ++i)
      if (nearest[i] >= 0)
        worst = std::max(worst, std::abs((positions[i] - positions[nearest[i]]).norm() - spacing));
    return worst;
  }
  for (int i = 0; i < n; ++i) {
    const auto heard = graph.neighbours(i);
    const auto c = graph.edge_c(i);
    for (std::size_t e = 0; e < heard.size(); ++e)
      worst =
          std::max(worst, std::abs((positions[i] - positions[heard[e]]).norm() - std::sqrt(c[e])));
  }
  return worst;
}

std::optional<double> heading_error(const Scenario& scenario, std::span<const double> headings) {
  const std::optional<double> reference_angle = heading_reference(scenario.controller.parameters);
  if (!reference_angle) return std::nullopt;
  const double reference = *reference_angle;
  double worst = 0.0;
  for (double theta : headings) worst = std::max(worst, std::abs(wrap_angle(theta - reference)));
  return worst;
}

double default_tolerance(const Scenario& scenario) {
  if (scenario.metrics.tolerance) return *scenario.metrics.tolerance;
  ToleranceInputs in;
  in.robots = scenario.robot_count();
  in.smallest_spacing = std::sqrt(scenario.controller.c);
  if (scenario.graph.kind == GraphKind::edges)
    for (const Edge& e : scenario.graph.edges)
      if (!std::isnan(e.spacing)) in.smallest_spacing = std::min(in.smallest_spacing, e.spacing);
  in.robot_radius = scenario.model.radius;
  if (scenario.mixed()) {  // the largest robot's, which packing is about
    in.robot_radius = 0.0;
    for (const RobotGroup& g : scenario.groups)
      in.robot_radius = std::max(in.robot_radius, g.model.radius);
  }
  in.rigid_bodies = scenario.physics == Physics::box2d;
  return scenario.controller.law().default_tolerance(in);
}

std::optional<double> convergence_time(std::span<const double> times,
                                       std::span<const double> errors, double tolerance) {
  std::optional<double> since;
  for (std::size_t k = times.size(); k-- > 0;) {
    if (!(errors[k] <= tolerance)) break;
    since = times[k];
  }
  return since;
}

ConvergenceCriteria convergence_criteria(const Scenario& scenario) {
  ConvergenceCriteria criteria;
  criteria.tolerance = default_tolerance(scenario);
  const std::optional<double> speed = travel_speed(scenario.controller.parameters);
  if (!speed) return criteria;
  criteria.heading_tolerance = scenario.metrics.heading_tolerance;
  criteria.speed = *speed;
  criteria.speed_tolerance =
      scenario.metrics.speed_tolerance.value_or(std::max(0.05 * *speed, 1e-3));
  return criteria;
}

std::vector<double> heading_error_series(const Scenario& scenario, const Recording& recording) {
  const int n = recording.robot_count;
  std::vector<double> headings(n);
  std::vector<double> series;
  series.reserve(recording.time.size());
  for (int k = 0; k < recording.sample_count(); ++k) {
    for (int i = 0; i < n; ++i) headings[i] = recording.at(k, i).theta;
    series.push_back(heading_error(scenario, headings).value_or(kNotObserved));
  }
  return series;
}

std::vector<double> centroid_speed_series(const Recording& recording) {
  const int n = recording.robot_count;
  std::vector<double> series;
  series.reserve(recording.time.size());
  Eigen::Vector2d previous(0.0, 0.0);
  for (int k = 0; k < recording.sample_count(); ++k) {
    Eigen::Vector2d centroid(0.0, 0.0);
    for (int i = 0; i < n; ++i)
      centroid += Eigen::Vector2d(recording.at(k, i).x, recording.at(k, i).y);
    if (n > 0) centroid /= n;
    const double dt = k > 0 ? recording.time[k] - recording.time[k - 1] : 0.0;
    series.push_back(dt > 0.0 ? (centroid - previous).norm() / dt : kNotObserved);
    previous = centroid;
  }
  return series;
}

std::optional<double> convergence_time(std::span<const double> times,
                                       std::span<const double> errors,
                                       std::span<const double> headings,
                                       std::span<const double> speeds,
                                       const ConvergenceCriteria& criteria) {
  if (!criteria.speed) return convergence_time(times, errors, criteria.tolerance);
  std::optional<double> since;
  for (std::size_t k = times.size(); k-- > 0;) {
    const bool holds = errors[k] <= criteria.tolerance &&
                       headings[k] <= *criteria.heading_tolerance &&
                       std::abs(speeds[k] - *criteria.speed) <= *criteria.speed_tolerance;
    if (!holds) break;  // (NaN compares false: the first sample never holds the speed)
    since = times[k];
  }
  return since;
}

std::optional<double> convergence_time(const Scenario& scenario, const Recording& recording,
                                       const ConvergenceCriteria& criteria) {
  const std::span<const double> times = recording.time;
  if (!criteria.speed)
    return convergence_time(times, recording.formation_error, criteria.tolerance);
  return convergence_time(times, recording.formation_error,
                          heading_error_series(scenario, recording),
                          centroid_speed_series(recording), criteria);
}

std::vector<double> formation_error_series(const Scenario& scenario, const Recording& recording) {
  CommunicationGraph graph(scenario);
  const int n = recording.robot_count;
  std::vector<Eigen::Vector2d> positions(n);
  std::vector<int> nearest(n, -1);
  SpatialGrid grid;
  std::vector<double> series;
  for (int k = 0; k < recording.sample_count(); ++k) {
    for (int i = 0; i < n; ++i) positions[i] = {recording.at(k, i).x, recording.at(k, i).y};
    graph.update(positions);
    if (scenario.controller.law().error_kind == FormationErrorKind::edge_spacing &&
        scenario.controller.sensing == Sensing::nearest) {
      grid.nearest_of_each(positions, nearest);
    }
    series.push_back(formation_error(scenario, graph, positions, nearest));
  }
  return series;
}

double lyapunov_V(const CommunicationGraph& graph, std::span<const Eigen::Vector2d> positions) {
  double v = 0.0;
  for (int i = 0; i < graph.robot_count(); ++i)
    for (int j : graph.neighbours(i)) v += 0.5 * (positions[i] - positions[j]).squaredNorm();
  return v;
}

}  // namespace swarmbox
