// The kinematic backend's sampled-data integrator (`kinematic.integrator: hold`): the exact arc of
// a held (u, omega), which integrator a team gets, its error against the adaptive closed loop on
// a small team, and the key's validation.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/physics/kinematic/kinematic_backend.hpp"
#include "sim/run/simulation.hpp"
#include "tests/sim/paper_scenarios.hpp"
#include "tests/sim/scenario/scenario_errors.hpp"

namespace swarmbox {
namespace {

constexpr double kPi = std::numbers::pi;

class NoLoop : public ClosedLoop {
 public:
  void commands(std::span<const RobotState>, std::span<UnicycleCommand>) const override {
    ADD_FAILURE() << "the hold integrator evaluated the loop inside a period";
  }
};

struct Pose3 {
  double x, y, theta;
};

Pose3 arc(Pose3 p, double u, double omega, double dt) {
  unicycle_arc(p.x, p.y, p.theta, u, omega, dt);
  return p;
}

TEST(UnicycleArc, MatchesTheClosedFormCircle) {
  // x(t) = x0 + u/w (sin(th0 + w t) - sin th0), y(t) = y0 - u/w (cos(th0 + w t) - cos th0).
  for (double omega : {1.3, -0.7, 4.0, 25.0}) {
    const double u = 0.7, dt = 0.5, x0 = 1.0, y0 = 2.0, th0 = 0.3;
    const Pose3 p = arc({x0, y0, th0}, u, omega, dt);
    EXPECT_NEAR(p.x, x0 + u / omega * (std::sin(th0 + omega * dt) - std::sin(th0)), 1e-14);
    EXPECT_NEAR(p.y, y0 - u / omega * (std::cos(th0 + omega * dt) - std::cos(th0)), 1e-14);
    EXPECT_DOUBLE_EQ(p.theta, th0 + omega * dt);
  }
}

TEST(UnicycleArc, IsExactSoManyShortArcsMakeOneLongOne) {
  // Exact integration composes: 1,000 arcs of dt / 1000 end where one arc of dt does, and every
  // point stays on the circle of radius u / omega about the same centre.
  const double u = 1.5, omega = 0.8, dt = 2.0;
  const Pose3 start{-3.0, 4.0, 2.0};
  const double cx = start.x - u / omega * std::sin(start.theta);
  const double cy = start.y + u / omega * std::cos(start.theta);
  Pose3 p = start;
  for (int k = 0; k < 1000; ++k) {
    p = arc(p, u, omega, dt / 1000);
    ASSERT_NEAR(std::hypot(p.x - cx, p.y - cy), u / omega, 1e-12);
  }
  const Pose3 once = arc(start, u, omega, dt);
  EXPECT_NEAR(p.x, once.x, 1e-12);
  EXPECT_NEAR(p.y, once.y, 1e-12);
  EXPECT_NEAR(p.theta, once.theta, 1e-12);
}

TEST(UnicycleArc, StraightLineAsTheTurnRateVanishes) {
  const Pose3 start{1.0, -1.0, 0.4};
  const double u = 2.0, dt = 0.1;
  const Pose3 line = arc(start, u, 0.0, dt);  // no 0/0
  EXPECT_DOUBLE_EQ(line.x, start.x + u * dt * std::cos(start.theta));
  EXPECT_DOUBLE_EQ(line.y, start.y + u * dt * std::sin(start.theta));
  EXPECT_EQ(line.theta, start.theta);
  // Across the series' switch (|omega dt / 2| = 1e-3) the arc is continuous and matches the
  // closed form, whose cancellation costs ~1e-16 / (omega dt) there.
  for (double omega : {1e-12, 1e-6, 0.019999, 0.020001, 0.05}) {
    const Pose3 p = arc(start, u, omega, dt);
    const double th1 = start.theta + omega * dt;
    EXPECT_NEAR(p.x, start.x + u / omega * (std::sin(th1) - std::sin(start.theta)),
                1e-16 / (omega * dt) + 1e-15)
        << omega;
    EXPECT_NEAR(p.y, start.y - u / omega * (std::cos(th1) - std::cos(start.theta)),
                1e-16 / (omega * dt) + 1e-15)
        << omega;
    // ... and leaves the straight line by about half the turn: u dt (omega dt / 2), to 1 %
    const double lean = 0.5 * u * dt * omega * dt;
    EXPECT_NEAR(std::hypot(p.x - line.x, p.y - line.y), lean, 0.01 * lean + 1e-16) << omega;
  }
}

Scenario one_robot() {
  Scenario scenario;
  scenario.physics = Physics::kinematic;
  scenario.poses = {{0.5, -0.5, kPi / 3}};
  scenario.kinematic.integrator = KinematicIntegrator::hold;
  return scenario;
}

TEST(HoldIntegrator, HoldsTheCommandAndMovesAlongItsArc) {
  const Scenario scenario = one_robot();
  const auto backend = make_kinematic_backend(scenario);
  EXPECT_FALSE(backend->evaluates_loop_within_period());
  NoLoop loop;
  const std::vector<UnicycleCommand> command{{0.8, -1.1}};
  Pose3 expected{0.5, -0.5, kPi / 3};
  for (int k = 0; k < 100; ++k) {
    backend->advance(0.01, command, loop);
    expected = arc(expected, 0.8, -1.1, 0.01);
  }
  const RobotState& s = backend->states()[0];
  EXPECT_DOUBLE_EQ(s.x, expected.x);
  EXPECT_DOUBLE_EQ(s.y, expected.y);
  EXPECT_DOUBLE_EQ(s.theta, expected.theta);
  EXPECT_EQ(s.u, 0.8);  // the achieved velocities are the held command
  EXPECT_EQ(s.omega, -1.1);
  // ... a quarter of the circle of radius 0.8 / 1.1 about the centre, as the closed form says
  const double r = 0.8 / 1.1;
  const double cx = 0.5 + r * std::sin(kPi / 3), cy = -0.5 - r * std::cos(kPi / 3);
  EXPECT_NEAR(std::hypot(s.x - cx, s.y - cy), r, 1e-12);
}

TEST(HoldIntegrator, SaturatesTheHeldCommandWhenAsked) {
  Scenario scenario = one_robot();
  scenario.kinematic.saturate = true;  // max wheel speed 2 m/s, b = 0.3 m: |u| + |w| 0.15 <= 2
  const auto backend = make_kinematic_backend(scenario);
  NoLoop loop;
  const std::vector<UnicycleCommand> command{{3.0, 2.0}};
  backend->advance(0.01, command, loop);
  const RobotState& s = backend->states()[0];
  EXPECT_NEAR(std::abs(s.u) + 0.15 * std::abs(s.omega), 2.0, 1e-12);
  EXPECT_NEAR(s.omega / s.u, 2.0 / 3.0, 1e-12);  // the curvature kept
}

TEST(HoldIntegrator, NonFiniteCommandIsARuntimeFailure) {
  const auto backend = make_kinematic_backend(one_robot());
  NoLoop loop;
  const std::vector<UnicycleCommand> command{{std::nan(""), 0.0}};
  EXPECT_THROW(backend->advance(0.01, command, loop), RuntimeFailure);
}

TEST(KinematicIntegratorChoice, AutomaticIsAdaptiveUpToTheThresholdAndHoldAbove) {
  Scenario scenario = testing::fig3();                                       // 4 robots
  EXPECT_EQ(scenario.kinematic.integrator, KinematicIntegrator::automatic);  // the default
  EXPECT_TRUE(make_kinematic_backend(scenario)->evaluates_loop_within_period());
  scenario.kinematic.adaptive_up_to = 3;
  EXPECT_FALSE(make_kinematic_backend(scenario)->evaluates_loop_within_period());
  scenario.kinematic.integrator = KinematicIntegrator::rk4;  // explicit: whatever the size
  EXPECT_TRUE(make_kinematic_backend(scenario)->evaluates_loop_within_period());
  scenario.kinematic.adaptive_up_to = 1000;
  scenario.kinematic.integrator = KinematicIntegrator::hold;
  EXPECT_FALSE(make_kinematic_backend(scenario)->evaluates_loop_within_period());
}

double largest_final_distance(const Recording& a, const Recording& b) {
  double largest = 0.0;
  const int ka = a.sample_count() - 1, kb = b.sample_count() - 1;
  for (int i = 0; i < a.robot_count; ++i)
    largest =
        std::max(largest, std::hypot(a.at(ka, i).x - b.at(kb, i).x, a.at(ka, i).y - b.at(kb, i).y));
  return largest;
}

TEST(HoldIntegrator, FirstOrderErrorAgainstTheAdaptiveClosedLoopOnFig3) {
  // Fig. 3 (4 robots, 40 s): the sampled-data run against the continuous closed loop (adaptive,
  // tolerance 1e-6, the default). A zero-order hold is first-order in dt: halving dt halves the
  // largest difference of the final positions. Measured: 0.252 m at dt 0.01, 0.127 m at 0.005
  // (the formation the same, the travelling ring's phase along its path a little behind).
  Scenario scenario = testing::fig3();
  double previous = 0.0;
  for (double dt : {0.01, 0.005}) {
    scenario.dt = dt;
    scenario.kinematic.integrator = KinematicIntegrator::adaptive;
    const RunResult adaptive = run_scenario(scenario);
    scenario.kinematic.integrator = KinematicIntegrator::hold;
    const RunResult hold = run_scenario(scenario);
    const double error = largest_final_distance(adaptive.recording, hold.recording);
    EXPECT_LT(error, 0.3 * dt / 0.01) << "dt " << dt;
    EXPECT_GT(error, 0.0) << "dt " << dt;  // a different model: it does differ
    EXPECT_TRUE(hold.metrics.converged) << "dt " << dt;
    if (previous > 0.0) {
      EXPECT_NEAR(error / previous, 0.5, 0.1);
    }
    previous = error;
  }
}

TEST(KinematicIntegratorKey, LoadsEachNameAndRejectsTyposWithTheClosestName) {
  const std::string robots = "robots:\n  poses:\n    - [0, 0, 0]\n    - [2, 0, 0]\n";
  for (const auto& [name, value] :
       {std::pair{"auto", KinematicIntegrator::automatic},
        std::pair{"adaptive", KinematicIntegrator::adaptive},
        std::pair{"rk4", KinematicIntegrator::rk4}, std::pair{"hold", KinematicIntegrator::hold}})
    EXPECT_EQ(load_scenario_text(robots + "kinematic: {integrator: " + name + "}\n", "test.yaml")
                  .kinematic.integrator,
              value)
        << name;
  const auto errors = testing::errors_of(robots + "kinematic: {integrator: hld}\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0],
            "test.yaml:5:25: kinematic.integrator: expected one of auto, adaptive, rk4, hold, got "
            "\"hld\", did you mean `hold`?");
}

}  // namespace
}  // namespace swarmbox
