// Plain 2-D geometry of obstacles and polygons, in doubles (no Box2D): used to validate scenario
// files and to keep generated robots clear of obstacles.
#pragma once

#include <span>

#include <Eigen/Core>

#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// Signed distance from `point` to the obstacle's boundary: > 0 outside, < 0 inside, m.
double signed_distance(const Obstacle& obstacle, const Eigen::Vector2d& point);

/// Shoelace area: > 0 for counter-clockwise vertices, m^2.
double polygon_signed_area(std::span<const Eigen::Vector2d> vertices);

/// True when no two edges of the closed polygon cross or touch, other than neighbours at their
/// shared vertex (a "simple" polygon; repeated vertices are not simple).
bool polygon_is_simple(std::span<const Eigen::Vector2d> vertices);

/// True when every turn goes the same way (collinear vertices allowed). Assumes a simple polygon.
bool polygon_is_convex(std::span<const Eigen::Vector2d> vertices);

/// Even-odd point-in-polygon test.
bool polygon_contains(std::span<const Eigen::Vector2d> vertices, const Eigen::Vector2d& point);

}  // namespace swarmbox
