// obstacles: - generate: {...}: a seeded field of random circles, boxes and convex polygons,
// expanded at load like robots.generate. A pure function of its inputs: draw n of entry k is
// random_uniform(seed, k, RandomPurpose::obstacle_field, n), so the same file and seed give the
// same field whatever the thread count or the rest of the run, and `--seeds` changes it.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/geometry/geometry.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// Places spec.count obstacles by rejection sampling. Each candidate draws its kind (uniform
/// over spec.kinds), its size s (uniform in [size_min, size_max]), its centre (uniform in the
/// region) and its angle (uniform in [-pi, pi)):
/// - circle: diameter s;
/// - box: sides s and a second size drawn the same way, turned by the angle;
/// - polygon: 5 to 7 vertices on the circle of diameter s, at evenly spaced angles each jittered
///   by up to a quarter of the spacing (so convex, with circumscribed diameter s).
/// A candidate is kept when its gap (sim/geometry's separation, a lower bound of the true gap)
/// to every robot footprint of `robots` (robot_footprint at each start pose) is >=
/// spec.clearance, to every obstacle of `existing` and every one placed before it is >=
/// spec.spacing, and (with an arena) it lies inside the arena. After kFieldAttemptsPerObstacle
/// rejected candidates in a row it gives up and throws InputError (one message, no file
/// position): "could not place 40 obstacles of 0.4 to 2.5 m in region [...] with clearance 1 m
/// and spacing 0.5 m (placed 17); lower count or enlarge the region". `existing` must be free of
/// shape_problems.
std::vector<Obstacle> generate_obstacle_field(const ObstacleFieldSpec& spec,
                                              const std::vector<Obstacle>& existing,
                                              const std::vector<ConvexPiece>& robots,
                                              const ArenaSpec& arena, std::uint64_t seed);

/// Rejected candidates in a row before generate_obstacle_field gives up.
inline constexpr int kFieldAttemptsPerObstacle = 2000;

/// Uniform draws one candidate uses (its draw counters are attempt * kFieldDrawsPerCandidate + j).
inline constexpr std::uint64_t kFieldDrawsPerCandidate = 16;

}  // namespace swarmbox
