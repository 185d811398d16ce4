#include "sim/scenario/scenario_geometry.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"
#include "sim/geometry/spatial_grid.hpp"

namespace swarmbox {

namespace {

using Eigen::Vector2d;

std::string vec2_text(const Vector2d& v) {
  std::string text = "[";
  text += number_text(v.x());
  text += ", ";
  text += number_text(v.y());
  return text + "]";
}

bool finite_positive(double value) {
  return value > 0.0 && std::isfinite(value);
}

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

struct WallBox {
  Wall wall;
  Vector2d center, size;
};

/// The four walls around [min, max], each `thickness` thick: bottom and top span the corners.
std::array<WallBox, 4> wall_boxes(const ArenaSpec& arena) {
  const double t = arena.wall_thickness;
  const Vector2d mid = 0.5 * (arena.min + arena.max);
  const Vector2d extent = arena.max - arena.min;
  return {{
      {Wall::bottom, {mid.x(), arena.min.y() - 0.5 * t}, {extent.x() + 2 * t, t}},
      {Wall::top, {mid.x(), arena.max.y() + 0.5 * t}, {extent.x() + 2 * t, t}},
      {Wall::left, {arena.min.x() - 0.5 * t, mid.y()}, {t, extent.y()}},
      {Wall::right, {arena.max.x() + 0.5 * t, mid.y()}, {t, extent.y()}},
  }};
}

/// A box's shortest side: min_edge_length of the box's reach (its corners' coordinates).
double box_side_floor(const Obstacle& box) {
  const double diagonal = box.size.norm();
  return min_edge_length(std::max(diagonal, box.center.cwiseAbs().maxCoeff() + 0.5 * diagonal));
}

}  // namespace

std::string describe_obstacle(const Scenario& scenario, int obstacle) {
  return "obstacles." + std::to_string(obstacle) + " (" +
         to_string(scenario.obstacles[static_cast<std::size_t>(obstacle)].shape) + ")";
}

std::string describe_piece(const Scenario& scenario, const ConvexPiece& piece) {
  switch (piece.wall) {
    case Wall::bottom:
      return "the arena's bottom wall";
    case Wall::top:
      return "the arena's top wall";
    case Wall::left:
      return "the arena's left wall";
    case Wall::right:
      return "the arena's right wall";
    case Wall::none:
      break;
  }
  return piece.obstacle >= 0 ? describe_obstacle(scenario, piece.obstacle) : "a robot";
}

double signed_distance(const Obstacle& obstacle, const Vector2d& point) {
  switch (obstacle.shape) {
    case ObstacleShape::circle:
      return (point - obstacle.center).norm() - obstacle.radius;
    case ObstacleShape::box: {
      // Into the box frame, then the usual box distance.
      const double c = std::cos(obstacle.angle);
      const double s = std::sin(obstacle.angle);
      const Vector2d d = point - obstacle.center;
      const Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      const Vector2d q = local.cwiseAbs() - 0.5 * obstacle.size;
      const double outside = q.cwiseMax(0.0).norm();
      const double inside = std::min(std::max(q.x(), q.y()), 0.0);
      return outside + inside;
    }
    case ObstacleShape::polygon: {
      const auto& v = obstacle.vertices;
      if (v.empty()) return std::numeric_limits<double>::infinity();
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < v.size(); ++k)
        nearest = std::min(nearest, segment_distance(point, v[k], v[(k + 1) % v.size()]));
      return polygon_contains(v, point) ? -nearest : nearest;
    }
  }
  return std::numeric_limits<double>::infinity();
}

