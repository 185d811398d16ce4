// The control stage's shortcuts give what the plain evaluation gives: a rebranch() at the poses
// jump_due() was last asked about reuses its angles (and only there), and Section V's supervisor,
// which computes alpha_o only where it is read, still gives law (14)'s command to a robot that
// its dwell keeps in avoidance with no obstacle in range.
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/laws.hpp"
#include "sim/run/control_stage.hpp"
#include "sim/scenario/scenario_yaml.hpp"
#include "sim/sensing/graph.hpp"

namespace swarmbox {
namespace {

/// Two robots, robot 0 hearing robot 1; law (9) as printed with atan2's bearing, whose jump
/// (robot 1 crossing the ray behind robot 0) the kinematic backend holds and locates.
Scenario two_robots(const std::string& extra = "") {
  return load_scenario_text(R"(duration: 1
dt: 0.01
physics: kinematic
robots:
  poses: [[0, 0, 0], [-2, 0.1, 0]]
graph: {edges: [[0, 1], [1, 0]]}
controller: {law: formation, form: printed, bearing: atan2, c: 2.25}
)" + extra,
                            "control_stage.yaml");
}

/// Robot 1 at (-2, y), robot 0 at the origin: its bearing from robot 0 is near +pi for y > 0 and
/// near -pi for y < 0 (a jump of 2 pi between the two).
std::vector<RobotState> with_robot1_at(double y) {
  return {{0.0, 0.0, 0.2, 0.0, 0.0, 0.0}, {-2.0, y, -0.1, 0.0, 0.0, 0.0}};
}

std::vector<UnicycleCommand> commands_at(const ControlStage& stage,
                                         const std::vector<RobotState>& states) {
  std::vector<UnicycleCommand> out(states.size());
  stage.commands(states, out);
  return out;
}

void expect_same(const std::vector<UnicycleCommand>& a, const std::vector<UnicycleCommand>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].u, b[i].u) << "robot " << i;
    EXPECT_EQ(a[i].omega, b[i].omega) << "robot " << i;
  }
}

TEST(ControlStage, RebranchAfterJumpDueAtTheSamePosesGivesTheFreshBranches) {
  const Scenario s = two_robots();
  const CommunicationGraph graph(s);
  const std::vector<RobotState> start = with_robot1_at(0.1), crossed = with_robot1_at(-0.1),
                                later = with_robot1_at(-0.12);
  std::vector<UnicycleCommand> commands(2);
  // The stage as the integrator drives it: asked whether a jump is due, then rebranched there.
  ControlStage asked(s, graph, /*within_period=*/true);
  asked.run(start, {}, {}, {}, 0.0, commands);
  ASSERT_TRUE(asked.jump_due(crossed));  // robot 1 crossed the ray behind robot 0
  asked.rebranch(crossed);
  // A stage rebranched there without the question: every angle computed afresh.
  ControlStage fresh(s, graph, true);
  fresh.run(start, {}, {}, {}, 0.0, commands);
  fresh.rebranch(crossed);
  EXPECT_FALSE(asked.jump_due(later));
  EXPECT_FALSE(fresh.jump_due(later));
  expect_same(commands_at(asked, later), commands_at(fresh, later));
  // (The rebranch matters: on the branch held from the start, omega differs by 2 pi k_d.)
  ControlStage held(s, graph, true);
  held.run(start, {}, {}, {}, 0.0, commands);
  EXPECT_NE(commands_at(held, later)[0].omega, commands_at(fresh, later)[0].omega);
}

TEST(ControlStage, RebranchAtOtherPosesThanJumpDueComputesItsOwnAngles) {
  const Scenario s = two_robots();
  const CommunicationGraph graph(s);
  const std::vector<RobotState> start = with_robot1_at(0.1), crossed = with_robot1_at(-0.1);
  std::vector<UnicycleCommand> commands(2);
  ControlStage asked(s, graph, true);
  asked.run(start, {}, {}, {}, 0.0, commands);
  ASSERT_TRUE(asked.jump_due(crossed));
  asked.rebranch(start);  // not where jump_due looked: its angles (near -pi) must not be used
  ControlStage fresh(s, graph, true);
  fresh.run(start, {}, {}, {}, 0.0, commands);
  fresh.rebranch(start);
  expect_same(commands_at(asked, crossed), commands_at(fresh, crossed));
  EXPECT_TRUE(asked.jump_due(crossed));  // still on the branch near +pi
  // The next period starting where jump_due() was last asked (as the integrator's last step
  // ends): its angles are reused there, and give a fresh stage's branches.
  ControlStage next(s, graph, true), next_fresh(s, graph, true);
  next.run(start, {}, {}, {}, 0.0, commands);
  next_fresh.run(start, {}, {}, {}, 0.0, commands);
  ASSERT_TRUE(next.jump_due(crossed));
  std::vector<UnicycleCommand> a(2), b(2);
  next.run(crossed, {}, {}, {}, s.dt, a);
  next_fresh.run(crossed, {}, {}, {}, s.dt, b);
  expect_same(a, b);
  expect_same(commands_at(next, with_robot1_at(-0.12)),
              commands_at(next_fresh, with_robot1_at(-0.12)));
  EXPECT_FALSE(next.jump_due(with_robot1_at(-0.12)));
}

