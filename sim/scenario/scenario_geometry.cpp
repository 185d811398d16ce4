#include "sim/scenario/scenario_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/base/errors.hpp"

namespace swarmbox {

namespace {

using Eigen::Vector2d;

std::string where(const Scenario& scenario, const std::string& key) {
  return scenario.source.empty() ? key : scenario.source + ": " + key;
}

}  // namespace

std::string describe_obstacle(const Scenario& scenario, int obstacle) {
  return "obstacles[" + std::to_string(obstacle) + "] (" +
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

std::vector<ConvexPiece> scenario_pieces(const Scenario& scenario) {
  std::vector<ConvexPiece> pieces;
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const Obstacle& obstacle = scenario.obstacles[i];
    const std::string key = where(scenario, "obstacles[" + std::to_string(i) + "]");
    std::vector<ConvexPiece> mine;
    switch (obstacle.shape) {
      case ObstacleShape::circle:
        if (!is_finite(obstacle.center) || !(obstacle.radius > 0.0) ||
            !std::isfinite(obstacle.radius)) {
          problems.push_back(key + ": a circle needs a finite center and a radius > 0 m");
          continue;
        }
        mine.push_back(make_circle_piece(obstacle.center, obstacle.radius));
        break;
      case ObstacleShape::box: {
        if (!is_finite(obstacle.center) || !(obstacle.size.x() > 0.0) ||
            !(obstacle.size.y() > 0.0) || !is_finite(obstacle.size) ||
            !std::isfinite(obstacle.angle)) {
          problems.push_back(key + ": a box needs a finite center and both sizes > 0 m");
          continue;
        }
        if (obstacle.size.minCoeff() < kMinEdgeLength) {
          problems.push_back(key + ": a box side must be at least 5 mm");
          continue;
        }
        mine.push_back(
            make_polygon_piece(box_corners(obstacle.center, obstacle.size, obstacle.angle)));
        break;
      }
      case ObstacleShape::polygon: {
        PolygonSplit split = split_polygon(obstacle.vertices);
        if (!split.error.empty()) {
          problems.push_back(key + ".vertices: " + split.error);
          continue;
        }
        for (const auto& convex : split.pieces) mine.push_back(make_polygon_piece(convex));
        break;
      }
    }
    for (ConvexPiece& piece : mine) {
      piece.obstacle = static_cast<int>(i);
      pieces.push_back(piece);
    }
  }
  const ArenaSpec& arena = scenario.arena;
  if (arena.enabled) {
    const std::string key = where(scenario, "arena");
    if (!is_finite(arena.min) || !is_finite(arena.max) || !(arena.max.x() > arena.min.x()) ||
        !(arena.max.y() > arena.min.y())) {
      problems.push_back(key + ": max must be greater than min in both x and y");
    } else if (!(arena.wall_thickness >= kMinEdgeLength) || !std::isfinite(arena.wall_thickness)) {
      problems.push_back(key + ".wall_thickness: must be at least 0.005 m");
    } else {
      const double t = arena.wall_thickness;
      const Vector2d mid = 0.5 * (arena.min + arena.max);
      const Vector2d extent = arena.max - arena.min;
      struct WallBox {
        Wall wall;
        Vector2d center, size;
      };
      const WallBox walls[] = {
          {Wall::bottom, {mid.x(), arena.min.y() - 0.5 * t}, {extent.x() + 2 * t, t}},
          {Wall::top, {mid.x(), arena.max.y() + 0.5 * t}, {extent.x() + 2 * t, t}},
          {Wall::left, {arena.min.x() - 0.5 * t, mid.y()}, {t, extent.y()}},
          {Wall::right, {arena.max.x() + 0.5 * t, mid.y()}, {t, extent.y()}},
      };
      for (const WallBox& w : walls) {
        ConvexPiece piece = make_polygon_piece(box_corners(w.center, w.size, 0.0));
        piece.wall = w.wall;
        pieces.push_back(piece);
      }
    }
  }
  if (!problems.empty()) throw InputError(problems);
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

namespace {

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

}  // namespace

std::vector<std::string> start_overlaps(const Scenario& scenario,
                                        const std::vector<ConvexPiece>& pieces) {
  constexpr std::size_t kMaxReported = 20;
  constexpr double kTouching = 1e-9;  // m: robots placed exactly touching are fine
  std::vector<std::string> problems;
  const int n = scenario.robot_count();
  if (n == 0) return problems;
  const std::string key = where(scenario, scenario.generate ? "robots.generate" : "robots.poses");
  std::vector<ConvexPiece> footprints;
  footprints.reserve(static_cast<std::size_t>(n));
  double reach = 0.0;  // largest footprint bounding radius about the robot centre, m
  for (const Pose& pose : scenario.poses) {
    footprints.push_back(robot_footprint(scenario.model, pose));
    const Vector2d centre(pose.x, pose.y);
    const ConvexPiece& f = footprints.back();
    reach = std::max(reach, std::max((f.bounds.max - centre).cwiseAbs().maxCoeff(),
                                     (f.bounds.min - centre).cwiseAbs().maxCoeff()));
  }
  // Robots against robots: sort by grid cell (cell = one footprint diameter), then look only at
  // the 3 x 3 neighbouring cells.
  const double cell = std::max(2.0 * reach * std::sqrt(2.0), 1e-6);
  auto cell_of = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
  auto cell_key = [](std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffu);
  };
  std::vector<std::pair<std::uint64_t, int>> sorted;
  sorted.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    sorted.push_back({cell_key(cell_of(scenario.poses[i].x), cell_of(scenario.poses[i].y)), i});
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::vector<std::string>> per_robot(static_cast<std::size_t>(n));
  // A pile of robots on one spot would make n^2 lines: stop looking after enough of them.
  constexpr std::size_t kMaxFound = 1000;
  std::size_t found = 0;
  for (int i = 0; i < n && found < kMaxFound; ++i) {
    const std::int64_t cx = cell_of(scenario.poses[i].x), cy = cell_of(scenario.poses[i].y);
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::uint64_t k = cell_key(cx + dx, cy + dy);
        auto range =
            std::equal_range(sorted.begin(), sorted.end(), std::make_pair(k, -1),
                             [](const auto& a, const auto& b) { return a.first < b.first; });
        for (auto it = range.first; it != range.second; ++it) {
          const int j = it->second;
          if (j <= i) continue;
          const double gap = separation(footprints[i], footprints[j]);
          if (gap >= -kTouching) continue;
          std::string line = key + ": robots " + std::to_string(i) + " and " + std::to_string(j) +
                             " overlap at the start (";
          if (scenario.model.footprint.empty()) {
            const double distance = (footprints[i].center - footprints[j].center).norm();
            line += "distance " + metres(distance) + " m < " + metres(2 * scenario.model.radius) +
                    " m)";
          } else {
            line += "footprints " + metres(-gap) + " m deep)";
          }
          per_robot[i].push_back(line);
          ++found;
        }
      }
  }
  // Robots against obstacles and walls.
  const PieceGrid grid(pieces, std::max(4.0 * reach, 1.0));
  std::vector<int> candidates;
  for (int i = 0; i < n; ++i) {
    candidates.clear();
    grid.query(footprints[i].bounds, candidates);
    for (int p : candidates) {
      const double gap = separation(footprints[i], pieces[static_cast<std::size_t>(p)]);
      if (gap >= -kTouching) continue;
      per_robot[i].push_back(key + ": robot " + std::to_string(i) + " overlaps " +
                             describe_piece(scenario, pieces[static_cast<std::size_t>(p)]) +
                             " at the start (" + metres(-gap) + " m deep)");
      break;  // one obstacle per robot is enough to say
    }
    const ArenaSpec& arena = scenario.arena;
    const Pose& pose = scenario.poses[i];
    if (arena.enabled && (pose.x < arena.min.x() || pose.x > arena.max.x() ||
                          pose.y < arena.min.y() || pose.y > arena.max.y()))
      per_robot[i].push_back(key + ": robot " + std::to_string(i) + " at (" + metres(pose.x) +
                             ", " + metres(pose.y) + ") starts outside the arena");
  }
  std::size_t total = 0;
  for (auto& lines : per_robot) {
    std::sort(lines.begin(), lines.end());
    for (auto& line : lines) {
      if (problems.size() < kMaxReported) problems.push_back(std::move(line));
      ++total;
    }
  }
  if (total > problems.size())
    problems.push_back(key + ": ... and " + std::to_string(total - problems.size()) +
                       " more overlaps at the start");
  return problems;
}

}  // namespace swarmbox
