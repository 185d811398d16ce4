// RaySensor: analytic distances, range, robot visibility, noise streams, thread independence,
// and Box2D's own b2World::RayCast as the oracle of its dedicated ray caster.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include "sim/physics/box2d/box2d_convert.hpp"
#include "sim/physics/box2d/box2d_world.hpp"
#include "sim/scenario/scenario_geometry.hpp"
#include "sim/sensing/ray_sensor.hpp"

namespace swarmbox {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

Obstacle box_at(Vector2d center, Vector2d size, double angle = 0.0) {
  Obstacle box;
  box.shape = ObstacleShape::box;
  box.center = center;
  box.size = size;
  box.angle = angle;
  return box;
}

std::vector<ObstacleReading> scan(RaySensor& sensor, const std::vector<RobotState>& robots,
                                  std::int64_t step = 0) {
  std::vector<ObstacleReading> out(robots.size());
  sensor.scan(robots, step, out);
  return out;
}

TEST(RaySensor, ReadsTheAnalyticDistanceToABoxAhead) {
  Scenario scenario;
  scenario.obstacles.push_back(box_at({0.0, 2.0}, {1.0, 0.6}));  // near face at y = 1.7
  RaySensor sensor(scenario);
  const auto readings = scan(sensor, {{0.0, 0.0, kPi / 2}});
  ASSERT_TRUE(readings[0].detected);
  EXPECT_NEAR(readings[0].distance, 1.7, 1e-3);
  EXPECT_NEAR(readings[0].d_o.x(), 0.0, 1e-3);
  EXPECT_NEAR(readings[0].d_o.y(), 1.7, 1e-3);
}

TEST(RaySensor, NearestHitOfAnAngledBoxIsTheShortestBeam) {
  // A box turned 45 degrees with a corner pointing at the robot: the nearest beam is the one
  // through the corner (beam 0 of 36 is along the heading, +x).
  Scenario scenario;
  scenario.obstacles.push_back(box_at({2.0, 0.0}, {1.0, 1.0}, kPi / 4));
  RaySensor sensor(scenario);
  const auto readings = scan(sensor, {{0.0, 0.0, 0.0}});
  ASSERT_TRUE(readings[0].detected);
  EXPECT_NEAR(readings[0].distance, 2.0 - std::sqrt(0.5), 1e-9);
}

TEST(RaySensor, ObstaclesOutOfRangeGiveNoHit) {
  Scenario scenario;
  scenario.sensor.range = 3.0;
  scenario.obstacles.push_back(box_at({3.6, 0.0}, {1.0, 1.0}));  // face at 3.1 m
  RaySensor sensor(scenario);
  EXPECT_FALSE(scan(sensor, {{0.0, 0.0, 0.0}})[0].detected);
  EXPECT_TRUE(scan(sensor, {{0.2, 0.0, 0.0}})[0].detected);  // face at 2.9 m
  EXPECT_TRUE(std::isinf(scan(sensor, {{0.0, 0.0, 0.0}})[0].distance));
}

TEST(RaySensor, ArenaWallsAreSeen) {
  Scenario scenario;
  scenario.arena.enabled = true;
  scenario.arena.min = {-5, -5};
  scenario.arena.max = {5, 5};
  RaySensor sensor(scenario);
  const auto readings = scan(sensor, {{3.5, 0.0, 1.0}, {0.0, 0.0, 0.0}});
  ASSERT_TRUE(readings[0].detected);
  EXPECT_NEAR(readings[0].distance, 1.5, 0.03);  // the beam nearest +x, at most 5 deg off
  EXPECT_FALSE(readings[1].detected);            // 5 m away, range 3 m
}

TEST(RaySensor, OtherRobotsAreInvisibleUnlessAsked) {
  Scenario scenario;
  const std::vector<RobotState> robots{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  {
    RaySensor sensor(scenario);
    const auto readings = scan(sensor, robots);
    EXPECT_FALSE(readings[0].detected);
    EXPECT_FALSE(readings[1].detected);
  }
  scenario.sensor.detect_robots = true;
  RaySensor sensor(scenario);
  const auto readings = scan(sensor, robots);
  ASSERT_TRUE(readings[0].detected);
  EXPECT_NEAR(readings[0].distance, 1.0 - scenario.model.radius, 1e-9);
  EXPECT_NEAR(readings[0].d_o.x(), 0.8, 1e-9);
  ASSERT_TRUE(readings[1].detected);  // and not itself
  EXPECT_NEAR(readings[1].d_o.x(), -0.8, 1e-9);
}

TEST(RaySensor, MarksTheBeamsThatMeetARobot) {
  // Robot 0 at the origin facing +x: robot 1 at 1 m ahead (+x), a box 1.5 m to its left (+y),
  // and behind robot 1, 2 m ahead, a box the beam along +x does not reach. 36 beams: beam 0
  // along +x, beam 9 along +y, beam 18 along -x.
  Scenario scenario;
  scenario.sensor.detect_robots = true;
  scenario.obstacles.push_back(box_at({0.0, 1.8}, {1.0, 0.6}));  // near face at y = 1.5
  scenario.obstacles.push_back(box_at({2.5, 0.0}, {0.6, 0.6}));  // behind robot 1
  RaySensor sensor(scenario);
  const std::vector<RobotState> robots{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  const std::size_t beams = static_cast<std::size_t>(scenario.sensor.rays);
  ASSERT_EQ(beams, 36u);
  std::vector<ObstacleReading> out(robots.size());
  std::vector<double> ranges(robots.size() * beams);
  std::vector<std::uint8_t> robot_hits(robots.size() * beams, 7);
  sensor.scan(robots, 0, out, ranges, robot_hits);
  EXPECT_NEAR(ranges[0], 1.0 - scenario.model.radius, 1e-9);  // robot 1's body, before the box
  EXPECT_EQ(robot_hits[0], 1);
  EXPECT_NEAR(ranges[9], 1.5, 1e-9);  // the box to the left
  EXPECT_EQ(robot_hits[9], 0);
  EXPECT_TRUE(std::isinf(ranges[18]));  // nothing behind
  EXPECT_EQ(robot_hits[18], 0);
  // Robot 1 sees robot 0 behind it (beam 18) and the box ahead (beam 0).
  EXPECT_EQ(robot_hits[beams + 18], 1);
  EXPECT_NEAR(ranges[beams + 0], 1.2, 1e-9);
  EXPECT_EQ(robot_hits[beams + 0], 0);
  // Every mark is a 0 or a 1, and a 1 only where the beam hit something.
  for (std::size_t k = 0; k < robot_hits.size(); ++k) {
    EXPECT_LE(robot_hits[k], 1) << k;
    if (robot_hits[k]) {
      EXPECT_TRUE(std::isfinite(ranges[k])) << k;
    }
  }
  // The same ranges as a scan without marks.
  std::vector<double> plain(ranges.size());
  sensor.scan(robots, 0, out, plain);
  EXPECT_EQ(plain, ranges);
}

TEST(RaySensor, NamesTheRobotEachBeamMeets) {
  // Robot 0 at the origin facing +x: robot 1 1 m ahead (+x), robot 2 1.2 m to its right (-y),
  // a box 1.5 m to its left (+y), nothing behind. Beam 0 along +x, 9 along +y, 18 along -x, 27
  // along -y. robot_ids: the id of the robot each beam first meets, -1 for an obstacle or none.
  Scenario scenario;
  scenario.sensor.detect_robots = true;
  scenario.obstacles.push_back(box_at({0.0, 1.8}, {1.0, 0.6}));  // near face at y = 1.5
  RaySensor sensor(scenario);
  const std::vector<RobotState> robots{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, -1.2, 0.0}};
  const std::size_t beams = static_cast<std::size_t>(scenario.sensor.rays);
  std::vector<ObstacleReading> out(robots.size());
  std::vector<double> ranges(robots.size() * beams);
  std::vector<std::uint8_t> robot_hits(robots.size() * beams);
  std::vector<std::int32_t> robot_ids(robots.size() * beams, 42);
  sensor.scan(robots, 0, out, ranges, robot_hits, robot_ids);
  EXPECT_EQ(robot_ids[0], 1);
  EXPECT_EQ(robot_ids[27], 2);
  EXPECT_EQ(robot_ids[9], -1);             // the box
  EXPECT_EQ(robot_ids[18], -1);            // nothing
  EXPECT_EQ(robot_ids[beams + 18], 0);     // robot 1 sees robot 0 behind it
  EXPECT_EQ(robot_ids[2 * beams + 9], 0);  // robot 2 sees robot 0 to its left
  // An id exactly where the beam is marked as meeting a robot, never the robot itself.
  for (std::size_t k = 0; k < robot_ids.size(); ++k) {
    EXPECT_EQ(robot_ids[k] >= 0, robot_hits[k] == 1) << k;
    EXPECT_NE(robot_ids[k], static_cast<std::int32_t>(k / beams)) << k;
    EXPECT_LT(robot_ids[k], 3) << k;
  }
  // The same ranges and marks as a scan without ids.
  std::vector<double> plain(ranges.size());
  std::vector<std::uint8_t> plain_hits(ranges.size());
  sensor.scan(robots, 0, out, plain, plain_hits);
  EXPECT_EQ(plain, ranges);
  EXPECT_EQ(plain_hits, robot_hits);
}

TEST(RaySensor, FieldOfViewLimitsTheBeams) {
  Scenario scenario;
  scenario.sensor.fov = kPi / 2;
  scenario.sensor.rays = 9;
  scenario.obstacles.push_back(box_at({-2.0, 0.0}, {1.0, 1.0}));  // behind the robot
  RaySensor sensor(scenario);
  EXPECT_FALSE(scan(sensor, {{0.0, 0.0, 0.0}})[0].detected);
  EXPECT_TRUE(scan(sensor, {{0.0, 0.0, kPi}})[0].detected);
  EXPECT_NEAR(ray_angle(scenario.sensor, 0), -kPi / 4, 1e-12);
  EXPECT_NEAR(ray_angle(scenario.sensor, 8), kPi / 4, 1e-12);
}

TEST(RaySensor, NoiseIsSeededPerRobotAndStep) {
  Scenario scenario;
  scenario.obstacles.push_back(box_at({2.0, 0.0}, {1.0, 4.0}));
  const std::vector<RobotState> robots{{0.0, 0.0, 0.0}, {0.0, 0.5, 0.0}};
  RaySensor exact(scenario);
  scenario.sensor.noise_std = 0.05;
  RaySensor noisy(scenario);
  RaySensor same(scenario);
  scenario.seed = 2;
  RaySensor other_seed(scenario);
  const auto truth = scan(exact, robots, 7);
  const auto a = scan(noisy, robots, 7);
  const auto b = scan(same, robots, 7);
  const auto c = scan(noisy, robots, 8);
  const auto d = scan(other_seed, robots, 7);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    ASSERT_TRUE(a[i].detected);
    EXPECT_NE(a[i].distance, truth[i].distance);
    EXPECT_LT(std::abs(a[i].distance - truth[i].distance), 0.3);
    EXPECT_EQ(a[i].distance, b[i].distance);
    EXPECT_EQ(a[i].d_o, b[i].d_o);
    EXPECT_NE(a[i].distance, c[i].distance);
    EXPECT_NE(a[i].distance, d[i].distance);
  }
  // The minimum of noisy beams is biased low, but not absurdly.
  EXPECT_LT(a[0].distance, truth[0].distance + 0.05);
}

/// Random circles, boxes and convex polygons (some over 8 vertices) in a square of side `size`.
Scenario random_world(std::mt19937_64& rng, int count, double size) {
  std::uniform_real_distribution<double> coordinate(-0.5 * size, 0.5 * size);
  std::uniform_real_distribution<double> extent(0.1, 1.5);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  Scenario scenario;
  for (int i = 0; i < count; ++i) {
    Obstacle obstacle;
    obstacle.center = {coordinate(rng), coordinate(rng)};
    switch (i % 3) {
      case 0:
        obstacle.shape = ObstacleShape::circle;
        obstacle.radius = extent(rng);
        break;
      case 1:
        obstacle = box_at(obstacle.center, {extent(rng), extent(rng)}, angle(rng));
        break;
      default: {
        obstacle.shape = ObstacleShape::polygon;
        const int n = 3 + static_cast<int>(rng() % 12);  // 3..14 vertices
        std::vector<double> angles;
        for (int k = 0; k < n; ++k)
          angles.push_back(2 * kPi * (k + 0.8 * (rng() % 1000) / 1000.0) / n);
        const double radius = extent(rng);
        const double stretch = 0.4 + (rng() % 1000) / 1000.0;
        const double turn = angle(rng);
        for (double a : angles) {
          const Vector2d local(radius * std::cos(a), stretch * radius * std::sin(a));
          obstacle.vertices.push_back(
              obstacle.center + Vector2d(std::cos(turn) * local.x() - std::sin(turn) * local.y(),
                                         std::sin(turn) * local.x() + std::cos(turn) * local.y()));
        }
      }
    }
    scenario.obstacles.push_back(obstacle);
  }
  return scenario;
}

/// How far our double-precision caster may differ from Box2D's float one. Box2D's circle ray
/// cast (sigma = c^2 - |r|^2 b in float) loses digits to cancellation, worst near tangency, so
/// a few circle hits per thousand are off by up to a few 1e-5 m; every polygon hit and 99 % of
/// circle hits must agree to 1e-5 m, and every hit to 1e-4 m.
struct Agreement {
  int hits = 0;
  int circle_hits = 0;
  int circle_hits_off = 0;  // circle hits beyond 1e-5 m
  void check(double mine, double oracle, bool circle) {
    ++hits;
    const double error = std::abs(mine - oracle);
    if (!circle) {
      ASSERT_LE(error, 1e-5) << "polygon hit at " << mine << " m, Box2D " << oracle;
      return;
    }
    ++circle_hits;
    ASSERT_LE(error, 1e-4) << "circle hit at " << mine << " m, Box2D " << oracle;
    if (error > 1e-5) ++circle_hits_off;
  }
  void expect_mostly_exact() const {
    EXPECT_LE(circle_hits_off, circle_hits / 100) << circle_hits_off << " of " << circle_hits;
  }
};

/// Box2D's closest hit along p1 -> p2 as a fraction of the segment.
class ClosestHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fraction <= best) circle = fixture->GetShape()->GetType() == b2Shape::e_circle;
    best = std::min(best, fraction);
    hit = true;
    return fraction;
  }
  bool hit = false;
  bool circle = false;  // the closest hit is a circle
  float best = 1.0f;
};

