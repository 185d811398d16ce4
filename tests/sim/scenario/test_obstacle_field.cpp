// obstacles: - generate: {...}: seeded obstacle fields expanded at load. Determinism, the
// geometry each field keeps (checked here with exact distances, not the generator's own test),
// bad input located at its key, and the expanded field written to scenario.yaml.
#include "sim/scenario/obstacle_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/errors.hpp"
#include "sim/geometry/geometry.hpp"
#include "sim/scenario/scenario_geometry.hpp"
#include "sim/scenario/scenario_yaml.hpp"
#include "tests/sim/scenario/scenario_errors.hpp"

namespace swarmbox {
namespace {

using Eigen::Vector2d;

using testing::errors_of;
using testing::joined;

void expect_single_error(const std::string& text, const std::string& prefix) {
  const auto messages = errors_of(text);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0].substr(0, prefix.size()), prefix) << messages[0];
}

/// A 4-robot square at the origin (robot radius 0.2) and a field in front of it.
std::string course(const std::string& generate, const std::string& extra_obstacles = "",
                   const std::string& head = "") {
  return head + R"(physics: kinematic
robots:
  poses: [[0, 0, 0], [2, 0, 0], [0, 2, 0], [2, 2, 0]]
obstacles:
)" + extra_obstacles +
         "  - generate: " + generate + "\n";
}

bool same(const Obstacle& a, const Obstacle& b) {
  return a.shape == b.shape && a.center == b.center && a.radius == b.radius && a.size == b.size &&
         a.angle == b.angle && a.vertices == b.vertices;
}

bool same(const std::vector<Obstacle>& a, const std::vector<Obstacle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!same(a[k], b[k])) return false;
  return true;
}

/// An obstacle as a circle (radius > 0) or a convex polygon (vertices).
struct Shape {
  Vector2d center{0.0, 0.0};
  double radius = 0.0;
  std::vector<Vector2d> vertices;
  Obstacle obstacle;
};

Shape shape_of(const Obstacle& o) {
  Shape s;
  s.obstacle = o;
  if (o.shape == ObstacleShape::circle) {
    s.center = o.center;
    s.radius = o.radius;
  } else if (o.shape == ObstacleShape::box) {
    s.vertices = box_corners(o.center, o.size, o.angle);
  } else {
    s.vertices = o.vertices;
  }
  return s;
}

