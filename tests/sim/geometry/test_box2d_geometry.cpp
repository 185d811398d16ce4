// sim/geometry: polygon predicates and splitting, ray entry, separation, the piece grid and the
// point grid; the scenario's pieces and what validates them (no Box2D needed).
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
  return polygon_area(v);
}

bool convex_ccw(const std::vector<Vector2d>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vector2d e1 = v[(i + 1) % v.size()] - v[i];
    const Vector2d e2 = v[(i + 2) % v.size()] - v[(i + 1) % v.size()];
    if (cross(e1, e2) <= 0) return false;
  }
  return true;
}

TEST(PolygonPredicates, AreaContainmentAndSegmentDistance) {
  const std::vector<Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vector2d> arrow = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};
  EXPECT_DOUBLE_EQ(polygon_area(square), 1.0);
  EXPECT_DOUBLE_EQ(area({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), -1.0);  // clockwise
  EXPECT_DOUBLE_EQ(cross({1, 0}, {0, 1}), 1.0);
  EXPECT_TRUE(polygon_contains(arrow, {1, 1}));
  EXPECT_FALSE(polygon_contains(arrow, {2, 3}));
  EXPECT_DOUBLE_EQ(segment_distance({0, 2}, {-1, 0}, {1, 0}), 2.0);
  EXPECT_DOUBLE_EQ(segment_distance({4, 4}, {-1, 0}, {1, 0}), 5.0);
  EXPECT_DOUBLE_EQ(segment_distance({3, 4}, {0, 0}, {0, 0}), 5.0);  // a point
}

// The loader's polygon checks (once in sim/scenario/obstacle_geometry) are split_polygon's.
TEST(PolygonPredicates, SimpleAndConvexAreWhatSplitPolygonSays) {
  const std::vector<Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vector2d> bowtie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const std::vector<Vector2d> arrow = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};
  const std::vector<Vector2d> repeated = {{0, 0}, {1, 0}, {1, 0}, {0, 1}};
  const std::vector<Vector2d> pinched = {{0, 0}, {2, 0}, {1, 0}, {1, 1}};  // folds back on itself
  EXPECT_TRUE(split_polygon(square).error.empty());
  EXPECT_TRUE(convex_piece_problem(square, "footprint polygon").empty());
  EXPECT_FALSE(split_polygon(bowtie).error.empty());
  EXPECT_TRUE(split_polygon(arrow).error.empty());
  EXPECT_EQ(convex_piece_problem(arrow, "footprint polygon"),
            "expected a convex footprint polygon, got a concave one");
  EXPECT_FALSE(split_polygon(repeated).error.empty());
  EXPECT_FALSE(split_polygon(pinched).error.empty());
  // Box2D takes a footprint vertex for vertex: a vertex on a straight edge is refused.
  EXPECT_NE(convex_piece_problem({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}, "footprint polygon")
                .find("without collinear vertices"),
            std::string::npos);
  EXPECT_NE(convex_piece_problem(bowtie, "footprint polygon")
                .find("expected a footprint polygon whose edges do not cross"),
            std::string::npos);
}

TEST(PolygonPredicates, FlatnessIsRelativeToThePolygonsSize) {
  // The same shape at any (large enough) scale is the same verdict: flatness has no unit.
  for (const double scale : {1e2, 1e3, 1e4}) {
    SCOPED_TRACE(scale);
    const std::vector<Vector2d> sliver = {{0, 0}, {scale, 0}, {0.5 * scale, 1e-6 * scale}};
    const std::vector<Vector2d> thin = {{0, 0}, {scale, 0}, {0.5 * scale, 1e-5 * scale}};
    EXPECT_NE(split_polygon(sliver).error.find("non-zero area"), std::string::npos);
    EXPECT_TRUE(split_polygon(thin).error.empty()) << split_polygon(thin).error;
  }
  // Each piece as well as the whole: a thin notch cut into a large square.
  const std::vector<Vector2d> notched = {{0, 0},   {50, 0},    {50.01, 90}, {50.02, 0},
                                         {100, 0}, {100, 100}, {0, 100}};
  EXPECT_TRUE(split_polygon(notched).error.empty()) << split_polygon(notched).error;
}

