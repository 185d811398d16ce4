#include "sim/scenario/obstacle_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>

#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"
#include "sim/base/random.hpp"
#include "sim/geometry/geometry.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/scenario/scenario_geometry.hpp"

namespace swarmbox {

namespace {

using Eigen::Vector2d;

constexpr int kMinPolygonVertices = 5;
constexpr int kMaxPolygonVertices = 7;

/// A drawn obstacle with its one convex piece.
struct Candidate {
  Obstacle obstacle;
  ConvexPiece piece;
};

/// The candidate of draw block `attempt`: draws attempt * kFieldDrawsPerCandidate + 0..15.
Candidate draw_candidate(const ObstacleFieldSpec& spec, std::uint64_t seed, std::uint64_t attempt) {
  const std::uint64_t base = attempt * kFieldDrawsPerCandidate;
  const auto entry = static_cast<std::uint64_t>(spec.entry);
  const auto draw = [&](std::uint64_t j) {
    return random_uniform(seed, entry, RandomPurpose::obstacle_field, base + j);
  };
  const auto kind_index = std::min(spec.kinds.size() - 1,
                                   static_cast<std::size_t>(draw(0) * double(spec.kinds.size())));
  const auto size_of = [&](double u) {
    return spec.size_min + u * (spec.size_max - spec.size_min);
  };
  const double size = size_of(draw(1));
  const Vector2d center(
      spec.region_min.x() + draw(2) * (spec.region_max.x() - spec.region_min.x()),
      spec.region_min.y() + draw(3) * (spec.region_max.y() - spec.region_min.y()));
  const double angle = (2.0 * draw(4) - 1.0) * std::numbers::pi;
  Candidate c;
  c.obstacle.shape = spec.kinds[kind_index];
  switch (c.obstacle.shape) {
    case ObstacleShape::circle:
      c.obstacle.center = center;
      c.obstacle.radius = 0.5 * size;
      c.piece = make_circle_piece(center, c.obstacle.radius);
      break;
    case ObstacleShape::box:
      c.obstacle.center = center;
      c.obstacle.size = Vector2d(size, size_of(draw(5)));
      c.obstacle.angle = angle;
      c.piece = make_polygon_piece(box_corners(center, c.obstacle.size, angle));
      break;
    case ObstacleShape::polygon: {
      const int n =
          kMinPolygonVertices +
          std::min(kMaxPolygonVertices - kMinPolygonVertices,
                   static_cast<int>(draw(6) * (kMaxPolygonVertices - kMinPolygonVertices + 1)));
      const double step = 2.0 * std::numbers::pi / n;
      std::vector<Vector2d> vertices;
      vertices.reserve(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        // Jitter of at most a quarter step keeps the angles increasing: the vertices stay in
        // counter-clockwise order on the circle, so the polygon is convex.
        const double a = angle + step * (k + 0.5 * (draw(7 + static_cast<std::uint64_t>(k)) - 0.5));
        vertices.push_back(center + 0.5 * size * Vector2d(std::cos(a), std::sin(a)));
      }
      c.obstacle.vertices = vertices;
      c.piece = make_polygon_piece(vertices);
      break;
    }
  }
  return c;
}

bool inside_arena(const ArenaSpec& arena, const ConvexPiece& piece) {
  return !arena.enabled ||
         (piece.bounds.min.x() >= arena.min.x() && piece.bounds.min.y() >= arena.min.y() &&
          piece.bounds.max.x() <= arena.max.x() && piece.bounds.max.y() <= arena.max.y());
}

std::string failure_text(const ObstacleFieldSpec& spec, const ArenaSpec& arena, int placed) {
  return "could not place " + std::to_string(spec.count) + " obstacles of " +
         number_text(spec.size_min) + " to " + number_text(spec.size_max) + " m in region [" +
         number_text(spec.region_min.x()) + ", " + number_text(spec.region_min.y()) + ", " +
         number_text(spec.region_max.x()) + ", " + number_text(spec.region_max.y()) +
         "] with clearance " + number_text(spec.clearance) + " m and spacing " +
         number_text(spec.spacing) + " m" +
         (arena.enabled ? " inside the arena [" + number_text(arena.min.x()) + ", " +
                              number_text(arena.min.y()) + "] to [" + number_text(arena.max.x()) +
                              ", " + number_text(arena.max.y()) + "]"
                        : std::string()) +
         " (placed " + std::to_string(placed) + "); lower count or enlarge the region";
}

}  // namespace

std::vector<Obstacle> generate_obstacle_field(const ObstacleFieldSpec& spec,
                                              const std::vector<Obstacle>& existing,
                                              const std::vector<ConvexPiece>& robots,
                                              const ArenaSpec& arena, std::uint64_t seed) {
  // What a candidate must keep clear of: robots (by footprint), the obstacles given before this
  // entry expands (by convex piece) and the ones it has placed.
  std::vector<Vector2d> robot_centres;
  robot_centres.reserve(robots.size());
  double robot_reach = 0.0;  // the largest footprint's bounding radius about its centre
  for (const ConvexPiece& robot : robots) {
    robot_centres.push_back(robot.center);
    robot_reach = std::max(robot_reach, robot.radius);
  }
  SpatialGrid robot_grid;
  robot_grid.build(robot_centres);

  Scenario given;
  given.obstacles = existing;
  const std::vector<ConvexPiece> given_pieces = scenario_pieces(given);
  const PieceGrid given_grid(given_pieces, 2.0 * spec.size_max + spec.spacing);

  // About the largest candidate: a box of two size_max sides.
  const double reach = std::sqrt(0.5) * spec.size_max;
  const Vector2d pad = Vector2d::Constant(reach);
  double placed_reach = 0.0;  // the largest bounding radius of a placed piece about its centre
  SpatialGrid placed_grid;
  placed_grid.start(spec.region_min - pad, spec.region_max + pad, 2.0 * reach + spec.spacing,
                    std::size_t{1} << 20);
  std::vector<ConvexPiece> placed_pieces;
  std::vector<Obstacle> placed;
  placed.reserve(static_cast<std::size_t>(spec.count));
  placed_pieces.reserve(static_cast<std::size_t>(spec.count));

  std::vector<int> near;
  std::uint64_t attempt = 0;
  while (static_cast<int>(placed.size()) < spec.count) {
    bool kept = false;
    for (int tries = 0; tries < kFieldAttemptsPerObstacle && !kept; ++tries, ++attempt) {
      Candidate c = draw_candidate(spec, seed, attempt);
      if (!inside_arena(arena, c.piece)) continue;
      bool clear = true;
      robot_grid.for_each_near(
          c.piece.center, c.piece.radius + robot_reach + spec.clearance, [&](int j) {
            if (clear && separation(c.piece, robots[static_cast<std::size_t>(j)]) < spec.clearance)
              clear = false;
          });
      if (!clear) continue;
      placed_grid.for_each_near(
          c.piece.center, c.piece.radius + placed_reach + spec.spacing, [&](int j) {
            if (clear &&
                separation(c.piece, placed_pieces[static_cast<std::size_t>(j)]) < spec.spacing)
              clear = false;
          });
      if (!clear) continue;
      if (!given_pieces.empty()) {
        Aabb box = c.piece.bounds;
        box.min -= Vector2d::Constant(spec.spacing);
        box.max += Vector2d::Constant(spec.spacing);
        near.clear();
        given_grid.query(box, near);
        for (const int j : near)
          if (separation(c.piece, given_pieces[static_cast<std::size_t>(j)]) < spec.spacing) {
            clear = false;
            break;
          }
      }
      if (!clear) continue;
      placed_grid.insert(c.piece.center);
      placed_reach = std::max(placed_reach, c.piece.radius);
      placed_pieces.push_back(c.piece);
      placed.push_back(std::move(c.obstacle));
      kept = true;
    }
    if (!kept) throw InputError(failure_text(spec, arena, static_cast<int>(placed.size())));
  }
  return placed;
}

}  // namespace swarmbox
