// docs/reproduction.md #9: turning a whole scene (every pose and theta_d) changes nothing
// physical, so it must not change the outcome. Law (11) as printed fails that; the invariant
// form (`controller.form: invariant`, the default) turns with the scene.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim/run/simulation.hpp"
#include "tests/sim/paper_scenarios.hpp"

namespace swarmbox {
namespace {

constexpr double pi = std::numbers::pi;

/// `s` in the given form on `physics`, turned by psi about the origin: poses (x, y turned,
/// theta + psi) and, for a law that has one, theta_d + psi.
Scenario turned(Scenario s, const char* form, double psi, Physics physics) {
  s.physics = physics;
  s.controller.parameters.set_choice("form", form);
  const double c = std::cos(psi), sn = std::sin(psi);
  for (Pose& p : s.poses) p = {c * p.x - sn * p.y, sn * p.x + c * p.y, p.theta + psi};
  if (s.controller.parameters.has("theta_d"))
    s.controller.parameters.set("theta_d", s.controller.parameters.number("theta_d") + psi);
  return s;
}

/// Fig. 3 (law (11)) turned by psi.
Scenario turned_fig3(const char* form, double psi, Physics physics = Physics::kinematic) {
  return turned(testing::fig3(), form, psi, physics);
}

/// The run's final positions turned back by -psi.
std::vector<Eigen::Vector2d> final_positions_turned_back(const RunResult& result, double psi) {
  const Recording& r = result.recording;
  const double c = std::cos(psi), sn = std::sin(psi);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < r.robot_count; ++i) {
    const RobotSample& p = r.at(r.sample_count() - 1, i);
    out.emplace_back(c * p.x + sn * p.y, -sn * p.x + c * p.y);
  }
  return out;
}

bool on_heading(const Metrics& m) {
  return m.formation_error <= m.tolerance && m.heading_error && *m.heading_error < 0.05;
}

// Angles at which the printed form misses (scripts/frame-rotation.py, docs/reproduction.md #9).
constexpr double kPrintedMisses[] = {20.0, 200.0, 305.0};  // deg

TEST(FrameRotation, PrintedFormOfLaw11DependsOnTheFrame) {
  ASSERT_TRUE(on_heading(run_scenario(turned_fig3("printed", 0.0)).metrics));
  for (double degrees : kPrintedMisses) {
    const Metrics m = run_scenario(turned_fig3("printed", degrees * pi / 180)).metrics;
    EXPECT_FALSE(on_heading(m)) << "psi = " << degrees << " deg";
    EXPECT_FALSE(m.converged) << "psi = " << degrees << " deg";
  }
}

TEST(FrameRotation, InvariantFormTurnsWithTheSceneOnKinematic) {
  const RunResult reference = run_scenario(turned_fig3("invariant", 0.0));
  ASSERT_TRUE(on_heading(reference.metrics));
  ASSERT_TRUE(reference.metrics.converged);
  const std::vector<Eigen::Vector2d> expected = final_positions_turned_back(reference, 0.0);
  std::vector<double> angles(std::begin(kPrintedMisses), std::end(kPrintedMisses));
  for (int k = 0; k < 8; ++k) angles.push_back(45.0 * k + 7.0);
  for (double degrees : angles) {
    const double psi = degrees * pi / 180;
    const RunResult turned = run_scenario(turned_fig3("invariant", psi));
    EXPECT_TRUE(on_heading(turned.metrics)) << "psi = " << degrees << " deg";
    EXPECT_TRUE(turned.metrics.converged) << "psi = " << degrees << " deg";
    const std::vector<Eigen::Vector2d> back = final_positions_turned_back(turned, psi);
    for (std::size_t i = 0; i < back.size(); ++i)
      EXPECT_LT((back[i] - expected[i]).norm(), 1e-4) << "psi = " << degrees << " deg, robot " << i;
  }
}

TEST(FrameRotation, BoundedFormIsTheTravelDefaultInvariantTheOthers) {
  // Law (11) defaults to the bounded form (docs/reproduction.md #14), (6) and (9) to invariant.
  Scenario s = testing::fig3();
  s.controller.set_law("formation_travel");
  EXPECT_EQ(s.controller.parameters.choice_name("form"), "bounded");
  s.controller.set_law("formation");
  EXPECT_EQ(s.controller.parameters.choice_name("form"), "invariant");
  s.controller.set_law("rendezvous");
  EXPECT_EQ(s.controller.parameters.choice_name("form"), "invariant");
}

TEST(FrameRotation, InvariantFormStartsHeadingsWithinPiOfThetaD) {
  // Robot 0 a whole turn ahead: the same pose. The printed form integrates from 45 deg + 360 deg
  // and ends elsewhere (docs/reproduction.md #8); the invariant form starts it within pi of
  // theta_d, so the run is the one from 45 deg.
  Scenario plain = turned_fig3("invariant", 0.0);
  Scenario turn = plain;
  turn.poses[0].theta += 2 * pi;
  const RunResult a = run_scenario(plain), b = run_scenario(turn);
  const Recording &ra = a.recording, &rb = b.recording;
  for (int i = 0; i < ra.robot_count; ++i) {
    EXPECT_NEAR(ra.at(ra.sample_count() - 1, i).x, rb.at(rb.sample_count() - 1, i).x, 1e-6);
    EXPECT_NEAR(ra.at(ra.sample_count() - 1, i).y, rb.at(rb.sample_count() - 1, i).y, 1e-6);
  }
  EXPECT_NEAR(rb.at(0, 0).theta, pi / 4, 1e-12);
}

TEST(FrameRotation, InvariantFormReachesTheFormationOnBox2dFromTurnedScenes) {
  for (double degrees : {0.0, 20.0, 130.0, 200.0, 305.0}) {
    const Metrics m =
        run_scenario(turned_fig3("invariant", degrees * pi / 180, Physics::box2d)).metrics;
    EXPECT_TRUE(on_heading(m)) << "psi = " << degrees << " deg";
  }
}

/// Fig. 2 (rendezvous (6), no theta_d) turned by psi.
Scenario turned_fig2(const char* form, double psi, Physics physics = Physics::kinematic) {
  return turned(testing::fig2(), form, psi, physics);
}

double farthest_turned_back(const RunResult& turned, double psi, const RunResult& reference) {
  const std::vector<Eigen::Vector2d> back = final_positions_turned_back(turned, psi);
  const std::vector<Eigen::Vector2d> expected = final_positions_turned_back(reference, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < back.size(); ++i)
    worst = std::max(worst, (back[i] - expected[i]).norm());
  return worst;
}

TEST(FrameRotation, PrintedRendezvousMeetsElsewhereWhenTheSceneTurnsInvariantDoesNot) {
  // scripts/frame-rotation.py --scenario paper/fig2: every rotation gathers in both forms, but
  // the printed form's meeting point, turned back, lies up to 10 m from the unturned run's.
  const RunResult printed = run_scenario(turned_fig2("printed", 0.0));
  const RunResult invariant = run_scenario(turned_fig2("invariant", 0.0));
  ASSERT_TRUE(printed.metrics.converged);
  ASSERT_TRUE(invariant.metrics.converged);
  for (double degrees : {48.37, 87.39, 194.26, 342.89}) {
    const double psi = degrees * pi / 180;
    const RunResult p = run_scenario(turned_fig2("printed", psi));
    const RunResult v = run_scenario(turned_fig2("invariant", psi));
    EXPECT_TRUE(p.metrics.converged) << "psi = " << degrees << " deg";
    EXPECT_TRUE(v.metrics.converged) << "psi = " << degrees << " deg";
    EXPECT_GT(farthest_turned_back(p, psi, printed), 1.0) << "psi = " << degrees << " deg";
    EXPECT_LT(farthest_turned_back(v, psi, invariant), 1e-3) << "psi = " << degrees << " deg";
  }
}

}  // namespace
}  // namespace swarmbox