TEST(PolygonPredicates, BoxTwoDsAbsoluteLimits) {
  // Vertices Box2D would weld.
  EXPECT_NE(split_polygon({{0, 0}, {0.004, 0}, {0.002, 0.003}}).error.find("shorter than 0.005 m"),
            std::string::npos);
  // A piece Box2D aborts on (b2PolygonShape::Set asserts an area above 1.2e-7 m^2).
  EXPECT_EQ(split_polygon({{0, 0}, {1, 0}, {0.5, 1e-7}}).error,
            "expected a polygon with a non-zero area, got only 5e-08 m^2 for a polygon 1 m across "
            "(at least 1e-06 m^2: Box2D's floats cannot tell thinner from flat)");
  EXPECT_TRUE(split_polygon({{0, 0}, {1, 0}, {0.5, 1e-5}}).error.empty());
  // A vertex a hair above another edge: the edges do not touch, but every split has a sliver.
  EXPECT_NE(split_polygon({{0, 0}, {4, 0}, {4, 4}, {2, 1e-13}, {0, 4}})
                .error.find("got one whose every split has a thinner sliver"),
            std::string::npos);
  EXPECT_TRUE(split_polygon({{0, 0}, {4, 0}, {4, 4}, {2, 0.01}, {0, 4}}).error.empty());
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
  EXPECT_NE(split_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).error.find("self-intersecting"),
            std::string::npos);
  EXPECT_NE(split_polygon({{0, 0}, {1, 0}, {2, 0}}).error.find("non-zero area"), std::string::npos);
  EXPECT_NE(split_polygon({{0, 0}, {1, 0}}).error.find("at least 3"), std::string::npos);
  EXPECT_NE(split_polygon({{0, 0}, {1, 0}, {1, 0.001}, {0, 1}}).error.find("shorter than 0.005 m"),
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
  EXPECT_THROW(check_scenario(scenario), InputError);
  const auto problems = arena_problems(scenario.arena);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "arena.max");
  scenario.arena.max = {2, 2};
  scenario.arena.wall_thickness = 0.001;
  try {
    check_scenario(scenario);
    FAIL() << "no error";
  } catch (const InputError& error) {
    ASSERT_EQ(error.messages().size(), 1u);
    EXPECT_EQ(error.messages()[0].rfind("x.yaml: arena.wall_thickness: expected walls at least "
                                        "0.005 m thick",
                                        0),
              0u)
        << error.messages()[0];
  }
}

// What robots.generate and the start-overlap check ask of a placement (ObstacleIndex asked it
// once): the footprint keeps a margin from every obstacle and wall.
TEST(ScenarioPieces, TellClearPlacementsFromBlockedOnes) {
  Scenario scenario;
  Obstacle box;
  box.shape = ObstacleShape::box;
  box.center = {0, 0};
  box.size = {2, 2};
  scenario.obstacles.push_back(box);
  scenario.arena.enabled = true;
  scenario.arena.min = {-10, -10};
  scenario.arena.max = {10, 10};
  scenario.model.radius = 0.2;
  // robots.generate keeps the centre signed_distance >= radius + margin from each obstacle.
  const auto clear = [&](const Vector2d& p, double margin) {
    return signed_distance(box, p) - scenario.model.radius >= margin;
  };
  EXPECT_TRUE(clear({1.3, 0}, 0.0));
  EXPECT_FALSE(clear({1.3, 0}, 0.2));
  EXPECT_FALSE(clear({1.1, 0}, 0.0));
  EXPECT_TRUE(clear({5, 5}, 1.0));
  // The start check finds the same through the pieces, walls included.
  const auto pieces = scenario_pieces(scenario);
  scenario.poses = {{1.3, 0, 0}, {0, 1.1, 0}, {9.9, 5, 0}, {5, 5, 0}};
  const auto problems = start_overlaps(scenario, pieces);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].path, "robots.poses.1");
  EXPECT_EQ(problems[0].what, "robot 1 overlaps obstacles.0 (box) at the start (0.10 m deep)");
  EXPECT_EQ(problems[1].path, "robots.poses.2");
  EXPECT_EQ(problems[1].what, "robot 2 overlaps the arena's right wall at the start (0.10 m deep)");
}

