// The paper's figures on the kinematic backend (the reference for the equations), and the
// findings of docs/reproduction.md that they show.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "controllers/laws.hpp"
#include "sim/base/errors.hpp"
#include "sim/run/formation_metrics.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"
#include "sim/sensing/graph.hpp"
#include "tests/sim/paper_scenarios.hpp"

namespace swarmbox {
namespace {

using testing::fig2;
using testing::fig3;
using testing::fig5;
constexpr double pi = std::numbers::pi;

std::vector<Eigen::Vector2d> positions_at(const Recording& r, int k) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < r.robot_count; ++i) p.emplace_back(r.at(k, i).x, r.at(k, i).y);
  return p;
}

std::vector<Eigen::Vector2d> final_positions(const Recording& r) {
  return positions_at(r, r.sample_count() - 1);
}

int sample_at(const Recording& r, double t) {
  for (int k = 0; k < r.sample_count(); ++k)
    if (std::abs(r.time[k] - t) < 1e-9) return k;
  ADD_FAILURE() << "no sample at t = " << t;
  return r.sample_count() - 1;
}

TEST(KinematicFig2, RendezvousMeetsAtOnePointWithAtan2) {
  const Scenario scenario = fig2();
  const RunResult result = run_scenario(scenario);
  const auto p = positions_at(result.recording, sample_at(result.recording, 10.0));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) EXPECT_LT((p[i] - p[j]).norm(), 0.01);
  EXPECT_TRUE(result.metrics.converged);
  // The meeting point is not the centroid of the initial positions (docs/reproduction.md #1).
  const Eigen::Vector2d initial_centroid(11.0 / 4, -7.0 / 4);
  EXPECT_GT((p[0] - initial_centroid).norm(), 0.5);
}