struct OracleHit {
  double distance = 0.0;
  bool circle = false;
};

std::optional<OracleHit> box2d_ray(b2World& world, const Vector2d& origin,
                                   const Vector2d& direction, double range) {
  ClosestHit closest;
  world.RayCast(&closest, to_b2(origin), to_b2(origin + range * direction));
  if (!closest.hit) return std::nullopt;
  return OracleHit{static_cast<double>(closest.best) * range, closest.circle};
}

TEST(RaySensorOracle, SingleRaysMatchBox2dRayCastOnRandomWorlds) {
  std::mt19937_64 rng(12345);
  Agreement agreement;
  int rays = 0;
  for (int world_index = 0; world_index < 20; ++world_index) {
    const Scenario scenario = random_world(rng, 40, 20.0);
    const auto pieces = scenario_pieces(scenario);
    Box2dWorld box2d(scenario);
    std::uniform_real_distribution<double> coordinate(-11.0, 11.0);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::uniform_real_distribution<double> length(0.5, 5.0);
    for (int r = 0; r < 500; ++r, ++rays) {
      const Vector2d origin(coordinate(rng), coordinate(rng));
      const double a = angle(rng);
      const Vector2d direction(std::cos(a), std::sin(a));
      const double range = length(rng);
      std::optional<double> mine;
      bool circle = false;
      for (const ConvexPiece& piece : pieces)
        if (auto t = ray_entry_distance(piece, origin, direction, mine.value_or(range))) {
          mine = t;
          circle = piece.kind == ConvexPiece::Kind::circle;
        }
      const auto oracle = box2d_ray(box2d.world(), origin, direction, range);
      ASSERT_EQ(mine.has_value(), oracle.has_value())
          << "world " << world_index << " ray " << r << " mine " << mine.value_or(-1) << " box2d "
          << (oracle ? oracle->distance : -1.0);
      if (mine) agreement.check(*mine, oracle->distance, circle && oracle->circle);
      if (HasFatalFailure()) return;
    }
  }
  agreement.expect_mostly_exact();
  EXPECT_GT(agreement.hits, rays / 5);  // the worlds are busy enough to test something
}