TEST(ScenarioValidation, CodeBuiltScenariosAreCheckedLikeFiles) {
  Scenario scenario;
  scenario.poses = {{0, 0, 0}, {0.1, 0, 0}};
  scenario.physics = Physics::kinematic;  // kinematic robots may overlap
  EXPECT_TRUE(validate_scenario(scenario).empty());
  scenario.physics = Physics::box2d;
  const auto problems = validate_scenario(scenario);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "robots.poses.0");
  EXPECT_EQ(problems[0].other, "robots.poses.1");
  EXPECT_EQ(problems[0].what, "robots 0 and 1 overlap at the start (distance 0.10 m < 0.40 m)");
  // Shapes come first: a bad obstacle is named whatever the physics, and the overlaps wait.
  Obstacle bowtie;
  bowtie.shape = ObstacleShape::polygon;
  bowtie.vertices = {{5, 5}, {6, 6}, {6, 5}, {5, 6}};
  scenario.obstacles.push_back(bowtie);
  scenario.model.footprint = {{0.1, 0}, {0.1, 0.0}, {0, 0.1}};
  for (const Physics physics : {Physics::kinematic, Physics::box2d}) {
    scenario.physics = physics;
    const auto shapes = validate_scenario(scenario);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[0].path, "robots.model.footprint");
    EXPECT_EQ(shapes[1].path, "obstacles.0.polygon");
  }
}

TEST(ScenarioValidation, StartOverlapsStopListingAfterTwenty) {
  Scenario scenario;
  for (int i = 0; i < 30; ++i) scenario.poses.push_back({0.3 * i, 0, 0});  // each overlaps the next
  const auto problems = start_overlaps(scenario, {});
  ASSERT_EQ(problems.size(), 21u);
  EXPECT_EQ(problems[19].path, "robots.poses.19");
  EXPECT_EQ(problems[20].path, "robots.poses");
  EXPECT_EQ(problems[20].what, "... and 9 more overlaps at the start");
  // Generated robots have no pose of their own in the file: robots.generate is named.
  scenario.generate = GenerateSpec{};
  for (const ScenarioProblem& problem : start_overlaps(scenario, {}))
    EXPECT_EQ(problem.path, "robots.generate");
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

// nearest(), from scratch and from a hint (the graph's rows of the step before, or any k other
// points), against brute force ordered by (distance, index): random points, and a lattice whose
// equal distances test the ties.
TEST(SpatialGrid, KNearestFromScratchAndFromAHintMatchBruteForce) {
  std::mt19937_64 rng(11);
  std::vector<Vector2d> lattice;
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 15; ++y) lattice.emplace_back(0.5 * x, 0.5 * y);
  const std::vector<std::vector<Vector2d>> sets = {random_points(rng, 600, 15.0), lattice};
  for (const std::vector<Vector2d>& points : sets) {
    const int n = static_cast<int>(points.size());
    std::vector<Vector2d> moved = points;  // every point moved a little
    std::normal_distribution<double> step(0.0, 0.05);
    for (Vector2d& p : moved) p += Vector2d(step(rng), step(rng));
    SpatialGrid before, grid;
    before.build(points);
    for (const bool use_moved : {false, true}) {
      const std::vector<Vector2d>& at = use_moved ? moved : points;
      grid.build(at);
      for (const int k : {1, 4, 9}) {
        for (int i = 0; i < n; i += 3) {
          std::vector<int> expected;
          for (int j = 0; j < n; ++j)
            if (j != i) expected.push_back(j);
          std::sort(expected.begin(), expected.end(), [&](int a, int b) {
            const double da = (at[a] - at[i]).squaredNorm(), db = (at[b] - at[i]).squaredNorm();
            return da != db ? da < db : a < b;
          });
          expected.resize(static_cast<std::size_t>(k));
          std::vector<int> plain(static_cast<std::size_t>(k)), hinted(plain), far(plain);
          ASSERT_EQ(grid.nearest(i, k, plain), k);
          EXPECT_EQ(plain, expected) << "i " << i << " k " << k;
          // Hint: the k nearest at the unmoved points (the graph's case) ...
          std::vector<int> hint(static_cast<std::size_t>(k));
          before.nearest(i, k, hint);
          ASSERT_EQ(grid.nearest(i, k, hinted, hint), k);
          EXPECT_EQ(hinted, expected) << "i " << i << " k " << k;
          // ... and k other points anywhere (a poor hint only costs time).
          std::vector<int> others;
          for (int j = (i + 97) % n; static_cast<int>(others.size()) < k; j = (j + 31) % n)
            if (j != i && std::find(others.begin(), others.end(), j) == others.end())
              others.push_back(j);
          ASSERT_EQ(grid.nearest(i, k, far, others), k);
          EXPECT_EQ(far, expected) << "i " << i << " k " << k;
        }
      }
    }
  }
}