TEST(KinematicFig2, LyapunovFunctionNeverIncreases) {
  const Scenario scenario = fig2();
  const RunResult result = run_scenario(scenario);
  const CommunicationGraph graph(scenario);
  double previous = lyapunov_V(graph, positions_at(result.recording, 0));
  EXPECT_GT(previous, 100.0);
  for (int k = 1; k < result.recording.sample_count(); ++k) {
    const double v = lyapunov_V(graph, positions_at(result.recording, k));
    EXPECT_LE(v, previous + 1e-9 * (1.0 + previous))
        << "V grew at t = " << result.recording.time[k];
    previous = v;
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(KinematicFig2, PrintedArctanBearingStacksTheRobotsOnAVerticalLine) {
  Scenario scenario = fig2();
  scenario.controller.parameters.set_choice("bearing", "arctan");
  scenario.duration = 20.0;
  const RunResult result = run_scenario(scenario);
  const auto p = final_positions(result.recording);
  double x_lo = p[0].x(), x_hi = p[0].x(), y_lo = p[0].y(), y_hi = p[0].y();
  for (const auto& q : p) {
    x_lo = std::min(x_lo, q.x()), x_hi = std::max(x_hi, q.x());
    y_lo = std::min(y_lo, q.y()), y_hi = std::max(y_hi, q.y());
  }
  // One vertical line (the arctan jump at x_j = x_i keeps omega chattering, so the line is a
  // few centimetres wide) ...
  EXPECT_LT(x_hi - x_lo, 0.05);
  EXPECT_GT(y_hi - y_lo, 1.0);  // ... not one point
  EXPECT_FALSE(result.metrics.converged);
}

TEST(KinematicFig3, RingClosesAtSqrtCHeadsToThetaDAndTravelsAtUd) {
  const Scenario scenario = fig3();
  const RunResult result = run_scenario(scenario);
  const auto p = final_positions(result.recording);
  const double spacing = std::sqrt(8.0);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR((p[i] - p[(i + 1) % 4]).norm(), spacing, 0.005 * spacing) << "edge " << i;
  const int last = result.recording.sample_count() - 1;
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(wrap_angle(result.recording.at(last, i).theta - pi / 4), 0.0, 0.005);
  EXPECT_NEAR(result.metrics.centroid_speed, 0.5, 0.005);
  EXPECT_TRUE(result.metrics.converged);
  ASSERT_TRUE(result.metrics.heading_error.has_value());
  EXPECT_LT(*result.metrics.heading_error, 0.005);
}

TEST(KinematicFig3, PrintedThetaDSignDoesNotTravel) {
  Scenario scenario = fig3();
  scenario.controller.parameters.set_choice("theta_d_sign", "printed");
  const RunResult result = run_scenario(scenario);
  EXPECT_LT(result.metrics.centroid_speed, 0.05);  // the spring term balances u_d
  ASSERT_TRUE(result.metrics.heading_error.has_value());
  EXPECT_GT(*result.metrics.heading_error, 0.5);
}

TEST(KinematicFig5, CyclicSensingClosesAPolygonOfSideOne) {
  const Scenario scenario = fig5();
  const RunResult result = run_scenario(scenario);
  const auto p = final_positions(result.recording);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR((p[i] - p[(i + 1) % 4]).norm(), 1.0, 0.01)
        << "robot " << i << " senses " << (i + 1) % 4;
  EXPECT_LT(group_diameter(p), 2.0);  // one pattern around a common point
}

TEST(KinematicFig5, NearestSensingPairsTheRobotsOff) {
  Scenario scenario = fig5();
  scenario.controller.sensing = Sensing::nearest;
  const RunResult result = run_scenario(scenario);
  const auto p = final_positions(result.recording);
  // Each robot's nearest robot is 1 m away, and nearest is mutual: two separate pairs.
  int pairs = 0;
  for (int i = 0; i < 4; ++i) {
    int nearest = -1;
    double best = 1e9;
    for (int j = 0; j < 4; ++j)
      if (j != i && (p[i] - p[j]).norm() < best) best = (p[i] - p[j]).norm(), nearest = j;
    EXPECT_NEAR(best, 1.0, 0.01);
    int back = -1;
    double back_best = 1e9;
    for (int j = 0; j < 4; ++j)
      if (j != nearest && (p[nearest] - p[j]).norm() < back_best)
        back_best = (p[nearest] - p[j]).norm(), back = j;
    pairs += back == i;
  }
  EXPECT_EQ(pairs, 4);
  EXPECT_GT(group_diameter(p), 5.0);  // the pairs stay apart
}

TEST(KinematicFormationEq9, CompleteGraphOfFourIsFrustrated) {
  Scenario scenario = testing::paper_scenario("formation", 40.0);
  const RunResult result = run_scenario(scenario);
  EXPECT_GT(result.metrics.formation_error, 0.5);  // docs/reproduction.md #4
  EXPECT_FALSE(result.metrics.converged);
}

TEST(KinematicIntegration, HalvingDtChangesFinalPositionsByLessThanOneCentimetre) {
  for (Scenario scenario : {fig2(), fig3(), fig5()}) {
    const auto coarse = final_positions(run_scenario(scenario).recording);
    scenario.dt /= 2;
    const auto fine = final_positions(run_scenario(scenario).recording);
    for (std::size_t i = 0; i < coarse.size(); ++i)
      EXPECT_LT((coarse[i] - fine[i]).norm(), 0.01)
          << scenario.controller.law().name << " robot " << i;
  }
}

TEST(KinematicIntegration, RobotOrderDoesNotChangeTheMotion) {
  // Reverse the robot order of fig. 2 (complete graph): the same four paths, relabelled.
  Scenario forward = fig2();
  Scenario reversed = forward;
  std::reverse(reversed.poses.begin(), reversed.poses.end());
  const RunResult a = run_scenario(forward);
  const RunResult b = run_scenario(reversed);
  const int k = sample_at(a.recording, 2.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(a.recording.at(k, i).x, b.recording.at(k, 3 - i).x, 1e-6);
    EXPECT_NEAR(a.recording.at(k, i).y, b.recording.at(k, 3 - i).y, 1e-6);
  }
}

TEST(KinematicIntegration, TwoRunsGiveIdenticalBytes) {
  for (const Scenario& scenario : {fig2(), fig3(), fig5()}) {
    std::ostringstream first, second;
    write_trajectory_csv(run_scenario(scenario).recording, first);
    write_trajectory_csv(run_scenario(scenario).recording, second);
    EXPECT_EQ(first.str(), second.str());
    EXPECT_GT(first.str().size(), 1000u);
  }
}

TEST(KinematicIntegration, StiffStartStaysFinite) {
  // Two robots started 1 cm apart with c = 8: k_d ~ -3000 at the start (docs/reproduction.md #7).
  Scenario scenario = testing::paper_scenario("formation", 5.0);
  scenario.poses = {{0.0, 0.0, 0.0}, {0.01, 0.0, pi}};
  const RunResult result = run_scenario(scenario);
  for (const RobotSample& s : result.recording.samples) {
    ASSERT_TRUE(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.theta));
    ASSERT_TRUE(std::isfinite(s.u) && std::isfinite(s.omega));
  }
  EXPECT_NEAR(result.metrics.formation_error, 0.0, 0.01);  // they part to sqrt(8) and stay
}

TEST(KinematicIntegration, OverlapsCountAsContacts) {
  // Rendezvous drives the points together: the footprints overlap, which kinematic counts.
  const RunResult result = run_scenario(fig2());
  EXPECT_GT(result.metrics.robot_contacts, 0);
  ASSERT_TRUE(result.metrics.min_separation.has_value());
  EXPECT_LT(*result.metrics.min_separation, 0.01);
  Scenario apart = fig3();
  EXPECT_EQ(run_scenario(apart).metrics.robot_contacts, 0);
}

}  // namespace
}  // namespace swarmbox

namespace swarmbox {
namespace {

TEST(KinematicMetrics, OneRobotHasNoSeparation) {
  Scenario scenario = testing::fig3();
  scenario.poses.resize(1);
  scenario.duration = 1.0;
  const RunResult result = run_scenario(scenario);
  EXPECT_FALSE(result.metrics.min_separation.has_value());  // null, not a 0 m "collision"
}

TEST(ScenarioLimits, RecordPeriodBelowTheCsvTimeResolutionIsRejected) {
  const std::string text =
      "duration: 0.001\ndt: 0.000001\nrecord: {every: 0.000002}\n"
      "robots: {poses: [[0, 0, 0]]}\n";
  try {
    load_scenario_text(text, "tiny.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tiny.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("record.every"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarmbox
