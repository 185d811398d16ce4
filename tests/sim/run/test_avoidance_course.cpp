// Strategy cbf (docs/avoidance.md) on a small course: the Fig. 3 group travels through three
// convex obstacles on box2d and comes out the other side re-formed, on heading, with no contact
// with an obstacle or another robot; in a crowd of generated robots nobody touches anybody.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {
namespace {

constexpr const char* kCourse = R"(name: small-course
duration: 90
dt: 0.01
physics: box2d
robots:
  poses:
    - [-1.4, -1.4, 0.1]
    - [1.4, -1.4, -0.1]
    - [1.5, 1.3, 0.0]
    - [-1.3, 1.4, 0.2]
graph: ring
controller: {law: formation_travel, form: invariant, c: 8.0, u_d: 0.5, theta_d: 0}  # the form this course was tuned with (docs/reproduction.md #14)
avoidance: {}
sensor: {rays: 36, range: 3.0}
obstacles:
  - {circle: {center: [8, 0.2], radius: 0.8}}
  - {box: {center: [13, 1.8], size: [1.6, 1.0], angle: 20deg}}
  - {polygon: [[17, -2.5], [18.5, -2], [18, -0.6], [16.8, -1]]}
record: {every: 0.1}
)";

TEST(AvoidanceCourse, Fig3GroupPassesThreeObstaclesWithoutContact) {
  const Scenario scenario = load_scenario_text(kCourse, "course.yaml");
  ASSERT_EQ(scenario.avoidance.strategy, AvoidanceStrategy::cbf);
  Simulation sim(scenario);
  while (!sim.done()) sim.step();
  double centroid_x = 0.0;
  for (const RobotState& r : sim.states()) centroid_x += r.x / sim.robot_count();
  const RunResult result = sim.finish();
  EXPECT_EQ(result.metrics.obstacle_contacts, 0);
  EXPECT_EQ(result.metrics.robot_contacts, 0);
  EXPECT_GT(result.metrics.time_in_avoidance, 0.0) << "the filter never acted: no test";
  EXPECT_TRUE(result.metrics.converged) << "formation error " << result.metrics.formation_error
                                        << ", heading error " << *result.metrics.heading_error;
  EXPECT_GT(centroid_x, 19.0) << "the group did not get past the field";
}

/// The shipped fig3-course with one seed (its generated field), run on box2d to the end: the
/// final centroid's distance along theta_d past the farthest obstacle point, and the metrics.
struct CourseRun {
  Metrics metrics;
  double past = 0.0;  ///< m, > 0 = the centroid ended beyond the field
};

CourseRun run_course(const std::vector<Override>& overrides) {
  const Scenario scenario =
      load_scenario_file(SWARMBOX_SCENARIO_DIR "/courses/fig3-course.yaml", overrides);
  const double theta_d = scenario.controller.parameters.number("theta_d");
  const Eigen::Vector2d along(std::cos(theta_d), std::sin(theta_d));
  double reach = -1e9;  // the farthest obstacle point along theta_d
  for (const Obstacle& o : scenario.obstacles) {
    if (o.shape == ObstacleShape::circle) reach = std::max(reach, o.center.dot(along) + o.radius);
    if (o.shape == ObstacleShape::polygon)
      for (const Eigen::Vector2d& v : o.vertices) reach = std::max(reach, v.dot(along));
    if (o.shape == ObstacleShape::box) {
      const Eigen::Vector2d a(std::cos(o.angle), std::sin(o.angle)), b(-a.y(), a.x());
      for (const double sx : {-0.5, 0.5})
        for (const double sy : {-0.5, 0.5})
          reach =
              std::max(reach, (o.center + sx * o.size.x() * a + sy * o.size.y() * b).dot(along));
    }
  }
  Simulation sim(scenario);
  while (!sim.done()) sim.step();
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const RobotState& r : sim.states()) centroid += Eigen::Vector2d(r.x, r.y);
  centroid /= sim.robot_count();
  CourseRun run;
  run.past = centroid.dot(along) - reach;
  run.metrics = sim.finish().metrics;
  return run;
}

