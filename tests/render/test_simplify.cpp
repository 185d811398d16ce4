#include "render/simplify.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace swarmbox::render {
namespace {

double distance_to_segment(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// Largest distance of any input point from the simplified polyline around it.
double worst_deviation(const std::vector<Point>& points, const std::vector<std::size_t>& kept) {
  double worst = 0.0;
  for (std::size_t piece = 0; piece + 1 < kept.size(); ++piece)
    for (std::size_t k = kept[piece]; k <= kept[piece + 1]; ++k)
      worst = std::max(
          worst, distance_to_segment(points[k], points[kept[piece]], points[kept[piece + 1]]));
  return worst;
}

TEST(Simplify, AStraightLineKeepsOnlyItsEnds) {
  std::vector<Point> line;
  for (int k = 0; k <= 1000; ++k) line.push_back({0.1 * k, 0.05 * k});
  EXPECT_EQ(simplify_polyline(line, 0.25), (std::vector<std::size_t>{0, 1000}));
}

TEST(Simplify, ACircleStaysWithinTheTolerance) {
  std::vector<Point> circle;
  for (int k = 0; k <= 2000; ++k) {
    const double a = 2 * std::numbers::pi * k / 2000;
    circle.push_back({100 * std::cos(a), 100 * std::sin(a)});
  }
  const std::vector<std::size_t> kept = simplify_polyline(circle, 0.25);
  EXPECT_LT(kept.size(), 200u);  // far fewer than 2001
  EXPECT_GT(kept.size(), 20u);
  EXPECT_LE(worst_deviation(circle, kept), 0.25 + 1e-9);
}

TEST(Simplify, ATurnBackAlongTheSameLineIsNotCutShort) {
  std::vector<Point> there_and_back;
  for (int k = 0; k <= 100; ++k) there_and_back.push_back({0.1 * k, 0.0});
  for (int k = 99; k >= 50; --k) there_and_back.push_back({0.1 * k, 0.0});
  const std::vector<std::size_t> kept = simplify_polyline(there_and_back, 0.25);
  double farthest = 0.0;
  for (std::size_t k : kept) farthest = std::max(farthest, there_and_back[k].x);
  EXPECT_NEAR(farthest, 10.0, 0.25);
  EXPECT_EQ(kept.back(), there_and_back.size() - 1);
}

TEST(Simplify, ShortInputsAreKept) {
  EXPECT_TRUE(simplify_polyline({}, 1.0).empty());
  const std::vector<Point> one{{1, 1}};
  EXPECT_EQ(simplify_polyline(one, 1.0), (std::vector<std::size_t>{0}));
  const std::vector<Point> two{{1, 1}, {1, 1}};
  EXPECT_EQ(simplify_polyline(two, 1.0), (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace swarmbox::render
