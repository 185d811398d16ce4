// Polyline simplification for drawing: drops points that lie within a tolerance of the line
// through the points kept, so 10,000 robots x 1200 samples become a draw list sized by what is
// visible, not by the sample count.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "render/geometry.hpp"

namespace swarmbox::render {

/// Indices of the points to keep (always the first and the last), in order. Every dropped
/// point lies within `tolerance` of the straight piece between the kept points around it (the
/// sleeve-fitting algorithm of Zhao & Saalfeld, O(n)). Same units as the points.
std::vector<std::size_t> simplify_polyline(std::span<const Point> points, double tolerance);

}  // namespace swarmbox::render