TEST(ControlStage, JumpDueDecidesFarFromTheHeldBranchByWholePeriods) {
  // jump_due() skips angle_on_branch within a quarter period of the held branch; beyond it
  // the angle jumps only when it is more than half a period away. Edge 0 <- 1 holds ~ pi (the
  // comments give its angle), edge 1 <- 0 ~ -0.05, its angle the other's minus pi (or plus pi).
  const Scenario s = two_robots();
  const CommunicationGraph graph(s);
  std::vector<UnicycleCommand> commands(2);
  ControlStage stage(s, graph, true);
  stage.run(with_robot1_at(0.1), {}, {}, {}, 0.0, commands);  // branch of edge 0 <- 1: ~ pi
  const auto robot1_at = [](double x, double y) {
    return std::vector<RobotState>{{0.0, 0.0, 0.2, 0.0, 0.0, 0.0}, {x, y, -0.1, 0.0, 0.0, 0.0}};
  };
  EXPECT_FALSE(stage.jump_due(robot1_at(-2.0, 0.3)));  // ~ pi - 0.15: near the branch
  EXPECT_FALSE(stage.jump_due(robot1_at(0.3, 2.0)));   // ~ pi/2 - 0.15: over a quarter away
  EXPECT_FALSE(stage.jump_due(robot1_at(0.5, 0.01)));  // ~ 0.02: just under half a period
  EXPECT_TRUE(stage.jump_due(robot1_at(0.5, -0.3)));   // ~ -0.54: more than half a period
  EXPECT_TRUE(stage.jump_due(robot1_at(-2.0, -0.1)));  // ~ -pi + 0.05: across the ray behind
}

TEST(ControlStage, DwellKeepsAvoidanceWithLaw14sCommandWhenNoObstacleIsInRange) {
  const Scenario s = two_robots(
      "avoidance: {strategy: paper, r_detection: 1.0, min_dwell: 1.0, k_u: 0.7}\n"
      "sensor: {rays: 8, range: 2.0}\n");
  const CommunicationGraph graph(s);
  ControlStage stage(s, graph, /*within_period=*/false);
  std::vector<RobotState> states = with_robot1_at(0.1);
  states[0].u = 0.5;  // moving towards what it sees ahead: detection_sec5 holds
  std::vector<ObstacleReading> readings(2);
  readings[0] = {true, 0.5, {0.5 * std::cos(0.2), 0.5 * std::sin(0.2)}};
  const std::vector<double> ranges(16, std::numeric_limits<double>::infinity());
  std::vector<UnicycleCommand> commands(2);
  stage.run(states, readings, ranges, {}, 0.0, commands);
  ASSERT_TRUE(stage.avoiding(0));
  EXPECT_FALSE(stage.avoiding(1));
  EXPECT_NEAR(commands[0].u, 0.0, 1e-12);  // alpha_o = 0: law (14) turns, does not advance
  EXPECT_EQ(commands[0].omega, 1.0);
  // Next period nothing is detected (robot 0's obstacle out of range, another one beyond
  // r_exit), yet the dwell holds avoidance: law (14) at the reading's d_o.
  readings[0] = {false, std::numeric_limits<double>::infinity(), {0.0, 0.4}};
  readings[1] = {true, 1.5, {1.5, 0.0}};
  stage.run(states, readings, ranges, {}, s.dt, commands);
  ASSERT_TRUE(stage.avoiding(0));
  EXPECT_FALSE(stage.avoiding(1));
  double alpha_o = alpha_o_of({0.0, 0.4}, 0.2);
  if (s.avoidance.alpha == AlphaConvention::obstacle_to_heading) alpha_o = -alpha_o;
  const UnicycleCommand expected = avoidance_eq14(alpha_o, 0.7);
  EXPECT_NE(expected.u, 0.0);
  EXPECT_EQ(commands[0].u, expected.u);
  EXPECT_EQ(commands[0].omega, expected.omega);
  EXPECT_FALSE(std::isnan(commands[1].omega));  // robot 1 follows its law
}

}  // namespace
}  // namespace swarmbox