// nearest_of_each(points, out), which compares every pair up to kDirectUpTo points, gives the
// grid's answer (build then nearest_of_each) at every size across the threshold: random points,
// and lattices where most nearest distances tie (the lower index wins), also with duplicates.
TEST(SpatialGrid, NearestOfEachDirectForSmallSetsMatchesTheGrid) {
  std::mt19937_64 rng(17);
  int direct_sets = 0;
  for (int n = 0; n <= SpatialGrid::kDirectUpTo + 3; ++n) {
    std::vector<Vector2d> lattice, doubled;
    for (int i = 0; i < n; ++i) lattice.emplace_back(0.5 * (i % 3), 0.5 * (i / 3));
    for (int i = 0; i < n; ++i) doubled.push_back(lattice[static_cast<std::size_t>(i / 2)]);
    for (const std::vector<Vector2d>& points : {random_points(rng, n, 3.0), lattice, doubled}) {
      SpatialGrid reference, direct;
      reference.build(points);
      std::vector<int> expected(static_cast<std::size_t>(n), -7), found(expected);
      reference.nearest_of_each(expected);
      direct.nearest_of_each(points, found);
      ASSERT_EQ(found, expected) << "n " << n;
      if (n >= 2) {
        for (int i = 0; i < n; ++i) {  // and it is the nearest by (distance^2, index)
          const int j = found[static_cast<std::size_t>(i)];
          ASSERT_NE(j, i);
          for (int m = 0; m < n; ++m) {
            if (m == i) continue;
            const double dm = (points[m] - points[i]).squaredNorm();
            const double dj = (points[j] - points[i]).squaredNorm();
            ASSERT_TRUE(dj < dm || (dj == dm && j <= m)) << "n " << n << " i " << i;
          }
        }
      } else if (n == 1) {
        EXPECT_EQ(found[0], -1);
      }
      // Up to the threshold no grid is built (the direct path was taken).
      if (n <= SpatialGrid::kDirectUpTo) {
        EXPECT_EQ(direct.size(), 0);
        ++direct_sets;
      } else {
        EXPECT_EQ(direct.size(), n);
      }
    }
  }
  EXPECT_EQ(direct_sets, 3 * (SpatialGrid::kDirectUpTo + 1));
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