bool segments_cross(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

/// Exact gap between two obstacles (circle or convex polygon), m; negative when they overlap.
double gap(const Shape& a, const Shape& b) {
  if (a.vertices.empty() && b.vertices.empty())
    return (a.center - b.center).norm() - a.radius - b.radius;
  if (a.vertices.empty()) return signed_distance(b.obstacle, a.center) - a.radius;
  if (b.vertices.empty()) return signed_distance(a.obstacle, b.center) - b.radius;
  // Two convex polygons: apart, their nearest points include a vertex of one of them.
  double nearest = std::numeric_limits<double>::infinity();
  for (const Vector2d& v : a.vertices) nearest = std::min(nearest, signed_distance(b.obstacle, v));
  for (const Vector2d& v : b.vertices) nearest = std::min(nearest, signed_distance(a.obstacle, v));
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    for (std::size_t j = 0; j < b.vertices.size(); ++j)
      if (segments_cross(a.vertices[i], a.vertices[(i + 1) % a.vertices.size()], b.vertices[j],
                         b.vertices[(j + 1) % b.vertices.size()]))
        return -1.0;
  return nearest;
}

TEST(ObstacleField, SameSeedSameFieldOtherSeedsOther) {
  const std::string text = course("{count: 5, size: [0.4, 2.5], region: [4, -3, 14, 5]}");
  const Scenario a = load_scenario_text(text, "a.yaml");
  const Scenario b = load_scenario_text(text, "b.yaml");
  ASSERT_EQ(a.obstacles.size(), 5u);
  EXPECT_TRUE(same(a.obstacles, b.obstacles));
  EXPECT_TRUE(depends_on_seed(a));
  // --seeds runs each seed as --set seed=S: every seed its own field.
  std::vector<std::vector<Obstacle>> fields{a.obstacles};
  for (int seed = 2; seed <= 6; ++seed) {
    const Scenario other = load_scenario_text(text, "a.yaml", {{"seed", std::to_string(seed)}});
    ASSERT_EQ(other.obstacles.size(), 5u);
    for (const auto& earlier : fields) EXPECT_FALSE(same(other.obstacles, earlier)) << seed;
    fields.push_back(other.obstacles);
  }
}

TEST(ObstacleField, AFieldDoesNotShiftOtherRandomDraws) {
  // robots.generate random_disk draws from its own stream: the poses are the same with and
  // without a field (which is placed around them).
  const std::string robots = R"(physics: kinematic
seed: 7
robots:
  generate: {count: 12, layout: random_disk, radius: 3}
)";
  const Scenario without = load_scenario_text(robots, "t.yaml");
  const Scenario with = load_scenario_text(
      robots + "obstacles:\n  - generate: {count: 6, region: [5, -5, 15, 5]}\n", "t.yaml");
  ASSERT_EQ(with.poses.size(), without.poses.size());
  for (std::size_t k = 0; k < with.poses.size(); ++k) {
    EXPECT_EQ(with.poses[k].x, without.poses[k].x);
    EXPECT_EQ(with.poses[k].y, without.poses[k].y);
    EXPECT_EQ(with.poses[k].theta, without.poses[k].theta);
  }
  EXPECT_EQ(with.obstacles.size(), 6u);
}

TEST(ObstacleField, KeepsClearanceSpacingRegionAndSizes) {
  // Dense enough that rejection has work to do; an explicit box sits in the region too.
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const Scenario s = load_scenario_text(
        course("{count: 25, size: [0.4, 2.5], region: [-4, -4, 10, 10], clearance: 1.2, "
               "spacing: 0.7}",
               "  - {box: {center: [6, 6], size: [2, 1], angle: 0.3}}\n",
               "seed: " + std::to_string(seed) + "\n"),
        "t.yaml");
    ASSERT_EQ(s.obstacles.size(), 26u);
    ASSERT_EQ(s.obstacle_fields.size(), 1u);
    EXPECT_EQ(s.obstacle_fields[0].first, 1);
    EXPECT_EQ(s.obstacles[0].shape, ObstacleShape::box);  // the explicit one stays first
    EXPECT_EQ(s.obstacles[0].center, Vector2d(6, 6));
    std::vector<Shape> shapes;
    for (const Obstacle& o : s.obstacles) shapes.push_back(shape_of(o));
    int kinds[3] = {0, 0, 0};
    for (std::size_t i = 1; i < s.obstacles.size(); ++i) {
      const Obstacle& o = s.obstacles[i];
      ++kinds[static_cast<int>(o.shape)];
      // Gap to every robot's footprint (circles of radius 0.2).
      for (const Pose& p : s.poses)
        EXPECT_GE(signed_distance(o, Vector2d(p.x, p.y)) - s.model.radius, 1.2) << i;
      // Gap to every other obstacle, explicit or generated.
      for (std::size_t j = 0; j < s.obstacles.size(); ++j)
        if (j != i) {
          EXPECT_GE(gap(shapes[i], shapes[j]), 0.7) << i << " " << j;
        }
      // Size and region.
      if (o.shape == ObstacleShape::circle) {
        EXPECT_GE(2 * o.radius, 0.4);
        EXPECT_LE(2 * o.radius, 2.5);
      } else if (o.shape == ObstacleShape::box) {
        EXPECT_GE(o.size.minCoeff(), 0.4);
        EXPECT_LE(o.size.maxCoeff(), 2.5);
      } else {
        ASSERT_GE(o.vertices.size(), 5u);
        ASSERT_LE(o.vertices.size(), 7u);
        double widest = 0;
        for (const Vector2d& u : o.vertices)
          for (const Vector2d& v : o.vertices) widest = std::max(widest, (u - v).norm());
        EXPECT_LE(widest, 2.5 + 1e-9);
        // Vertices on a circle of diameter >= 0.4 with gaps under 180 deg: some vertex lies
        // 90 to 270 deg from the first, a chord of at least sin(45 deg) times the diameter.
        EXPECT_GE(widest, 0.4 * std::sqrt(0.5));
        // Convex, counter-clockwise.
        const std::size_t n = o.vertices.size();
        for (std::size_t k = 0; k < n; ++k)
          EXPECT_GT(cross(o.vertices[(k + 1) % n] - o.vertices[k],
                          o.vertices[(k + 2) % n] - o.vertices[(k + 1) % n]),
                    0.0);
      }
      if (o.shape != ObstacleShape::polygon) {
        EXPECT_GE(o.center.x(), -4);
        EXPECT_LE(o.center.x(), 10);
        EXPECT_GE(o.center.y(), -4);
        EXPECT_LE(o.center.y(), 10);
      }
    }
    // All three kinds are drawn by default.
    EXPECT_GT(kinds[0], 0);
    EXPECT_GT(kinds[1], 0);
    EXPECT_GT(kinds[2], 0);
  }
}