TEST(RaySensorOracle, ScansMatchBox2dRayCastOnRandomWorlds) {
  std::mt19937_64 rng(777);
  Agreement agreement;
  for (int world_index = 0; world_index < 10; ++world_index) {
    Scenario scenario = random_world(rng, 50, 24.0);
    scenario.arena.enabled = true;
    scenario.arena.min = {-12, -12};
    scenario.arena.max = {12, 12};
    scenario.sensor.rays = 16 + world_index;
    scenario.sensor.range = 1.0 + 0.5 * world_index;
    if (world_index % 2) scenario.sensor.fov = 0.5 + 0.5 * world_index;
    Box2dWorld box2d(scenario);
    RaySensor sensor(scenario);
    std::uniform_real_distribution<double> coordinate(-13.0, 13.0);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::vector<RobotState> robots(300);
    for (auto& robot : robots) robot = {coordinate(rng), coordinate(rng), angle(rng)};
    const auto readings = scan(sensor, robots);
    int detected = 0;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Vector2d p(robots[i].x, robots[i].y);
      std::optional<OracleHit> nearest;
      for (int k = 0; k < scenario.sensor.rays; ++k) {
        const double a = robots[i].theta + ray_angle(scenario.sensor, k);
        const auto t =
            box2d_ray(box2d.world(), p, {std::cos(a), std::sin(a)}, scenario.sensor.range);
        if (t && (!nearest || t->distance < nearest->distance)) nearest = t;
      }
      ASSERT_EQ(readings[i].detected, nearest.has_value())
          << "world " << world_index << " robot " << i;
      if (nearest) {
        ++detected;
        agreement.check(readings[i].distance, nearest->distance, nearest->circle);
        if (HasFatalFailure()) return;
        ASSERT_NEAR(readings[i].d_o.norm(), readings[i].distance, 1e-12);
      }
    }
    EXPECT_GT(detected, 30);
  }
  agreement.expect_mostly_exact();
}