std::vector<ScenarioProblem> model_problems(const RobotModel& m, const std::string& at) {
  std::vector<ScenarioProblem> problems;
  auto positive = [&](double value, const char* name, const char* unit) {
    if (!finite_positive(value))
      problems.push_back({at + "." + name, std::string("expected a finite number > 0 ") + unit +
                                               ", got " + number_text(value)});
  };
  positive(m.radius, "radius", "m");
  positive(m.wheel_base, "wheel_base", "m");
  positive(m.mass, "mass", "kg");
  positive(m.max_wheel_speed, "max_wheel_speed", "m/s");
  positive(m.max_wheel_force, "max_wheel_force", "N");
  if (!(m.lateral_friction >= 0.0) || !std::isfinite(m.lateral_friction))
    problems.push_back({at + ".lateral_friction",
                        "expected a finite number >= 0, got " + number_text(m.lateral_friction)});
  if (!m.footprint.empty()) {
    std::string problem = convex_piece_problem(m.footprint, "footprint polygon");
    if (!problem.empty()) problems.push_back({at + ".footprint", std::move(problem)});
  }
  return problems;
}

std::vector<ScenarioProblem> obstacle_problems(const Obstacle& obstacle, int index) {
  const std::string key = "obstacles." + std::to_string(index) + ".";
  std::vector<ScenarioProblem> problems;
  switch (obstacle.shape) {
    case ObstacleShape::circle:
      if (!is_finite(obstacle.center))
        problems.push_back(
            {key + "circle.center", "expected a finite [x, y], got " + vec2_text(obstacle.center)});
      if (!finite_positive(obstacle.radius))
        problems.push_back({key + "circle.radius",
                            "expected a finite number > 0, got " + number_text(obstacle.radius)});
      break;
    case ObstacleShape::box:
      if (!is_finite(obstacle.center))
        problems.push_back(
            {key + "box.center", "expected a finite [x, y], got " + vec2_text(obstacle.center)});
      if (!is_finite(obstacle.size) || !(obstacle.size.minCoeff() >= box_side_floor(obstacle)))
        problems.push_back({key + "box.size", "expected both sides at least " +
                                                  number_text(box_side_floor(obstacle)) +
                                                  " m (Box2D welds closer corners), got " +
                                                  vec2_text(obstacle.size)});
      if (!std::isfinite(obstacle.angle))
        problems.push_back(
            {key + "box.angle", "expected a finite angle, got " + number_text(obstacle.angle)});
      break;
    case ObstacleShape::polygon: {
      std::string error = split_polygon(obstacle.vertices).error;
      if (!error.empty()) problems.push_back({key + "polygon", std::move(error)});
      break;
    }
  }
  return problems;
}

std::vector<ScenarioProblem> arena_problems(const ArenaSpec& arena) {
  std::vector<ScenarioProblem> problems;
  if (!arena.enabled) return problems;
  if (!is_finite(arena.min) || !is_finite(arena.max) || !(arena.max.x() > arena.min.x()) ||
      !(arena.max.y() > arena.min.y()))
    problems.push_back({"arena.max", "expected max > min in both x and y, got min " +
                                         vec2_text(arena.min) + " and max " +
                                         vec2_text(arena.max)});
  const double reach = std::max(arena.min.cwiseAbs().maxCoeff(), arena.max.cwiseAbs().maxCoeff()) +
                       arena.wall_thickness;
  if (!(arena.wall_thickness >= min_edge_length(reach)) || !std::isfinite(arena.wall_thickness))
    problems.push_back({"arena.wall_thickness", "expected walls at least " +
                                                    number_text(min_edge_length(reach)) +
                                                    " m thick (Box2D welds closer corners), got " +
                                                    number_text(arena.wall_thickness)});
  return problems;
}

std::vector<ScenarioProblem> shape_problems(const Scenario& scenario) {
  std::vector<ScenarioProblem> problems = model_problems(scenario.model);
  for (std::size_t g = 0; g < scenario.groups.size(); ++g)
    for (ScenarioProblem& problem :
         model_problems(scenario.groups[g].model, "robots.groups." + std::to_string(g) + ".model"))
      problems.push_back(std::move(problem));
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
    for (ScenarioProblem& problem : obstacle_problems(scenario.obstacles[i], static_cast<int>(i)))
      problems.push_back(std::move(problem));
  for (ScenarioProblem& problem : arena_problems(scenario.arena))
    problems.push_back(std::move(problem));
  return problems;
}

