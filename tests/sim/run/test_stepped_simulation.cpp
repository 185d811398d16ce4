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

TEST(SteppedSimulation, TheScanNamesTheRobotsAndTheRingItsFollower) {
  // The 12-ring of courses/ring12-course at its start (2 m apart, nothing else within the 3 m
  // scan): robot i hears i + 1 and is heard by i - 1 (Observation::heard_by), and every beam
  // that meets something names one of the two (Observation::robot_ids).
  const Scenario s =
      load_scenario_file(SWARMBOX_SCENARIO_DIR "/courses/ring12-course.yaml", {{"duration", "1"}});
  Simulation sim(s);
  std::vector<NeighbourView> views(sim.most_neighbours());
  for (int i = 0; i < 12; ++i) {
    const Observation o = sim.observe(i, views);
    ASSERT_EQ(o.heard_by.size(), 1u) << i;
    EXPECT_EQ(o.heard_by[0], (i + 11) % 12) << i;
    ASSERT_EQ(o.robot_ids.size(), o.ranges.size()) << i;
    int named = 0;
    for (std::size_t k = 0; k < o.ranges.size(); ++k) {
      const std::int32_t id = o.robot_ids[k];
      EXPECT_EQ(id >= 0, std::isfinite(o.ranges[k])) << i << " " << k;
      if (id >= 0) {
        EXPECT_TRUE(id == (i + 1) % 12 || id == (i + 11) % 12) << i << " " << id;
        ++named;
      }
    }
    EXPECT_GT(named, 0) << i;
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