/// The scan's nearest hit, every beam tried against every piece (no culling of any kind).
ObstacleReading brute_force_reading(const Scenario& scenario,
                                    const std::vector<ConvexPiece>& pieces,
                                    const RobotState& robot) {
  const Vector2d p(robot.x, robot.y);
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  ObstacleReading reading;
  for (int k = 0; k < scenario.sensor.rays; ++k) {
    const double a = ray_angle(scenario.sensor, k);
    const Vector2d local(std::cos(a), std::sin(a));
    const Vector2d direction(c * local.x() - s * local.y(), s * local.x() + c * local.y());
    double best = scenario.sensor.range;
    bool hit = false;
    for (const ConvexPiece& piece : pieces)
      if (const auto t = ray_entry_distance(piece, p, direction, best)) {
        best = *t;
        hit = true;
      }
    if (hit && (!reading.detected || best < reading.distance)) {
      reading.detected = true;
      reading.distance = best;
    }
  }
  return reading;
}

TEST(RaySensor, CulledScansMatchTryingEveryPieceExactly) {
  // The scan tries only the pieces listed for the robot's cell and, of those, the beams that can
  // meet each: robots on the edge of a piece's reach (its bounds grown by the range, exactly and
  // a hair inside and outside), random robots over and far beyond the pieces, for three ranges.
  std::mt19937_64 rng(2026);
  for (const double range : {0.7, 1.5, 4.0}) {
    Scenario scenario = random_world(rng, 60, 30.0);
    scenario.sensor.rays = 24;
    scenario.sensor.range = range;
    const auto pieces = scenario_pieces(scenario);
    RaySensor sensor(scenario);
    std::uniform_real_distribution<double> coordinate(-25.0, 25.0);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::vector<RobotState> robots;
    for (int r = 0; r < 2000; ++r) robots.push_back({coordinate(rng), coordinate(rng), angle(rng)});
    for (const ConvexPiece& piece : pieces)
      for (const double inset : {0.0, 1e-9, -1e-9, 0.01 * range}) {
        const double reach = range - inset;
        const Aabb& b = piece.bounds;
        const Vector2d mid = 0.5 * (b.min + b.max);
        robots.push_back({b.max.x() + reach, mid.y(), angle(rng)});
        robots.push_back({b.min.x() - reach, mid.y(), angle(rng)});
        robots.push_back({mid.x(), b.max.y() + reach, angle(rng)});
        robots.push_back({mid.x(), b.min.y() - reach, angle(rng)});
        robots.push_back({b.max.x() + reach, b.max.y() + reach, angle(rng)});
        robots.push_back({b.min.x() - reach, b.min.y() - reach, angle(rng)});
      }
    const auto readings = scan(sensor, robots);
    int detected = 0;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const ObstacleReading expected = brute_force_reading(scenario, pieces, robots[i]);
      ASSERT_EQ(readings[i].detected, expected.detected) << "range " << range << " robot " << i;
      ASSERT_EQ(readings[i].distance, expected.distance) << "range " << range << " robot " << i;
      detected += expected.detected;
    }
    EXPECT_GT(detected, 200) << range;  // enough hits to test something
  }
}

