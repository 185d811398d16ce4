// Simulation (sim/run/simulation.hpp), the run one control period at a time that the Python
// module drives: stepping it with the law is run_scenario, observing changes nothing, and
// step(commands) replaces the law for the period.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/errors.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {
namespace {

const std::string kFig3 = SWARMBOX_SCENARIO_DIR "/paper/fig3_formation_travel.yaml";

void expect_same(const Recording& a, const Recording& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].x, b.samples[k].x) << k;
    EXPECT_EQ(a.samples[k].theta, b.samples[k].theta) << k;
    EXPECT_EQ(a.samples[k].u_cmd, b.samples[k].u_cmd) << k;
  }
}

TEST(SteppedSimulation, StepsAreTheRunAndObservingChangesNothing) {
  for (const char* physics : {"kinematic", "box2d"}) {
    const Scenario s = load_scenario_file(kFig3, {{"physics", physics}, {"duration", "5"}});
    const RunResult whole = run_scenario(s);
    Simulation sim(s);
    std::vector<NeighbourView> views(sim.most_neighbours());
    while (!sim.done()) {
      const Observation o = sim.observe(static_cast<int>(sim.steps_done() % 4), views);
      EXPECT_EQ(o.time, sim.time());
      EXPECT_EQ(o.neighbours.size(), 1u);  // a ring: each robot hears one neighbour
      sim.step();
    }
    EXPECT_EQ(sim.steps_done(), whole.steps);
    const RunResult stepped = sim.finish();
    expect_same(stepped.recording, whole.recording);
    EXPECT_EQ(stepped.metrics.formation_error, whole.metrics.formation_error) << physics;
    EXPECT_EQ(stepped.metrics.min_separation, whole.metrics.min_separation) << physics;
  }
}

TEST(SteppedSimulation, CommandsReplaceTheLawForTheirPeriod) {
  const Scenario s = load_scenario_file(kFig3, {{"physics", "kinematic"}});
  Simulation sim(s);
  const std::vector<RobotState> start(sim.states().begin(), sim.states().end());
  const std::vector<UnicycleCommand> commands(4, UnicycleCommand{0.5, 0.2});
  for (int k = 0; k < 10; ++k) sim.step(commands);
  const double t = 10 * s.dt;
  for (int i = 0; i < 4; ++i) {  // an arc of radius u/omega
    const RobotState& r = sim.states()[i];
    EXPECT_NEAR(r.theta, start[i].theta + 0.2 * t, 1e-12);
    EXPECT_NEAR(r.x, start[i].x + 0.5 / 0.2 * (std::sin(r.theta) - std::sin(start[i].theta)), 1e-9);
  }
  EXPECT_EQ(sim.recording().samples.back().u_cmd, 0.5);
  EXPECT_THROW(sim.step(std::vector<UnicycleCommand>(3)), InputError);
  std::vector<UnicycleCommand> bad = commands;
  bad[1].omega = std::nan("");
  EXPECT_THROW(sim.step(bad), InputError);
  EXPECT_EQ(sim.steps_done(), 10);
}

}  // namespace
}  // namespace swarmbox