TEST(ObstacleField, KindsRestrictTheShapesAndArenaHoldsThem) {
  const Scenario s = load_scenario_text(
      course("{count: 12, kinds: [box], size: [1, 2], region: [-6, -6, 8, 8], spacing: 0}", "",
             "arena: {min: [-6, -6], max: [8, 8]}\n"),
      "t.yaml");
  ASSERT_EQ(s.obstacles.size(), 12u);
  for (const Obstacle& o : s.obstacles) {
    EXPECT_EQ(o.shape, ObstacleShape::box);
    for (const Vector2d& c : box_corners(o.center, o.size, o.angle)) {
      EXPECT_GE(c.minCoeff(), -6);
      EXPECT_LE(c.maxCoeff(), 8);
    }
  }
}

TEST(ObstacleField, SeveralEntriesKeepFileOrderAndSpacingAcrossEntries) {
  const Scenario s = load_scenario_text(R"(physics: kinematic
robots:
  poses: [[0, 0, 0], [2, 0, 0]]
obstacles:
  - generate: {count: 3, kinds: [circle], region: [4, -4, 10, 4]}
  - {circle: {center: [-5, 0], radius: 0.5}}
  - generate: {count: 4, kinds: [polygon], region: [4, -4, 10, 4], spacing: 0.3}
)",
                                        "t.yaml");
  ASSERT_EQ(s.obstacles.size(), 8u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(s.obstacles[k].shape, ObstacleShape::circle);
  EXPECT_EQ(s.obstacles[3].center, Vector2d(-5, 0));
  for (int k = 4; k < 8; ++k) EXPECT_EQ(s.obstacles[k].shape, ObstacleShape::polygon);
  ASSERT_EQ(s.obstacle_fields.size(), 2u);
  EXPECT_EQ(s.obstacle_fields[0].entry, 0);
  EXPECT_EQ(s.obstacle_fields[0].first, 0);
  EXPECT_EQ(s.obstacle_fields[1].entry, 2);
  EXPECT_EQ(s.obstacle_fields[1].first, 4);
  for (int i = 4; i < 8; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_GE(gap(shape_of(s.obstacles[i]), shape_of(s.obstacles[j])), 0.3) << i << " " << j;
}

TEST(ObstacleField, ImpossibleRequestsNameTheKey) {
  // Too dense: 40 obstacles of at least 0.4 m with 0.5 m gaps do not fit in 3 m x 3 m.
  const auto messages = errors_of(course("{count: 40, region: [5, 5, 8, 8]}",
                                         "  - {circle: {center: [-5, 0], radius: 0.5}}\n"));
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  const std::string prefix =
      "test.yaml:6:15: obstacles.1.generate: could not place 40 obstacles of 0.4 to 2.5 m in "
      "region [5, 5, 8, 8] with clearance 1 m and spacing 0.5 m (placed ";
  EXPECT_EQ(messages[0].substr(0, prefix.size()), prefix) << messages[0];
  EXPECT_TRUE(messages[0].ends_with("); lower count or enlarge the region")) << messages[0];
  // No room: the region lies within the clearance of the robots.
  expect_single_error(course("{count: 1, region: [0, 0, 2, 2], clearance: 1}"),
                      "test.yaml:5:15: obstacles.0.generate: could not place 1 obstacles of 0.4 "
                      "to 2.5 m in region [0, 0, 2, 2] with clearance 1 m and spacing 0.5 m "
                      "(placed 0)");
}

TEST(ObstacleField, ARegionOutsideTheArenaCannotBeFilled) {
  expect_single_error(
      course("{count: 2, region: [20, 20, 30, 30]}", "", "arena: {min: [-5, -5], max: [10, 10]}\n"),
      "test.yaml:6:15: obstacles.0.generate: could not place 2 obstacles of 0.4 "
      "to 2.5 m in region [20, 20, 30, 30] with clearance 1 m and spacing 0.5 m "
      "inside the arena [-5, -5] to [10, 10] (placed 0)");
}

TEST(ObstacleField, BadKeysAreLocatedWithHints) {
  expect_single_error(course("{count: 3, region: [4, -3, 14, 5], spacng: 1}"),
                      "test.yaml:5:50: obstacles.0.generate.spacng: unknown key, did you mean "
                      "`spacing`?");
  expect_single_error(course("{count: 3, kinds: [cirle, box], region: [4, -3, 14, 5]}"),
                      "test.yaml:5:34: obstacles.0.generate.kinds.0: expected one of circle, box, "
                      "polygon, got \"cirle\", did you mean `circle`?");
  expect_single_error(course("{count: 3, kinds: [box, box], region: [4, -3, 14, 5]}"),
                      "test.yaml:5:39: obstacles.0.generate.kinds.1: box is listed twice");
  expect_single_error(course("{count: 3, kinds: [], region: [4, -3, 14, 5]}"),
                      "test.yaml:5:33: obstacles.0.generate.kinds: expected a non-empty list of "
                      "circle, box, polygon, got an empty list");
  expect_single_error(
      course("{count: 0, region: [4, -3, 14, 5]}"),
      "test.yaml:5:23: obstacles.0.generate.count: expected an integer from 1 to 100000");
  expect_single_error(
      course("{count: 2.5, region: [4, -3, 14, 5]}"),
      "test.yaml:5:23: obstacles.0.generate.count: expected an integer from 1 to 100000");
  expect_single_error(
      course("{region: [4, -3, 14, 5]}"),
      "test.yaml:5:15: obstacles.0.generate.count: missing, expected the number of obstacles");
  expect_single_error(
      course("{count: 3}"),
      "test.yaml:5:15: obstacles.0.generate.region: missing, expected [x0, y0, x1, y1]");
  expect_single_error(course("{count: 3, region: [4, -3, 4, 5]}"),
                      "test.yaml:5:34: obstacles.0.generate.region: expected x0 < x1 and y0 < y1");
  expect_single_error(course("{count: 3, region: [4, -3, 14]}"),
                      "test.yaml:5:34: obstacles.0.generate.region: expected [x0, y0, x1, y1] in "
                      "m, got 3 numbers");
  expect_single_error(course("{count: 3, size: [2, 1], region: [4, -3, 14, 5]}"),
                      "test.yaml:5:32: obstacles.0.generate.size: expected min <= max, got [2, 1]");
  expect_single_error(course("{count: 3, size: [0, 1], region: [4, -3, 14, 5]}"),
                      "test.yaml:5:33: obstacles.0.generate.size.0: expected a number >= 0.05");
  expect_single_error(course("{count: 3, region: [4, -3, 14, 5], clearance: -1}"),
                      "test.yaml:5:61: obstacles.0.generate.clearance: expected a number >= 0");
  expect_single_error(
      course("{count: 3, region: [4, -3, 14, 5]}\n    circle: {center: [0, 0], radius: 1}"),
      "test.yaml:5:5: obstacles.0: expected one shape per obstacle (circle, box or polygon) or a "
      "generate entry, got 2");
}

TEST(ObstacleField, ExplicitObstacleProblemsKeepTheirFilePath) {
  // The bad polygon is entry 1 of the file (entry 0 is a field): the message says so.
  expect_single_error(
      course("{count: 2, region: [5, 5, 9, 9]}", "") + "  - {polygon: [[0, 0], [1, 1], [2, 2]]}\n",
      "test.yaml:6:15: obstacles.1.polygon: expected a polygon with a non-zero area");
}

TEST(ObstacleField, WrittenScenarioHoldsTheExpandedFieldAndRoundTrips) {
  const Scenario s =
      load_scenario_text(course("{count: 6, size: [0.4, 2.5], region: [4, -3, 14, 5]}",
                                "  - {circle: {center: [-5, 0], radius: 0.5}}\n", "seed: 11\n"),
                         "t.yaml");
  const std::string written = write_scenario_yaml(s);
  EXPECT_NE(written.find("# The next 6 came from obstacles.1.generate: {count: 6, kinds: [circle, "
                         "box, polygon], size: [0.4, 2.5], region: [4, -3, 14, 5], clearance: 1, "
                         "spacing: 0.5} with seed 11"),
            std::string::npos)
      << written;
  EXPECT_EQ(written.find("- generate"), std::string::npos) << written;
  // The written file has no generator: loading it with any seed gives the same obstacles.
  for (const char* seed : {"11", "12"}) {
    const Scenario back = load_scenario_text(written, "back.yaml", {{"seed", seed}});
    EXPECT_TRUE(same(back.obstacles, s.obstacles)) << seed;
    EXPECT_TRUE(back.obstacle_fields.empty());
  }
}

TEST(ObstacleField, OverridesReachTheGenerator) {
  const std::string text = course("{count: 3, region: [4, -3, 14, 5]}");
  const Scenario s = load_scenario_text(text, "t.yaml", {{"obstacles.0.generate.count", "7"}});
  EXPECT_EQ(s.obstacles.size(), 7u);
  const auto messages = errors_of(text, {{"obstacles.0.generate.kinds", "[triangle]"}});
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_NE(messages[0].find("--set obstacles.0.generate.kinds=[triangle]"), std::string::npos)
      << messages[0];
}

TEST(ObstacleField, GeneratorIsAPureFunctionOfItsInputs) {
  ObstacleFieldSpec spec;
  spec.count = 100;
  spec.region_min = Vector2d(0, 0);
  spec.region_max = Vector2d(60, 60);
  spec.entry = 3;
  const std::vector<Pose> poses{{-2, 0, 0}, {30, 30, 0}};
  const RobotModel model;
  const std::vector<ConvexPiece> robots{robot_footprint(model, poses[0]),
                                        robot_footprint(model, poses[1])};
  const ArenaSpec arena;
  const auto a = generate_obstacle_field(spec, {}, robots, arena, 5);
  const auto b = generate_obstacle_field(spec, {}, robots, arena, 5);
  ASSERT_EQ(a.size(), 100u);
  EXPECT_TRUE(same(a, b));
  // The entry index is part of the stream: another entry, another field.
  spec.entry = 4;
  EXPECT_FALSE(same(generate_obstacle_field(spec, {}, robots, arena, 5), a));
  // Every generated obstacle can be built (what the world builders assert).
  Scenario s;
  s.poses = poses;
  s.obstacles = a;
  EXPECT_TRUE(validate_scenario(s).empty());
}

}  // namespace
}  // namespace swarmbox
