// The box2d backend: DiffDrive wheels on Box2D bodies, contacts; what a box2d world refuses to
// build (start overlaps, bad obstacles and footprints), which check_scenario reports.
#include <cmath>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/errors.hpp"
#include "sim/physics/box2d/box2d_backend.hpp"
#include "sim/physics/box2d/box2d_convert.hpp"
#include "sim/scenario/scenario_geometry.hpp"

namespace swarmbox {
namespace {

constexpr double kPi = std::numbers::pi;

class NoLoop : public ClosedLoop {
 public:
  void commands(std::span<const RobotState>, std::span<UnicycleCommand>) const override {}
};
NoLoop no_loop;  // the box2d backend never calls the loop: commands are held for the period

Scenario scenario_with(std::vector<Pose> poses) {
  Scenario scenario;
  scenario.poses = std::move(poses);
  return scenario;
}

/// Runs `steps` control periods holding one command for every robot.
void drive(Box2dBackend& backend, UnicycleCommand command, int steps, double dt = 0.01) {
  const std::vector<UnicycleCommand> commands(backend.states().size(), command);
  for (int s = 0; s < steps; ++s) backend.advance(dt, commands, no_loop);
}

TEST(WheelSpeeds, SplitTheCommandOverTheWheelBase) {
  RobotModel model;  // b = 0.3 m
  const WheelSpeeds wheels = wheel_speeds({1.0, 2.0}, model);
  EXPECT_DOUBLE_EQ(wheels.left, 1.0 - 0.3);
  EXPECT_DOUBLE_EQ(wheels.right, 1.0 + 0.3);
}

TEST(WheelSpeeds, CurvatureSaturationScalesBothWheelsAndKeepsTheCurvature) {
  RobotModel model;
  model.max_wheel_speed = 2.0;
  EXPECT_EQ(model.saturation, WheelSaturation::curvature);  // the default
  const WheelSpeeds wheels = wheel_speeds({3.0, 2.0}, model);
  EXPECT_DOUBLE_EQ(std::max(std::abs(wheels.left), std::abs(wheels.right)), 2.0);
  const UnicycleCommand achieved = body_velocity(wheels, model);
  EXPECT_NEAR(achieved.omega / achieved.u, 2.0 / 3.0, 1e-12);
}

TEST(WheelSpeeds, TurnFirstSaturationKeepsTheTurnRateAndGivesUTheRest) {
  RobotModel model;  // b = 0.3 m: omega 2 rad/s takes 0.3 m/s of each wheel
  model.max_wheel_speed = 2.0;
  model.saturation = WheelSaturation::turn_first;
  UnicycleCommand achieved = body_velocity(wheel_speeds({3.0, 2.0}, model), model);
  EXPECT_NEAR(achieved.omega, 2.0, 1e-12);  // kept whole
  EXPECT_NEAR(achieved.u, 1.7, 1e-12);      // 2 - 0.3: the fast wheel at its limit
  achieved = body_velocity(wheel_speeds({-3.0, -2.0}, model), model);
  EXPECT_NEAR(achieved.omega, -2.0, 1e-12);
  EXPECT_NEAR(achieved.u, -1.7, 1e-12);
  // A turn rate beyond what the wheels can give (2 / 0.15 = 13.3 rad/s): turn in place.
  achieved = body_velocity(wheel_speeds({1.0, 100.0}, model), model);
  EXPECT_NEAR(achieved.omega, 2.0 / 0.15, 1e-9);
  EXPECT_NEAR(achieved.u, 0.0, 1e-12);
  // Within the limit: unchanged, in either mode.
  achieved = body_velocity(wheel_speeds({1.0, 2.0}, model), model);
  EXPECT_NEAR(achieved.u, 1.0, 1e-12);
  EXPECT_NEAR(achieved.omega, 2.0, 1e-12);
}

TEST(Box2dDrive, ReachesAndHoldsTheCommandedSpeed) {
  Box2dBackend backend(scenario_with({{0.0, 0.0, 0.3}}));
  drive(backend, {1.0, 0.0}, 30);  // 0.3 s: 20 N per wheel accelerates 4 kg at 10 m/s^2
  for (int s = 0; s < 300; ++s) {
    drive(backend, {1.0, 0.0}, 1);
    ASSERT_NEAR(backend.states()[0].u, 1.0, 0.02) << "step " << s;
    ASSERT_NEAR(backend.states()[0].omega, 0.0, 1e-3);
  }
  // It went straight along its heading.
  const RobotState& state = backend.states()[0];
  EXPECT_NEAR(std::atan2(state.y, state.x), 0.3, 1e-3);
  EXPECT_NEAR(state.theta, 0.3, 1e-3);
}

TEST(Box2dDrive, TurnsInPlace) {
  Box2dBackend backend(scenario_with({{1.0, -2.0, 0.0}}));
  const double omega = 1.0;
  const int steps = static_cast<int>(std::lround(2 * kPi / omega / 0.01));
  drive(backend, {0.0, omega}, steps);
  const RobotState& state = backend.states()[0];
  EXPECT_LT(std::hypot(state.x - 1.0, state.y + 2.0), 0.01);
  EXPECT_NEAR(state.theta, 2 * kPi, 0.05);  // unwrapped past pi
  EXPECT_NEAR(state.omega, omega, 0.01);
}

TEST(Box2dDrive, UnsaturatedArcFollowsTheKinematicArc) {
  const double u = 0.8, omega = 0.5, theta0 = 0.2;
  Box2dBackend backend(scenario_with({{0.0, 0.0, theta0}}));
  b2Body* body = backend.world().robot(0);
  body->SetLinearVelocity(to_b2(u * Eigen::Vector2d(std::cos(theta0), std::sin(theta0))));
  body->SetAngularVelocity(static_cast<float>(omega));
  double worst = 0.0;
  for (int s = 1; s <= 500; ++s) {
    drive(backend, {u, omega}, 1);
    const double t = 0.01 * s;
    const double r = u / omega;
    const double x = r * (std::sin(theta0 + omega * t) - std::sin(theta0));
    const double y = -r * (std::cos(theta0 + omega * t) - std::cos(theta0));
    worst = std::max(worst, std::hypot(backend.states()[0].x - x, backend.states()[0].y - y));
  }
  EXPECT_LT(worst, 0.01 * u * 5.0);  // 1 % of the 4 m path
}

TEST(Box2dDrive, SidewaysHitIsGrippedAway) {
  Box2dBackend backend(scenario_with({{0.0, 0.0, 0.0}}));
  drive(backend, {0.5, 0.0}, 50);
  b2Body* body = backend.world().robot(0);
  // A small knock is cancelled by the grip within one step, without skidding.
  body->SetLinearVelocity(body->GetLinearVelocity() + b2Vec2(0.0f, 0.05f));
  drive(backend, {0.5, 0.0}, 1);
  EXPECT_LT(std::abs(backend.states()[0].slip), 1e-4);
  EXPECT_EQ(backend.counters().skid_events, 0);
  // A hard one (0.4 m/s sideways) skids: the grip removes at most mu g dt = 0.078 m/s a step.
  body->SetLinearVelocity(body->GetLinearVelocity() + b2Vec2(0.0f, 0.4f));
  drive(backend, {0.5, 0.0}, 1);
  EXPECT_GT(std::abs(backend.states()[0].slip), 0.25);
  drive(backend, {0.5, 0.0}, 5);
  EXPECT_LT(std::abs(backend.states()[0].slip), 1e-4);
  EXPECT_EQ(backend.counters().skid_events, 2);  // both wheels, once each
  EXPECT_GT(backend.counters().max_slip, 0.25);
  EXPECT_NEAR(backend.states()[0].u, 0.5, 0.01);
}

TEST(Box2dDrive, StallsAgainstAWallWithoutPassingThrough) {
  Scenario scenario = scenario_with({{0.0, 0.0, 0.0}});
  scenario.arena.enabled = true;
  scenario.arena.min = {-2.0, -2.0};
  scenario.arena.max = {2.0, 2.0};
  Box2dBackend backend(scenario);
  drive(backend, {1.0, 0.0}, 500);
  const RobotState& state = backend.states()[0];
  EXPECT_LT(state.x, 2.0 - 0.2 + 0.005);  // never through the wall face
  EXPECT_GT(state.x, 2.0 - 0.2 - 0.02);   // but right against it
  EXPECT_LT(std::abs(state.u), 0.02);     // stalled
  EXPECT_NEAR(state.y, 0.0, 1e-3);
  EXPECT_EQ(backend.counters().obstacle_contacts, 1);
  EXPECT_EQ(backend.counters().robot_contacts, 0);
}

TEST(Box2dDrive, CurvatureWheelSaturationKeepsTheCommandedCurvature) {
  Scenario scenario = scenario_with({{0.0, 0.0, 0.0}});
  scenario.model.saturation = WheelSaturation::curvature;
  Box2dBackend backend(scenario);
  drive(backend, {3.0, 2.0}, 100);  // v_R = 3.3 m/s > 2 m/s
  const RobotState& state = backend.states()[0];
  EXPECT_NEAR(state.omega / state.u, 2.0 / 3.0, 0.01 * 2.0 / 3.0);
  EXPECT_NEAR(state.u + 0.15 * state.omega, 2.0, 0.02);  // the fast wheel at its limit
}

TEST(Box2dDrive, TurnFirstWheelSaturationKeepsTheCommandedTurnRate) {
  Scenario scenario = scenario_with({{0.0, 0.0, 0.0}});
  scenario.model.saturation = WheelSaturation::turn_first;
  Box2dBackend backend(scenario);
  drive(backend, {3.0, 2.0}, 100);  // v_R = 3.3 m/s > 2 m/s
  const RobotState& state = backend.states()[0];
  EXPECT_NEAR(state.omega, 2.0, 0.02);
  EXPECT_NEAR(state.u, 2.0 - 0.15 * 2.0, 0.02);  // the fast wheel at its limit
}

/// The forward speed after a robot at 0.5 m/s is told to stop (u = 0) while its turn command
/// swings between +-2 rad/s faster than the wheels' traction can follow (as a robot in avoidance
/// whose scan flickers, docs/reproduction.md #13).
double speed_after_a_chattering_stop(Traction traction) {
  Scenario scenario = scenario_with({{0.0, 0.0, 0.0}});
  scenario.model.traction = traction;
  Box2dBackend backend(scenario);
  drive(backend, {0.5, 0.0}, 100);
  for (int s = 0; s < 50; ++s) drive(backend, {0.0, (s / 2) % 2 == 0 ? 2.0 : -2.0}, 1);
  return backend.states()[0].u;
}

TEST(Box2dDrive, BrakeFirstTractionStopsARobotWhoseTurnCommandChatters) {
  const double independent = speed_after_a_chattering_stop(Traction::independent);
  const double brake_first = speed_after_a_chattering_stop(Traction::brake_first);
  EXPECT_GT(independent, 0.1);  // both wheels spent on the turn: it coasts on (0.17 m/s)
  EXPECT_LT(std::abs(brake_first), 0.01);
}

TEST(Box2dDrive, BrakeFirstTractionBrakesWithinTheWheelsLimitsThenTurns) {
  // At 0.5 m/s told to turn on the spot at 2 rad/s: the braking force comes first, never more
  // than both wheels' 20 N on 4 kg (10 m/s^2), and once stopped the robot turns at the rate.
  // (A steady turn leaves the independent clip time to brake too: this checks brake_first's
  // limits and its turn, the chatter test above what sets it apart.)
  Scenario scenario = scenario_with({{0.0, 0.0, 0.0}});
  scenario.model.traction = Traction::brake_first;
  Box2dBackend backend(scenario);
  drive(backend, {0.5, 0.0}, 100);
  double u = backend.states()[0].u;
  ASSERT_NEAR(u, 0.5, 0.01);
  for (int s = 0; s < 50; ++s) {
    drive(backend, {0.0, 2.0}, 1);
    const double next = backend.states()[0].u;
    EXPECT_LE(u - next, 2.0 * 20.0 / 4.0 * 0.01 + 1e-6) << "step " << s;  // the limit
    EXPECT_LE(next, u + 1e-9) << "step " << s;                            // only slowing
    u = next;
  }
  EXPECT_LT(std::abs(u), 1e-3);
  EXPECT_NEAR(backend.states()[0].omega, 2.0, 0.02);
}

TEST(Box2dDrive, GroupWheelSaturationScalesTheWholeTeamByOneFactor) {
  // Robot 0 asks for 4 m/s on a 2 m/s wheel: every robot runs at half its command, so the team
  // follows the commanded paths at half the pace.
  Scenario scenario = scenario_with({{0.0, 0.0, 0.0}, {0.0, 5.0, 0.0}});
  scenario.model.saturation = WheelSaturation::group;
  Box2dBackend backend(scenario);
  const std::vector<UnicycleCommand> commands{{4.0, 0.0}, {1.0, 2.0}};
  for (int s = 0; s < 100; ++s) backend.advance(0.01, commands, no_loop);
  EXPECT_NEAR(backend.states()[0].u, 2.0, 0.02);
  EXPECT_NEAR(backend.states()[1].u, 0.5, 0.02);
  EXPECT_NEAR(backend.states()[1].omega, 1.0, 0.02);
  EXPECT_DOUBLE_EQ(group_scale(commands, 2.0, 0.15), 0.5);
  EXPECT_DOUBLE_EQ(group_scale(std::vector<UnicycleCommand>{{1.0, 2.0}}, 2.0, 0.15), 1.0);
}

TEST(Box2dContacts, TwoRobotsDrivenIntoEachOtherMakeOneContact) {
  Box2dBackend backend(scenario_with({{-1.0, 0.0, 0.0}, {1.0, 0.0, kPi}}));
  drive(backend, {0.5, 0.0}, 400);
  EXPECT_EQ(backend.counters().robot_contacts, 1);
  EXPECT_EQ(backend.counters().obstacle_contacts, 0);
  const auto states = backend.states();
  EXPECT_NEAR(states[1].x - states[0].x, 0.4, 0.02);  // pressed together, not through
}

TEST(Box2dContacts, RobotIntoABoxIsAnObstacleContact) {
  Scenario scenario = scenario_with({{0.0, 0.0, 0.0}});
  Obstacle box;
  box.shape = ObstacleShape::box;
  box.center = {2.0, 0.0};
  box.size = {1.0, 1.0};
  box.angle = 0.3;
  scenario.obstacles.push_back(box);
  Box2dBackend backend(scenario);
  drive(backend, {0.5, 0.0}, 600);
  EXPECT_EQ(backend.counters().obstacle_contacts, 1);
  EXPECT_EQ(backend.counters().robot_contacts, 0);
  EXPECT_LT(backend.states()[0].x, 2.0);
}

TEST(Box2dContacts, NonConvexPolygonObstacleIsSolid) {
  // An L-shaped wall (decomposed into triangles) in front of the robot: it stops at the face.
  Scenario scenario = scenario_with({{0.0, 0.5, 0.0}});
  Obstacle l_shape;
  l_shape.shape = ObstacleShape::polygon;
  l_shape.vertices = {{2, -1}, {3, -1}, {3, 2}, {2.5, 2}, {2.5, 0}, {2, 0}};
  scenario.obstacles.push_back(l_shape);
  Box2dBackend backend(scenario);
  drive(backend, {0.5, 0.0}, 800);
  EXPECT_LT(backend.states()[0].x, 2.5 - 0.2 + 0.001);
  EXPECT_GT(backend.states()[0].x, 2.5 - 0.2 - 0.03);
  EXPECT_EQ(backend.counters().obstacle_contacts, 1);
}

/// 30 robots on a circle all drive at the centre and keep pushing (the rendezvous jam).
/// Returns the deepest robot-robot penetration while they arrive and once jammed, m.
std::pair<double, double> jam_penetration(double max_physics_step) {
  std::vector<Pose> poses;
  for (int i = 0; i < 30; ++i) {
    const double a = 2 * kPi * i / 30;
    poses.push_back({3.0 * std::cos(a), 3.0 * std::sin(a), a + kPi});
  }
  Box2dBackend backend(scenario_with(poses), max_physics_step);
  double arriving = 0.0, jammed = 0.0;
  for (int s = 0; s < 1500; ++s) {
    std::vector<UnicycleCommand> commands;
    for (const RobotState& r : backend.states()) {
      const double error = std::remainder(std::atan2(-r.y, -r.x) - r.theta, 2 * kPi);
      commands.push_back({std::min(1.0, std::hypot(r.x, r.y)) * std::cos(error), 2.0 * error});
    }
    backend.advance(0.01, commands, no_loop);
    const auto states = backend.states();
    double deepest = 0.0;
    for (std::size_t i = 0; i < states.size(); ++i)
      for (std::size_t j = i + 1; j < states.size(); ++j)
        deepest = std::max(deepest,
                           0.4 - std::hypot(states[i].x - states[j].x, states[i].y - states[j].y));
    (s < 1000 ? arriving : jammed) = std::max(s < 1000 ? arriving : jammed, deepest);
  }
  EXPECT_GT(backend.counters().robot_contacts, 30);
  return {arriving, jammed};
}

TEST(Box2dContacts, AJammedClusterPenetratesAboutTheSlop) {
  // Box2D holds resting contacts at b2_linearSlop (5 mm) of overlap, and its position solver
  // accepts up to 3 slops; impacts while the cluster forms briefly reach about 2 slops.
  const auto [arriving, jammed] = jam_penetration(kMaxPhysicsStep);
  EXPECT_LT(jammed, b2_linearSlop + 0.0005);
  EXPECT_LT(arriving, 3.0 * b2_linearSlop);
  // Finer physics steps halve the transient.
  const auto [arriving_fine, jammed_fine] = jam_penetration(0.005);
  EXPECT_LT(jammed_fine, b2_linearSlop + 0.0005);
  EXPECT_LT(arriving_fine, 1.5 * b2_linearSlop);
}

TEST(Box2dStart, OverlappingRobotsAreNamed) {
  try {
    check_scenario(scenario_with({{0, 0, 0}, {5, 5, 0}, {0.3, 0, 0}}));
    FAIL() << "no error";
  } catch (const InputError& error) {
    ASSERT_EQ(error.messages().size(), 1u);
    EXPECT_EQ(error.messages()[0],
              "robots.poses.0: robots 0 and 2 overlap at the start (distance 0.30 m < 0.40 m)");
  }
}

TEST(Box2dStart, RobotInsideAnObstacleOrWallIsNamed) {
  Scenario scenario = scenario_with({{0, 0, 0}, {3, 0, 0}, {9.9, 0, 0}});
  Obstacle circle;
  circle.center = {3.5, 0.0};
  circle.radius = 0.5;
  scenario.obstacles.push_back(circle);
  scenario.arena.enabled = true;
  scenario.arena.min = {-10, -10};
  scenario.arena.max = {10, 10};
  try {
    check_scenario(scenario);
    FAIL() << "no error";
  } catch (const InputError& error) {
    ASSERT_EQ(error.messages().size(), 2u);
    EXPECT_NE(error.messages()[0].find("robots.poses.1: robot 1 overlaps obstacles.0 (circle)"),
              std::string::npos)
        << error.messages()[0];
    EXPECT_NE(error.messages()[1].find("robots.poses.2: robot 2 overlaps the arena's right wall"),
              std::string::npos)
        << error.messages()[1];
  }
}

TEST(Box2dStart, TenThousandTouchingRobotsAreFineAndOneIntruderIsFound) {
  std::vector<Pose> poses;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) poses.push_back({0.4 * i, 0.4 * j, 0.0});  // exactly touching
  Scenario scenario = scenario_with(poses);
  EXPECT_TRUE(start_overlaps(scenario, {}).empty());
  scenario.poses.push_back({0.4 * 50 + 0.1, 0.4 * 50, 0.0});
  const auto problems = start_overlaps(scenario, {});
  ASSERT_EQ(problems.size(), 2u);  // it touches two neighbours
  EXPECT_NE(problems[0].what.find("and 10000 overlap"), std::string::npos) << problems[0].what;
}

TEST(Box2dStart, BadObstaclesAreNamed) {
  Scenario scenario = scenario_with({});
  Obstacle bowtie;
  bowtie.shape = ObstacleShape::polygon;
  bowtie.vertices = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  Obstacle flat;
  flat.shape = ObstacleShape::box;
  flat.center = {5, 5};
  flat.size = {0.0, 1.0};
  scenario.obstacles = {bowtie, flat};
  try {
    check_scenario(scenario);
    FAIL() << "no error";
  } catch (const InputError& error) {
    ASSERT_EQ(error.messages().size(), 2u);
    EXPECT_NE(error.messages()[0].find("obstacles.0.polygon: expected a polygon whose edges do not "
                                       "cross, got a self-intersecting polygon"),
              std::string::npos)
        << error.messages()[0];
    EXPECT_NE(error.messages()[1].find("obstacles.1.box.size: expected both sides"),
              std::string::npos)
        << error.messages()[1];
  }
}

TEST(Box2dDrive, ARobotThatFellAsleepWakesWhenCommanded) {
  Box2dBackend backend(scenario_with({{0.0, 0.0, 0.0}}));
  drive(backend, {0.0, 0.0}, 200);  // Box2D puts bodies to sleep after 0.5 s at rest
  EXPECT_FALSE(backend.world().robot(0)->IsAwake());
  drive(backend, {1.0, 0.0}, 50);
  EXPECT_NEAR(backend.states()[0].u, 1.0, 0.02);
}

TEST(Box2dDrive, PolygonFootprintDrivesLikeACircle) {
  Scenario scenario = scenario_with({{0.0, 0.0, 0.5}});
  scenario.model.footprint = {{0.2, -0.15}, {0.2, 0.15}, {-0.2, 0.15}, {-0.2, -0.15}};
  Box2dBackend backend(scenario);
  EXPECT_NEAR(backend.world().robot(0)->GetMass(), scenario.model.mass, 1e-5);
  drive(backend, {1.0, 0.0}, 100);
  EXPECT_NEAR(backend.states()[0].u, 1.0, 0.02);
  EXPECT_NEAR(backend.states()[0].theta, 0.5, 1e-3);
  drive(backend, {0.0, 1.0}, 100);
  EXPECT_NEAR(backend.states()[0].omega, 1.0, 0.02);
}

TEST(Box2dStart, OverlappingPolygonFootprintsAreNamed) {
  Scenario scenario = scenario_with({{0.0, 0.0, 0.0}, {0.35, 0.0, 0.0}});
  scenario.model.footprint = {{0.2, -0.15}, {0.2, 0.15}, {-0.2, 0.15}, {-0.2, -0.15}};
  try {
    check_scenario(scenario);
    FAIL() << "no error";
  } catch (const InputError& error) {
    ASSERT_EQ(error.messages().size(), 1u);
    EXPECT_NE(
        error.messages()[0].find("robots 0 and 1 overlap at the start (footprints 0.05 m deep)"),
        std::string::npos)
        << error.messages()[0];
  }
  scenario.model.footprint = {{0, 0}, {1, 0}, {1, 1}, {0.5, 0.2}, {0, 1}};  // not convex
  EXPECT_THROW(check_scenario(scenario), InputError);
}

TEST(Box2dWarmUp, WorldsSteppedOnWorkerThreadsMatchTheMainThread) {
  box2d_warm_up();
  auto run = [](std::vector<RobotState>& out) {
    Box2dBackend backend(scenario_with({{0.0, 0.0, 0.0}, {1.0, 0.05, kPi}}));
    drive(backend, {0.5, 0.2}, 300);
    out.assign(backend.states().begin(), backend.states().end());
  };
  std::vector<RobotState> main_thread, first, second;
  run(main_thread);
  std::thread a([&] { run(first); });
  std::thread b([&] { run(second); });
  a.join();
  b.join();
  for (std::size_t i = 0; i < main_thread.size(); ++i) {
    EXPECT_EQ(first[i].x, main_thread[i].x);
    EXPECT_EQ(second[i].y, main_thread[i].y);
    EXPECT_EQ(second[i].theta, main_thread[i].theta);
  }
}

TEST(Box2dDeterminism, TwoRunsGiveIdenticalStates) {
  auto run = [] {
    std::vector<Pose> poses;
    for (int i = 0; i < 20; ++i) poses.push_back({0.5 * i, 0.1 * (i % 3), 0.3 * i});
    Box2dBackend backend(scenario_with(poses));
    std::vector<UnicycleCommand> commands;
    for (int i = 0; i < 20; ++i) commands.push_back({0.5 + 0.05 * i, 0.3 * (i % 5) - 0.6});
    for (int s = 0; s < 300; ++s) backend.advance(0.01, commands, no_loop);
    return std::vector<RobotState>(backend.states().begin(), backend.states().end());
  };
  const auto a = run(), b = run();
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].theta, b[i].theta);
  }
}

}  // namespace
}  // namespace swarmbox