std::vector<ConvexPiece> scenario_pieces(const Scenario& scenario) {
  std::vector<ConvexPiece> pieces;
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const Obstacle& obstacle = scenario.obstacles[i];
    std::vector<ConvexPiece> mine;
    if (obstacle.shape == ObstacleShape::polygon) {
      // Splitting tells whether it can be built: split once.
      const PolygonSplit split = split_polygon(obstacle.vertices);
      assert(split.error.empty() && "validate the scenario first (shape_problems)");
      for (const auto& convex : split.pieces) mine.push_back(make_polygon_piece(convex));
    } else {
      const bool buildable = obstacle_problems(obstacle, static_cast<int>(i)).empty();
      assert(buildable && "validate the scenario first (shape_problems)");
      if (!buildable) continue;
      if (obstacle.shape == ObstacleShape::circle)
        mine.push_back(make_circle_piece(obstacle.center, obstacle.radius));
      else
        mine.push_back(
            make_polygon_piece(box_corners(obstacle.center, obstacle.size, obstacle.angle)));
    }
    for (ConvexPiece& piece : mine) {
      piece.obstacle = static_cast<int>(i);
      pieces.push_back(piece);
    }
  }
  const ArenaSpec& arena = scenario.arena;
  const bool walls_buildable = arena_problems(arena).empty();
  assert(walls_buildable && "validate the scenario first (shape_problems)");
  if (arena.enabled && walls_buildable) {
    for (const WallBox& w : wall_boxes(arena)) {
      ConvexPiece piece = make_polygon_piece(box_corners(w.center, w.size, 0.0));
      piece.wall = w.wall;
      pieces.push_back(piece);
    }
  }
  return pieces;
}

ConvexPiece robot_footprint(const RobotModel& model, const Pose& pose) {
  const Vector2d position(pose.x, pose.y);
  if (model.footprint.empty()) return make_circle_piece(position, model.radius);
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<Vector2d> world;
  for (const Vector2d& local : model.footprint)
    world.push_back(position +
                    Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y()));
  if (polygon_area(world) < 0) std::reverse(world.begin(), world.end());
  return make_polygon_piece(world);
}

std::string robot_path(const Scenario& scenario, int robot) {
  if (scenario.mixed()) {
    const int g = scenario.group_of(robot);
    const RobotGroup& group = scenario.groups[static_cast<std::size_t>(g)];
    const std::string at = "robots.groups." + std::to_string(g);
    return group.generate ? at + ".generate" : at + ".poses." + std::to_string(robot - group.first);
  }
  return scenario.generate ? std::string("robots.generate")
                           : "robots.poses." + std::to_string(robot);
}

