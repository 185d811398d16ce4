// sim/geometry: polygon splitting, ray entry, separation, the piece grid and the point grid (no
// Box2D needed).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/errors.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/scenario/scenario_geometry.hpp"

namespace swarmbox {
namespace {

using Eigen::Vector2d;

double area(const std::vector<Vector2d>& v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vector2d& a = v[i];
    const Vector2d& b = v[(i + 1) % v.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

bool convex_ccw(const std::vector<Vector2d>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vector2d e1 = v[(i + 1) % v.size()] - v[i];
    const Vector2d e2 = v[(i + 2) % v.size()] - v[(i + 1) % v.size()];
    if (e1.x() * e2.y() - e1.y() * e2.x() <= 0) return false;
  }
  return true;
}

TEST(SplitPolygon, LargeConvexPolygonBecomesAFanOfAtMostEightVertices) {
  std::vector<Vector2d> twenty;
  for (int k = 0; k < 20; ++k)
    twenty.emplace_back(std::cos(2 * std::numbers::pi * k / 20),
                        std::sin(2 * std::numbers::pi * k / 20));
  const PolygonSplit split = split_polygon(twenty);
  ASSERT_TRUE(split.error.empty()) << split.error;
  EXPECT_EQ(split.pieces.size(), 3u);  // 18 triangles of the fan, 6 per piece
  double total = 0.0;
  for (const auto& piece : split.pieces) {
    EXPECT_LE(piece.size(), 8u);
    EXPECT_TRUE(convex_ccw(piece));
    total += area(piece);
  }
  EXPECT_NEAR(total, area(twenty), 1e-12);
}

TEST(SplitPolygon, ClockwiseInputIsReoriented) {
  const PolygonSplit split = split_polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  ASSERT_EQ(split.pieces.size(), 1u);
  EXPECT_TRUE(convex_ccw(split.pieces[0]));
}

TEST(SplitPolygon, NonConvexPolygonIsEarClippedIntoTriangles) {
  const std::vector<Vector2d> l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const PolygonSplit split = split_polygon(l_shape);
  ASSERT_TRUE(split.error.empty()) << split.error;
  EXPECT_EQ(split.pieces.size(), 4u);
  double total = 0.0;
  for (const auto& piece : split.pieces) {
    EXPECT_TRUE(convex_ccw(piece));
    total += area(piece);
  }
  EXPECT_NEAR(total, 3.0, 1e-12);
}

TEST(SplitPolygon, RejectsSelfIntersectingAndDegeneratePolygons) {
  EXPECT_NE(split_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).error.find("not simple"),
            std::string::npos);
  EXPECT_NE(split_polygon({{0, 0}, {1, 0}, {2, 0}}).error.find("no area"), std::string::npos);
  EXPECT_NE(split_polygon({{0, 0}, {1, 0}}).error.find("at least 3"), std::string::npos);
  EXPECT_NE(split_polygon({{0, 0}, {1, 0}, {1, 0.001}, {0, 1}}).error.find("closer than"),
            std::string::npos);
}

TEST(SplitPolygon, CollinearVerticesAreDropped) {
  const PolygonSplit split = split_polygon({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}});
  ASSERT_EQ(split.pieces.size(), 1u);
  EXPECT_EQ(split.pieces[0].size(), 4u);
}

TEST(RayEntry, CircleAndPolygonDistancesAreAnalytic) {
  const ConvexPiece circle = make_circle_piece({3, 0}, 1);
  EXPECT_NEAR(*ray_entry_distance(circle, {0, 0}, {1, 0}, 10), 2.0, 1e-12);
  EXPECT_FALSE(ray_entry_distance(circle, {0, 0}, {1, 0}, 1.9));  // beyond max distance
  EXPECT_FALSE(ray_entry_distance(circle, {0, 0}, {0, 1}, 10));   // misses
  EXPECT_FALSE(ray_entry_distance(circle, {3, 0}, {1, 0}, 10));   // starts inside
  const ConvexPiece square = make_polygon_piece({{1, -1}, {3, -1}, {3, 1}, {1, 1}});
  EXPECT_NEAR(*ray_entry_distance(square, {0, 0}, {1, 0}, 10), 1.0, 1e-12);
  const Vector2d diagonal = Vector2d(1, 0.5).normalized();
  EXPECT_NEAR(*ray_entry_distance(square, {0, 0}, diagonal, 10), std::hypot(1.0, 0.5), 1e-12);
  EXPECT_FALSE(ray_entry_distance(square, {0, 0}, {-1, 0}, 10));
  EXPECT_FALSE(ray_entry_distance(square, {2, 0}, {1, 0}, 10));
}

TEST(Separation, SignTellsApartFromOverlapping) {
  const ConvexPiece a = make_circle_piece({0, 0}, 0.2);
  EXPECT_NEAR(separation(a, make_circle_piece({1, 0}, 0.2)), 0.6, 1e-12);
  const ConvexPiece square = make_polygon_piece({{0.5, -1}, {1.5, -1}, {1.5, 1}, {0.5, 1}});
  EXPECT_NEAR(separation(a, square), 0.3, 1e-12);
  EXPECT_LT(separation(make_circle_piece({0.6, 0}, 0.2), square), 0);
  const ConvexPiece other = make_polygon_piece({{1.4, 0}, {2, 0}, {2, 1}, {1.4, 1}});
  EXPECT_LT(separation(square, other), 0);
  const ConvexPiece far = make_polygon_piece({{2.5, 0}, {3, 0}, {3, 1}, {2.5, 1}});
  EXPECT_NEAR(separation(square, far), 1.0, 1e-12);
}

TEST(PieceGrid, QueryFindsExactlyTheOverlappingBoxes) {
  std::vector<ConvexPiece> pieces;
  for (int i = 0; i < 50; ++i) pieces.push_back(make_circle_piece({1.0 * i, 0.5 * i}, 0.3));
  pieces.push_back(make_polygon_piece({{-5, -5}, {60, -5}, {60, -4}, {-5, -4}}));  // a long wall
  const PieceGrid grid(pieces, 2.0);
  for (double x = -6; x < 62; x += 1.7)
    for (double y = -6; y < 30; y += 1.3) {
      const Aabb box{{x, y}, {x + 1.1, y + 0.9}};
      std::vector<int> found;
      grid.query(box, found);
      std::vector<int> expected;
      for (int i = 0; i < static_cast<int>(pieces.size()); ++i)
        if (pieces[static_cast<std::size_t>(i)].bounds.overlaps(box)) expected.push_back(i);
      ASSERT_EQ(found, expected) << x << ", " << y;
    }
}

TEST(ScenarioPieces, ArenaWallsSurroundTheArena) {
  Scenario scenario;
  scenario.arena.enabled = true;
  scenario.arena.min = {-1, -2};
  scenario.arena.max = {3, 4};
  scenario.arena.wall_thickness = 0.5;
  const auto pieces = scenario_pieces(scenario);
  ASSERT_EQ(pieces.size(), 4u);
  EXPECT_EQ(pieces[0].wall, Wall::bottom);
  EXPECT_NEAR(pieces[0].bounds.max.y(), -2.0, 1e-12);
  EXPECT_NEAR(pieces[1].bounds.min.y(), 4.0, 1e-12);
  EXPECT_NEAR(pieces[2].bounds.max.x(), -1.0, 1e-12);
  EXPECT_NEAR(pieces[3].bounds.min.x(), 3.0, 1e-12);
  EXPECT_NEAR(pieces[3].bounds.max.x(), 3.5, 1e-12);
}

TEST(ScenarioPieces, BadArenaIsAnInputError) {
  Scenario scenario;
  scenario.source = "x.yaml";
  scenario.arena.enabled = true;
  scenario.arena.min = {1, 1};
  scenario.arena.max = {0, 2};
  EXPECT_THROW(scenario_pieces(scenario), InputError);
}

TEST(ObstacleIndex, TellsClearPlacementsFromBlockedOnes) {
  Scenario scenario;
  Obstacle box;
  box.shape = ObstacleShape::box;
  box.center = {0, 0};
  box.size = {2, 2};
  scenario.obstacles.push_back(box);
  scenario.arena.enabled = true;
  scenario.arena.min = {-10, -10};
  scenario.arena.max = {10, 10};
  const ObstacleIndex index(scenario_pieces(scenario));
  EXPECT_TRUE(index.is_clear(make_circle_piece({1.3, 0}, 0.2)));
  EXPECT_FALSE(index.is_clear(make_circle_piece({1.3, 0}, 0.2), 0.2));
  EXPECT_FALSE(index.is_clear(make_circle_piece({1.1, 0}, 0.2)));
  EXPECT_FALSE(index.is_clear(make_circle_piece({9.9, 5}, 0.2)));  // in the right wall
  EXPECT_TRUE(index.is_clear(make_circle_piece({5, 5}, 0.2), 1.0));
}

// ---------------------------------------------------------------------------------------------
// SpatialGrid: the one point grid (robots every step, start poses, generated placements).

std::vector<Vector2d> random_points(std::mt19937_64& rng, int n, double half) {
  std::uniform_real_distribution<double> coordinate(-half, half);
  std::vector<Vector2d> points;
  for (int i = 0; i < n; ++i) points.emplace_back(coordinate(rng), coordinate(rng));
  return points;
}

TEST(SpatialGrid, WithinAndNearMatchBruteForceInIndexOrderPerCell) {
  std::mt19937_64 rng(5);
  const auto points = random_points(rng, 500, 20.0);
  SpatialGrid grid;
  grid.build(points);
  ASSERT_EQ(grid.size(), 500);
  for (const double radius : {0.3, 1.0, 4.0}) {
    for (int i = 0; i < 500; i += 7) {
      std::vector<int> found, expected;
      grid.for_each_within(i, radius, [&](int j) { found.push_back(j); });
      for (int j = 0; j < 500; ++j)
        if (j != i && (points[j] - points[i]).squaredNorm() <= radius * radius)
          expected.push_back(j);
      std::vector<int> sorted = found;
      std::sort(sorted.begin(), sorted.end());
      ASSERT_EQ(sorted, expected) << i;
    }
    // Any point, also far outside the points' box.
    for (const Vector2d& p : random_points(rng, 50, 30.0)) {
      std::vector<int> found, expected;
      grid.for_each_near(p, radius, [&](int j) { found.push_back(j); });
      for (int j = 0; j < 500; ++j)
        if ((points[j] - p).squaredNorm() <= radius * radius) expected.push_back(j);
      std::sort(found.begin(), found.end());
      ASSERT_EQ(found, expected);
    }
  }
}

TEST(SpatialGrid, InsertedPointsAreFoundAsBuiltOnesAre) {
  std::mt19937_64 rng(9);
  const auto points = random_points(rng, 400, 10.0);
  SpatialGrid inserted, built;
  inserted.start({-5, -5}, {5, 5}, 0.5, 4 * 400 + 16);  // some points lie outside [min, max]
  for (int i = 0; i < 400; ++i) ASSERT_EQ(inserted.insert(points[i]), i);
  built.build(points);
  for (const Vector2d& p : random_points(rng, 100, 12.0)) {
    std::vector<int> a, b;
    inserted.for_each_near(p, 0.8, [&](int j) { a.push_back(j); });
    built.for_each_near(p, 0.8, [&](int j) { b.push_back(j); });
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b);
  }
  // A huge extent with a small cell is capped at about max_cells cells.
  SpatialGrid sparse;
  sparse.start({-1e6, -1e6}, {1e6, 1e6}, 1e-3, 100);
  EXPECT_GE(sparse.cell_size(), 2e6 / 10);
  sparse.insert({0, 0});
  int seen = 0;
  sparse.for_each_near({0.5, 0}, 1.0, [&](int) { ++seen; });
  EXPECT_EQ(seen, 1);
}

}  // namespace
}  // namespace swarmbox
