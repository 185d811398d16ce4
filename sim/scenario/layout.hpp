// robots.generate: seeded placement of many robots (random_disk | grid | circle), clear of each
// other, of the obstacles and inside the arena. A pure function of its inputs: the same spec and
// seed give the same poses, draws come from the counter-based stream RandomPurpose::layout.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// The circle around the robot's origin that holds its footprint (its radius, or the farthest
/// footprint vertex when that is farther), m.
double robot_bounding_radius(const RobotModel& model);

/// Centre distance generated robots keep: max(min_spacing, 2 x robot_bounding_radius), m, so
/// generated robots never start overlapping.
double effective_spacing(const GenerateSpec& spec, const RobotModel& model);

/// A robot already placed (of another robots.groups entry) that generated robots keep clear of.
struct PlacedRobot {
  Eigen::Vector2d position{0.0, 0.0};  ///< m
  double radius = 0.0;                 ///< its robot_bounding_radius, m
  int id = 0;                          ///< its robot id, for messages
};

/// Places spec.count robots:
/// - random_disk: uniform in the disk (center, radius), rejection sampling with at most
///   kLayoutAttemptsPerRobot draws per robot; heading uniform in [-pi, pi) unless given;
/// - grid: a square grid centred at `center`, ceil(sqrt(count)) points a side, pitch =
///   max(spacing, 2 radius / (side - 1)) (so it fills the square of half-width `radius` when the
///   spacing allows); points blocked by obstacles or the arena are skipped and the grid grows
///   (and if that is not enough, the grid is packed at the spacing itself); the `count` free
///   points nearest the centre are used, in row-major order; heading 0 unless given;
/// - circle: evenly spaced on the circle, robot k at angle 2 pi k / count; heading outward unless
///   given.
/// Every robot's footprint circle stays clear of every obstacle and inside the arena (if any),
/// and at least max(min_spacing, r + r_other) from each of `others` (each pair's own radii).
/// Robot k's draws use robot id first_robot + k, so two groups never share a random stream.
/// Throws InputError (one message, no file position) when the robots do not fit, e.g.
/// "cannot place 500 robots with min_spacing 1 in radius 5 ...".
std::vector<Pose> generate_poses(const GenerateSpec& spec, const RobotModel& model,
                                 const std::vector<Obstacle>& obstacles, const ArenaSpec& arena,
                                 std::uint64_t seed, std::span<const PlacedRobot> others = {},
                                 int first_robot = 0);

/// Draws per robot before random_disk gives up.
inline constexpr int kLayoutAttemptsPerRobot = 2000;

}  // namespace swarmbox
