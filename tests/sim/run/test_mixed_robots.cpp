// Mixed robots (robots.groups): each backend, the ray sensor, the metrics and summary.json use
// each robot's own model.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/physics/box2d/box2d_backend.hpp"
#include "sim/physics/kinematic/kinematic_backend.hpp"
#include "sim/run/output.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"
#include "sim/sensing/ray_sensor.hpp"

namespace swarmbox {
namespace {

class NoLoop : public ClosedLoop {
 public:
  void commands(std::span<const RobotState>, std::span<UnicycleCommand>) const override {}
};

/// Holds one command for every robot (the kinematic backend evaluates its loop inside the
/// period).
class Held : public ClosedLoop {
 public:
  explicit Held(UnicycleCommand c) : c_(c) {}
  void commands(std::span<const RobotState>, std::span<UnicycleCommand> out) const override {
    for (UnicycleCommand& o : out) o = c_;
  }

 private:
  UnicycleCommand c_;
};

/// A slow small robot (group 0) and a fast large one (group 1), far apart.
Scenario small_and_large(const std::string& physics, const std::string& extra = "") {
  return load_scenario_text(
      "physics: " + physics + "\n" + extra +
          "robots:\n  groups:\n"
          "    - {model: {radius: 0.15, mass: 2, max_wheel_speed: 0.5}, poses: [[0, 0, 0]]}\n"
          "    - {model: {radius: 0.5, wheel_base: 0.8, mass: 30, max_wheel_speed: 2, "
          "max_wheel_force: 200}, poses: [[0, 5, 0]]}\n",
      "t.yaml");
}

void drive(Backend& backend, UnicycleCommand command, int steps) {
  const std::vector<UnicycleCommand> commands(backend.states().size(), command);
  Held loop(command);
  for (int s = 0; s < steps; ++s) backend.advance(0.01, commands, loop);
}

TEST(MixedRobots, Box2dBodiesHaveEachRobotsRadiusAndMass) {
  const Scenario s = small_and_large("box2d");
  Box2dBackend backend(s);
  const b2Body* small = backend.world().robot(0);
  const b2Body* large = backend.world().robot(1);
  EXPECT_NEAR(small->GetFixtureList()->GetShape()->m_radius, 0.15, 1e-6);
  EXPECT_NEAR(large->GetFixtureList()->GetShape()->m_radius, 0.5, 1e-6);
  EXPECT_NEAR(small->GetMass(), 2.0, 1e-4);
  EXPECT_NEAR(large->GetMass(), 30.0, 1e-3);
}

TEST(MixedRobots, Box2dWheelLimitCapsEachRobotAtItsOwn) {
  Box2dBackend backend(small_and_large("box2d"));
  drive(backend, {1.0, 0.0}, 300);                // 3 s at 1 m/s asked of both
  EXPECT_NEAR(backend.states()[0].u, 0.5, 0.02);  // its 0.5 m/s wheels
  EXPECT_NEAR(backend.states()[1].u, 1.0, 0.02);  // its 2 m/s wheels allow all of it
  // The turn rate of a given wheel speed difference is the robot's own wheel base's: asked
  // (0, omega = 1), the large robot's wheels are at +-0.4 m/s, the small one's at +-0.15.
  Box2dBackend turning(small_and_large("box2d"));
  drive(turning, {0.0, 1.0}, 200);
  EXPECT_NEAR(turning.states()[0].omega, 1.0, 0.02);
  EXPECT_NEAR(turning.states()[1].omega, 1.0, 0.02);
  drive(turning, {0.0, 5.0}, 200);  // small: 0.75 m/s > 0.5 -> omega = 0.5 / 0.15 = 3.33
  EXPECT_NEAR(turning.states()[0].omega, 0.5 / 0.15, 0.05);
  EXPECT_NEAR(turning.states()[1].omega, 5.0, 0.05);  // large: 2 m/s = 5 x 0.4, at its limit
}

TEST(MixedRobots, GroupSaturationScalesTheTeamByTheSmallestOwnFactor) {
  // Asked 1 m/s, the small robot can do half of it: the whole team goes at half speed.
  for (const char* physics : {"box2d", "kinematic"}) {
    SCOPED_TRACE(physics);
    const std::string model = "kinematic: {saturate: true}\n";
    Scenario s = small_and_large(physics, model);
    s.model.saturation = WheelSaturation::group;
    for (RobotGroup& g : s.groups) g.model.saturation = WheelSaturation::group;
    const auto backend = make_backend(s);
    drive(*backend, {1.0, 0.0}, 300);
    EXPECT_NEAR(backend->states()[0].u, 0.5, 0.02);
    EXPECT_NEAR(backend->states()[1].u, 0.5, 0.02);
  }
}

TEST(MixedRobots, KinematicSaturatesEachRobotAtItsOwnWheelLimit) {
  const auto backend = make_backend(small_and_large("kinematic", "kinematic: {saturate: true}\n"));
  drive(*backend, {1.0, 0.0}, 100);
  EXPECT_NEAR(backend->states()[0].x, 0.5, 1e-9);  // 1 s at its 0.5 m/s
  EXPECT_NEAR(backend->states()[1].x, 1.0, 1e-9);  // 1 s at the full 1 m/s
}

TEST(MixedRobots, KinematicContactsUseEachPairsRadii) {
  // Centres 0.5 m apart: radii 0.2 + 0.2 do not touch; 0.2 + 0.4 overlap.
  const auto pair = [](double r0, double r1) {
    return load_scenario_text(
        "physics: kinematic\nrobots:\n  groups:\n    - {model: {radius: " + std::to_string(r0) +
            "}, poses: [[0, 0, 0]]}\n    - {model: {radius: " + std::to_string(r1) +
            "}, poses: [[0.5, 0, 0]]}\n",
        "t.yaml");
  };
  EXPECT_EQ(make_backend(pair(0.2, 0.2))->counters().robot_contacts, 0);
  EXPECT_EQ(make_backend(pair(0.2, 0.4))->counters().robot_contacts, 1);
  EXPECT_EQ(make_backend(pair(0.4, 0.2))->counters().robot_contacts, 1);
}

TEST(MixedRobots, RaysHitEachRobotAtItsOwnRadius) {
  // Robot 0 looks along +x at robot 1 (radius 0.6) 3 m away and along +y at robot 2 (0.1).
  const Scenario s = load_scenario_text(
      "physics: kinematic\navoidance: {}\nsensor: {rays: 4, range: 5, detect_robots: true}\n"
      "robots:\n  groups:\n    - {poses: [[0, 0, 0]]}\n"
      "    - {model: {radius: 0.6}, poses: [[3, 0, 0]]}\n"
      "    - {model: {radius: 0.1}, poses: [[0, 4, 0]]}\n",
      "t.yaml");
  RaySensor sensor(s);
  std::vector<RobotState> states;
  for (const Pose& p : s.poses) states.push_back({p.x, p.y, p.theta, 0.0, 0.0, 0.0});
  std::vector<ObstacleReading> readings(3);
  std::vector<double> ranges(3 * 4);
  sensor.scan(states, 0, readings, ranges);
  EXPECT_NEAR(ranges[0], 3.0 - 0.6, 1e-9);  // beam 0: +x
  EXPECT_NEAR(ranges[1], 4.0 - 0.1, 1e-9);  // beam 1: +y
  EXPECT_NEAR(readings[0].distance, 2.4, 1e-9);
}

TEST(MixedRobots, MinClearanceIsTheSmallestGapByEachPairsRadiiAndTheSummaryListsTheModels) {
  // Robots 0-1 are 1.0 m apart (radii 0.1, 0.1: gap 0.8); robots 1-2 are 1.2 m apart (0.1 and
  // 0.9: gap 0.2). The nearest centre is not the nearest surface.
  const Scenario s = load_scenario_text(
      "physics: kinematic\nduration: 0.05\ncontroller: {law: rendezvous}\n"
      "robots:\n  groups:\n    - {model: {radius: 0.1}, poses: [[0, 0, 0], [1, 0, 0]]}\n"
      "    - {model: {radius: 0.9, wheel_base: 1.2, mass: 50}, poses: [[2.2, 0, 0]]}\n",
      "t.yaml");
  Simulation sim(s);
  const std::vector<UnicycleCommand> rest(3, UnicycleCommand{0.0, 0.0});
  while (!sim.done()) sim.step(rest);
  const RunResult result = sim.finish();
  ASSERT_TRUE(result.metrics.min_separation);
  EXPECT_NEAR(*result.metrics.min_separation, 1.0, 1e-12);
  ASSERT_TRUE(result.metrics.min_clearance);
  EXPECT_NEAR(*result.metrics.min_clearance, 0.2, 1e-12);
  const std::string json = summary_json(s, result);
  EXPECT_NE(json.find("\"min_clearance\": 0.2"), std::string::npos) << json;
  EXPECT_NE(json.find("{\"id\": 0, \"group\": 0, \"radius\": 0.1, \"wheel_base\": 0.3"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("{\"id\": 2, \"group\": 1, \"radius\": 0.9, \"wheel_base\": 1.2, "
                      "\"max_wheel_speed\": 2, \"mass\": 50, \"footprint\": false}"),
            std::string::npos)
      << json;
  // One model: neither key (the outputs of every single-model scenario are unchanged).
  const Scenario one = load_scenario_text(
      "physics: kinematic\nduration: 0.05\nrobots: {poses: [[0, 0, 0], [1, 0, 0]]}\n", "t.yaml");
  const std::string plain = summary_json(one, run_scenario(one));
  EXPECT_EQ(plain.find("robot_models"), std::string::npos);
  EXPECT_EQ(plain.find("min_clearance"), std::string::npos);
}

}  // namespace
}  // namespace swarmbox
