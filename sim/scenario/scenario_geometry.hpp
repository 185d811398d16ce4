// The scenario's obstacles, arena walls and robot footprints as sim/geometry's convex pieces, the
// names those pieces go by in messages, and the validation of what a backend would build from
// them: the loader runs it on every file (with file:line:col), tests and benches that build a
// Scenario in code call validate_scenario / check_scenario, and the Box2D world only asserts it.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/geometry/geometry.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// One problem of a scenario: the key path of the value at fault, as the file spells it
/// ("robots.poses.3", "obstacles.2.polygon", "robots.model.footprint"), and what is wrong.
struct ScenarioProblem {
  std::string path;
  std::string what;
  /// The other value involved, if any ("robots.poses.7" for "robots 3 and 7 overlap"): when
  /// only that one came from a `--set`, the loader names that override instead.
  std::string other = {};
};

/// Where robot `robot` came from in the file: robots.poses.<k> / robots.generate, or with groups
/// robots.groups.<g>.poses.<k> / robots.groups.<g>.generate.
std::string robot_path(const Scenario& scenario, int robot);

/// Human name of an obstacle for messages, e.g. "obstacles.2 (box)".
std::string describe_obstacle(const Scenario& scenario, int obstacle);
/// Human name of a piece's origin: an obstacle or "the arena's left wall".
std::string describe_piece(const Scenario& scenario, const ConvexPiece& piece);

/// Signed distance from `point` to the obstacle's boundary: > 0 outside, < 0 inside, m.
double signed_distance(const Obstacle& obstacle, const Eigen::Vector2d& point);

/// What keeps the robot model from being built (sizes, masses, forces not finite and > 0; a
/// footprint that is not one convex piece of 3 to 8 vertices), paths under `at` (robots.model,
/// or robots.groups.<g>.model).
std::vector<ScenarioProblem> model_problems(const RobotModel& model,
                                            const std::string& at = "robots.model");
/// What keeps obstacle `index` from being built into convex pieces (split_polygon's reasons,
/// a box side under 5 mm, ...), with paths under obstacles.<index>; empty when it can be.
std::vector<ScenarioProblem> obstacle_problems(const Obstacle& obstacle, int index);
/// What keeps the arena walls from being built (max not above min, walls thinner than 5 mm).
std::vector<ScenarioProblem> arena_problems(const ArenaSpec& arena);
/// model_problems (of every group's model too) + obstacle_problems of every obstacle +
/// arena_problems: everything a backend or the ray sensor would refuse to build, whatever the
/// physics.
std::vector<ScenarioProblem> shape_problems(const Scenario& scenario);

/// Every obstacle and (if enabled) arena wall of the scenario as convex pieces, in scenario order
/// (obstacles first, then the walls bottom, top, left, right). The scenario must be free of
/// shape_problems (asserted; an obstacle that cannot be built is left out).
std::vector<ConvexPiece> scenario_pieces(const Scenario& scenario);

/// The robot footprint (circle of model.radius, or model.footprint) placed at a pose.
ConvexPiece robot_footprint(const RobotModel& model, const Pose& pose);

/// Every robot whose start footprint overlaps another robot, an obstacle piece or a wall, or
/// whose centre lies outside the arena, in robot order, each at the robot's path
/// ("robots.poses.3", or "robots.generate" for generated robots; robots.groups.<g>.poses.<k> or
/// robots.groups.<g>.generate with groups), each robot with its own model: "robots 3 and 7
/// overlap at the start (distance 0.31 m < 0.40 m)". At most 20, then one "... and N more" at
/// robots.poses. Uses SpatialGrid and PieceGrid: O(n) for n robots.
std::vector<ScenarioProblem> start_overlaps(const Scenario& scenario,
                                            const std::vector<ConvexPiece>& pieces);

/// shape_problems, then (for physics: box2d, when the shapes are fine) start_overlaps: what the
/// loader checks beyond each key's own limits. Empty for every scenario the loader returns.
std::vector<ScenarioProblem> validate_scenario(const Scenario& scenario);

/// Throws InputError with one line per problem of validate_scenario, "path: what" (prefixed by
/// "source: " when the scenario came from a file). For scenarios built in code.
void check_scenario(const Scenario& scenario);

}  // namespace swarmbox