TEST(AvoidanceCourse, Fig3CourseSeedThatDeadlockedGetsThrough) {
  // Seed 21 of the shipped fig3-course: with law (11) in the invariant form (the default before
  // the bounded form) the group stalls in the field, folded and off heading (docs/reproduction.md
  // #14); with the defaults it comes out past the field, re-formed on heading, without a contact.
  const CourseRun stalled = run_course({{"seed", "21"}, {"controller.form", "invariant"}});
  EXPECT_FALSE(stalled.metrics.converged && stalled.past > 0.0) << "no deadlock: no test";
  const CourseRun through = run_course({{"seed", "21"}});
  EXPECT_EQ(through.metrics.obstacle_contacts, 0);
  EXPECT_EQ(through.metrics.robot_contacts, 0);
  EXPECT_TRUE(through.metrics.converged) << "formation error " << through.metrics.formation_error
                                         << ", heading error " << *through.metrics.heading_error;
  EXPECT_GT(through.past, 0.0) << "the centroid ended short of the field's far side";
}

TEST(AvoidanceCourse, BoundaryFollowingKeysReachTheFilter) {
  // ring12-course seed 1011: robot 11 is held at a polygon from about 35 s (its filter chatters
  // with its law, docs/reproduction.md #13) and, with the default follow_after of 1 s, never
  // starts following; with avoidance.follow_after 0.01 s it does, and the run changes.
  const auto final_states = [](const std::vector<Override>& extra) {
    std::vector<Override> overrides{{"seed", "1011"}, {"duration", "50"}};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    const Scenario scenario =
        load_scenario_file(SWARMBOX_SCENARIO_DIR "/courses/ring12-course.yaml", overrides);
    Simulation sim(scenario);  // (the Simulation keeps a reference: the scenario outlives it)
    while (!sim.done()) sim.step();
    std::vector<double> out;
    for (const RobotState& r : sim.states()) out.insert(out.end(), {r.x, r.y, r.theta});
    return out;
  };
  const std::vector<double> by_default = final_states({});
  EXPECT_EQ(final_states({{"avoidance.follow_after", "1"}}), by_default);  // the default is 1 s
  EXPECT_NE(final_states({{"avoidance.follow_after", "0.01"}}), by_default);
}

TEST(AvoidanceCourse, GeneratedCrowdHasNoRobotContacts) {
  // 200 robots packed on a disk, 2-nearest graphs: robots that are not neighbours cross paths.
  const std::string text = R"(name: crowd
duration: 20
dt: 0.01
seed: 4
physics: kinematic
robots:
  generate: {count: 200, layout: random_disk, radius: 10, min_spacing: 0.5}
graph: {k_nearest: 2}
controller: {law: rendezvous}
avoidance: {}
sensor: {rays: 36, range: 3.0}
record: {every: 0.5}
)";
  Scenario scenario = load_scenario_text(text, "crowd.yaml");
  EXPECT_EQ(run_scenario(scenario).metrics.robot_contacts, 0);
  scenario.avoidance.enabled = false;  // the same crowd without the filter does collide
  EXPECT_GT(run_scenario(scenario).metrics.robot_contacts, 0);
  scenario.avoidance.enabled = true;  // and a travelling formation (c = 9 m^2) does not
  scenario.controller.set_law("formation_travel");
  scenario.controller.c = 9.0;
  scenario.controller.parameters.set("u_d", 0.5);
  EXPECT_EQ(run_scenario(scenario).metrics.robot_contacts, 0);
}

TEST(AvoidanceCourse, GeneratedCrowdOnBox2dHasNoRobotContacts) {
  // The same crowd as bodies: robots told to stop in the filter stop (traction brake_first).
  // Seeds 3 and 8 are two whose crowds touched with each wheel's force clipped on its own
  // (traction independent: a robot told u = 0 coasts while its turn command swings), 1 contact
  // each; docs/reproduction.md #13.
  const std::string text = R"(name: crowd
duration: 10
dt: 0.01
physics: box2d
robots:
  generate: {count: 200, layout: random_disk, radius: 10, min_spacing: 0.5}
graph: {k_nearest: 2}
controller: {law: rendezvous}
avoidance: {}
sensor: {rays: 36}
record: {every: 0.5}
)";
  for (const char* seed : {"3", "8"}) {
    Scenario scenario =
        load_scenario_text(text, "crowd.yaml", {parse_override("seed=" + std::string(seed))});
    EXPECT_EQ(run_scenario(scenario).metrics.robot_contacts, 0) << "seed " << seed;
    scenario.model.traction = Traction::independent;
    EXPECT_GT(run_scenario(scenario).metrics.robot_contacts, 0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace swarmbox
