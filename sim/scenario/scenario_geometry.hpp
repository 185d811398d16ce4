// The scenario's obstacles, arena walls and robot footprints as convex pieces (sim/geometry), the
// names those pieces go by in messages, and the start-overlap check.
#pragma once

#include <string>
#include <vector>

#include "sim/geometry/geometry.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// Human name of an obstacle for error messages, e.g. "obstacles[2] (box)".
std::string describe_obstacle(const Scenario& scenario, int obstacle);
/// Human name of a piece's origin: an obstacle or "the arena's left wall".
std::string describe_piece(const Scenario& scenario, const ConvexPiece& piece);

/// Every obstacle and (if enabled) arena wall of the scenario as convex pieces, in scenario order
/// (obstacles first, then the walls bottom, top, left, right). Throws InputError naming each bad
/// obstacle (non-positive sizes, fewer than 3 vertices, a self-intersecting polygon, ...).
std::vector<ConvexPiece> scenario_pieces(const Scenario& scenario);

/// The robot footprint (circle of model.radius, or model.footprint) placed at a pose.
ConvexPiece robot_footprint(const RobotModel& model, const Pose& pose);

/// Every robot whose start footprint overlaps another robot, an obstacle piece or a wall, or
/// whose centre lies outside the arena, one line each ("robots 3 and 7 overlap at the start
/// (distance 0.31 m < 0.40 m)"), in robot order. Uses a uniform grid: O(n) for n robots.
std::vector<std::string> start_overlaps(const Scenario& scenario,
                                        const std::vector<ConvexPiece>& pieces);

}  // namespace swarmbox