std::vector<ScenarioProblem> start_overlaps(const Scenario& scenario,
                                            const std::vector<ConvexPiece>& pieces) {
  constexpr std::size_t kMaxReported = 20;
  constexpr double kTouching = 1e-9;  // m: robots placed exactly touching are fine
  std::vector<ScenarioProblem> problems;
  const int n = scenario.robot_count();
  if (n == 0) return problems;
  const std::string list = scenario.mixed()    ? "robots.groups"
                           : scenario.generate ? "robots.generate"
                                               : "robots.poses";
  const auto path_of = [&](int robot) { return robot_path(scenario, robot); };
  std::vector<ConvexPiece> footprints;
  std::vector<Vector2d> centres;
  footprints.reserve(static_cast<std::size_t>(n));
  centres.reserve(static_cast<std::size_t>(n));
  double reach = 0.0;  // largest footprint bounding-box half-size about the robot centre, m
  for (int i = 0; i < n; ++i) {
    const Pose& pose = scenario.poses[static_cast<std::size_t>(i)];
    footprints.push_back(robot_footprint(scenario.robot_model(i), pose));
    centres.emplace_back(pose.x, pose.y);
    const ConvexPiece& f = footprints.back();
    reach = std::max(reach, std::max((f.bounds.max - centres.back()).cwiseAbs().maxCoeff(),
                                     (f.bounds.min - centres.back()).cwiseAbs().maxCoeff()));
  }
  // Robots against robots: two footprints can only overlap when their centres are closer than
  // twice the radius of the circle around the bounding boxes (with a little slack for rounding).
  SpatialGrid grid;
  grid.build(centres);
  const double contact_reach = 2.0 * std::sqrt(2.0) * reach * (1.0 + 1e-9) + 1e-12;
  struct Found {
    std::string what;
    std::string other;
  };
  std::vector<std::vector<Found>> per_robot(static_cast<std::size_t>(n));
  // A pile of robots on one spot would make n^2 lines: stop looking after enough of them.
  constexpr std::size_t kMaxFound = 1000;
  std::size_t found = 0;
  for (int i = 0; i < n && found < kMaxFound; ++i) {
    grid.for_each_within(i, contact_reach, [&](int j) {
      if (j <= i) return;
      const double gap = separation(footprints[i], footprints[j]);
      if (gap >= -kTouching) return;
      std::string what =
          "robots " + std::to_string(i) + " and " + std::to_string(j) + " overlap at the start (";
      const RobotModel& mi = scenario.robot_model(i);
      const RobotModel& mj = scenario.robot_model(j);
      if (mi.footprint.empty() && mj.footprint.empty()) {
        const double distance = (footprints[i].center - footprints[j].center).norm();
        what += "distance " + metres(distance) + " m < " + metres(mi.radius + mj.radius) + " m)";
      } else {
        what += "footprints " + metres(-gap) + " m deep)";
      }
      per_robot[i].push_back({std::move(what), path_of(j)});
      ++found;
    });
  }
  // Robots against obstacles and walls.
  const PieceGrid pieces_grid(pieces, std::max(4.0 * reach, 1.0));
  std::vector<int> candidates;
  for (int i = 0; i < n; ++i) {
    candidates.clear();
    pieces_grid.query(footprints[i].bounds, candidates);
    for (int p : candidates) {
      const double gap = separation(footprints[i], pieces[static_cast<std::size_t>(p)]);
      if (gap >= -kTouching) continue;
      per_robot[i].push_back({"robot " + std::to_string(i) + " overlaps " +
                                  describe_piece(scenario, pieces[static_cast<std::size_t>(p)]) +
                                  " at the start (" + metres(-gap) + " m deep)",
                              ""});
      break;  // one obstacle per robot is enough to say
    }
    const ArenaSpec& arena = scenario.arena;
    const Pose& pose = scenario.poses[i];
    if (arena.enabled && (pose.x < arena.min.x() || pose.x > arena.max.x() ||
                          pose.y < arena.min.y() || pose.y > arena.max.y()))
      per_robot[i].push_back({"robot " + std::to_string(i) + " at (" + metres(pose.x) + ", " +
                                  metres(pose.y) + ") starts outside the arena",
                              ""});
  }
  std::size_t total = 0;
  for (int i = 0; i < n; ++i) {
    auto& lines = per_robot[static_cast<std::size_t>(i)];
    std::sort(lines.begin(), lines.end(),
              [](const Found& a, const Found& b) { return a.what < b.what; });
    for (Found& line : lines) {
      if (problems.size() < kMaxReported)
        problems.push_back({path_of(i), std::move(line.what), std::move(line.other)});
      ++total;
    }
  }
  if (total > problems.size())
    problems.push_back(
        {list, "... and " + std::to_string(total - problems.size()) + " more overlaps at the start",
         ""});
  return problems;
}

std::vector<ScenarioProblem> validate_scenario(const Scenario& scenario) {
  std::vector<ScenarioProblem> problems = shape_problems(scenario);
  if (problems.empty() && scenario.physics == Physics::box2d)
    problems = start_overlaps(scenario, scenario_pieces(scenario));
  return problems;
}

void check_scenario(const Scenario& scenario) {
  const std::vector<ScenarioProblem> problems = validate_scenario(scenario);
  if (problems.empty()) return;
  std::vector<std::string> lines;
  for (const ScenarioProblem& problem : problems)
    lines.push_back((scenario.source.empty() ? "" : scenario.source + ": ") + problem.path + ": " +
                    problem.what);
  throw InputError(lines);
}

}  // namespace swarmbox