TEST(RaySensor, DetectedRobotsMatchBruteForce) {
  std::mt19937_64 rng(31);
  Scenario scenario = random_world(rng, 40, 30.0);
  scenario.sensor.detect_robots = true;
  scenario.sensor.rays = 24;
  const auto pieces = scenario_pieces(scenario);
  std::uniform_real_distribution<double> coordinate(-15.0, 15.0);
  std::vector<RobotState> robots(400);
  for (auto& robot : robots) robot = {coordinate(rng), coordinate(rng), coordinate(rng)};
  RaySensor sensor(scenario);
  const auto readings = scan(sensor, robots);
  int seen_robot = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Vector2d p(robots[i].x, robots[i].y);
    std::optional<double> nearest;
    bool robot_nearest = false;
    for (int k = 0; k < scenario.sensor.rays; ++k) {
      const double a = robots[i].theta + ray_angle(scenario.sensor, k);
      const Vector2d direction(std::cos(a), std::sin(a));
      for (const ConvexPiece& piece : pieces)
        if (auto t = ray_entry_distance(piece, p, direction, nearest.value_or(3.0))) {
          nearest = t;
          robot_nearest = false;
        }
      for (std::size_t j = 0; j < robots.size(); ++j)
        if (j != i)
          if (auto t = ray_circle_entry({robots[j].x, robots[j].y}, scenario.model.radius, p,
                                        direction, nearest.value_or(3.0))) {
            nearest = t;
            robot_nearest = true;
          }
    }
    ASSERT_EQ(readings[i].detected, nearest.has_value()) << i;
    if (nearest) {
      EXPECT_NEAR(readings[i].distance, *nearest, 1e-9) << i;
    }
    seen_robot += robot_nearest;
  }
  EXPECT_GT(seen_robot, 20);
}

TEST(RaySensor, ResultsDoNotDependOnTheThreadCount) {
  std::mt19937_64 rng(99);
  Scenario scenario = random_world(rng, 300, 60.0);
  scenario.sensor.noise_std = 0.02;
  scenario.sensor.detect_robots = true;
  std::uniform_real_distribution<double> coordinate(-30.0, 30.0);
  std::vector<RobotState> robots(3000);
  for (auto& robot : robots) robot = {coordinate(rng), coordinate(rng), coordinate(rng)};
  RaySensor one(scenario), two(scenario), three(scenario);
  one.set_thread_count(1);
  two.set_thread_count(2);
  three.set_thread_count(3);
  const auto a = scan(one, robots, 5), b = scan(two, robots, 5), c = scan(three, robots, 5);
  int detected = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    detected += a[i].detected;
    ASSERT_EQ(a[i].detected, b[i].detected);
    ASSERT_EQ(a[i].distance, b[i].distance);
    ASSERT_EQ(a[i].d_o, b[i].d_o);
    ASSERT_EQ(a[i].distance, c[i].distance);
  }
  EXPECT_GT(detected, 1000);
}

}  // namespace
}  // namespace swarmbox
