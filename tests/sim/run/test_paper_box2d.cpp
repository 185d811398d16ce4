// The shipped paper scenarios on the box2d backend: Fig. 7 (obstacles, issue 3 item 6), Fig. 3
// and Fig. 2 as rigid bodies with wheels, determinism and the chattering of docs/reproduction.md
// #6.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/recording/recording.hpp"
#include "sim/recording/recording_sink.hpp"
#include "sim/run/output.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {
namespace {

const std::string kFig7 = SWARMBOX_SCENARIO_DIR "/paper/fig7_obstacles.yaml";
const std::string kFig3 = SWARMBOX_SCENARIO_DIR "/paper/fig3_formation_travel.yaml";
const std::string kFig2 = SWARMBOX_SCENARIO_DIR "/paper/fig2_rendezvous.yaml";

/// Box2D 2.4.1's b2_linearSlop: the overlap its contact solver tolerates, m.
constexpr double kBox2dLinearSlop = 0.005;

std::string trajectory_csv(const RunResult& result) {
  std::ostringstream out;
  write_trajectory_csv(result.recording, out);
  return out.str();
}

/// Projection of the centroid of sample k on the unit vector (cos 45deg, sin 45deg), m.
double centroid_along_45deg(const Recording& recording, int sample) {
  double along = 0.0;
  for (int i = 0; i < recording.robot_count; ++i) {
    const RobotSample& s = recording.at(sample, i);
    along += (s.x + s.y) / std::sqrt(2.0);
  }
  return along / recording.robot_count;
}

/// Farthest obstacle point along the 45deg direction, m (vertices, box corners, circle rims).
double farthest_obstacle_along_45deg(const Scenario& scenario) {
  const Eigen::Vector2d dir(std::sqrt(0.5), std::sqrt(0.5));
  double farthest = -std::numeric_limits<double>::infinity();
  for (const Obstacle& o : scenario.obstacles) {
    switch (o.shape) {
      case ObstacleShape::circle:
        farthest = std::max(farthest, o.center.dot(dir) + o.radius);
        break;
      case ObstacleShape::box:
        // The half-diagonal bounds every corner, whatever the angle.
        farthest = std::max(farthest, o.center.dot(dir) + 0.5 * o.size.norm());
        break;
      case ObstacleShape::polygon:
        for (const Eigen::Vector2d& v : o.vertices) farthest = std::max(farthest, v.dot(dir));
        break;
    }
  }
  return farthest;
}

class Fig7OnBox2d : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(load_scenario_file(kFig7));
    result_ = new RunResult(run_scenario(*scenario_));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static RunResult* result_;
};
Scenario* Fig7OnBox2d::scenario_ = nullptr;
RunResult* Fig7OnBox2d::result_ = nullptr;

TEST_F(Fig7OnBox2d, IsTheFig3FormationOnBox2dWithAvoidance) {
  EXPECT_EQ(scenario_->physics, Physics::box2d);
  EXPECT_TRUE(scenario_->avoidance.enabled);
  EXPECT_EQ(scenario_->obstacles.size(), 3u);
  const Scenario fig3 = load_scenario_file(kFig3);
  ASSERT_EQ(scenario_->robot_count(), fig3.robot_count());
  for (int i = 0; i < fig3.robot_count(); ++i) {
    EXPECT_EQ(scenario_->poses[i].x, fig3.poses[i].x);
    EXPECT_EQ(scenario_->poses[i].y, fig3.poses[i].y);
    EXPECT_EQ(scenario_->poses[i].theta, fig3.poses[i].theta);
  }
  EXPECT_EQ(scenario_->graph.kind, fig3.graph.kind);
  EXPECT_EQ(scenario_->controller.c, fig3.controller.c);
  EXPECT_EQ(scenario_->controller.parameters.number("u_d"),
            fig3.controller.parameters.number("u_d"));
  EXPECT_EQ(scenario_->controller.parameters.number("theta_d"),
            fig3.controller.parameters.number("theta_d"));
}

TEST_F(Fig7OnBox2d, NoRobotTouchesAnObstacle) {
  EXPECT_EQ(result_->metrics.obstacle_contacts, 0);
}

TEST_F(Fig7OnBox2d, EveryRobotSwitchesToAvoidanceAtLeastOnce) {
  const Recording& rec = result_->recording;
  for (int i = 0; i < rec.robot_count; ++i) {
    int avoid_samples = 0;
    for (int k = 0; k < rec.sample_count(); ++k) avoid_samples += rec.at(k, i).mode == Mode::avoid;
    EXPECT_GT(avoid_samples, 0) << "robot " << i << " never avoided";
  }
  EXPECT_GE(result_->metrics.avoidance_switches, 2 * rec.robot_count);
}

TEST_F(Fig7OnBox2d, FormationIsReestablishedAfterTheLastAvoidance) {
  const Recording& rec = result_->recording;
  double last_avoid = -1.0;
  for (int k = 0; k < rec.sample_count(); ++k)
    for (int i = 0; i < rec.robot_count; ++i)
      if (rec.at(k, i).mode == Mode::avoid) last_avoid = rec.time[k];
  ASSERT_GT(last_avoid, 0.0);
  ASSERT_TRUE(result_->metrics.converged);
  ASSERT_TRUE(result_->metrics.convergence_time.has_value());
  EXPECT_GT(*result_->metrics.convergence_time, last_avoid);
  EXPECT_NEAR(result_->metrics.centroid_speed, 0.5, 0.05);
}

TEST_F(Fig7OnBox2d, GroupEndsBeyondTheObstacles) {
  const Recording& rec = result_->recording;
  const double farthest = farthest_obstacle_along_45deg(*scenario_);
  EXPECT_GT(centroid_along_45deg(rec, rec.sample_count() - 1), farthest);
  // ...and every robot, not only the centroid.
  for (int i = 0; i < rec.robot_count; ++i) {
    const RobotSample& s = rec.at(rec.sample_count() - 1, i);
    EXPECT_GT((s.x + s.y) / std::sqrt(2.0), farthest) << "robot " << i;
  }
}

TEST_F(Fig7OnBox2d, TwoRunsGiveIdenticalTrajectoryBytes) {
  const RunResult again = run_scenario(*scenario_);
  EXPECT_EQ(trajectory_csv(*result_), trajectory_csv(again));
}

TEST_F(Fig7OnBox2d, ResultsDoNotDependOnTheSensorThreadCount) {
  Scenario one_thread = *scenario_;
  one_thread.threads = 1;
  EXPECT_EQ(trajectory_csv(*result_), trajectory_csv(run_scenario(one_thread)));
}

TEST_F(Fig7OnBox2d, ASlowerSensorChangesTheRunAndAPeriodOfOneStepDoesNot) {
  Scenario every_step = *scenario_;
  every_step.sensor.period = every_step.dt;  // one scan per control step: the default
  EXPECT_EQ(trajectory_csv(*result_), trajectory_csv(run_scenario(every_step)));
  Scenario slow = *scenario_;
  slow.sensor.period = 0.2;  // 5 Hz: the supervisor sees a scan 20 steps old at worst
  const RunResult slow_run = run_scenario(slow);
  EXPECT_NE(trajectory_csv(*result_), trajectory_csv(slow_run));
  EXPECT_NE(result_->metrics.avoidance_switches, slow_run.metrics.avoidance_switches);
}

// RaySensor only splits a scan across threads above a few hundred robots, so the check above
// alone would pass even if threading broke. The same obstacles with 600 generated robots and
// sensor noise do use both threads.
TEST(Fig7Crowd, ResultsDoNotDependOnTheSensorThreadCount) {
  // Replaces the whole robots map: fig7's model, 600 generated poses around the obstacles.
  Scenario crowd = load_scenario_file(
      kFig7, {{"robots",
               "{model: {radius: 0.2, wheel_base: 0.3, mass: 4.0, max_wheel_speed: 3.0},"
               " generate: {count: 600, layout: random_disk, radius: 22, center: [20, 28],"
               " min_spacing: 1.2}}"},
              {"duration", "2.0"},
              {"sensor.noise_std", "0.02"},
              {"avoidance.r_detection", "2.0"}});
  crowd.threads = 1;
  const RunResult one = run_scenario(crowd);
  crowd.threads = 2;
  const RunResult two = run_scenario(crowd);
  EXPECT_GT(one.metrics.time_in_avoidance, 0.0);  // the sensor does steer robots
  EXPECT_EQ(trajectory_csv(one), trajectory_csv(two));
}

/// A k-nearest formation of 1,200 robots among fig7's obstacles, with avoidance, on `physics`,
/// for `duration` s, a sample every `record_every` s.
Scenario crowd1200(const char* physics, const char* duration, const char* record_every) {
  return load_scenario_file(
      kFig7, {{"robots",
               "{model: {radius: 0.2, wheel_base: 0.3, mass: 4.0, max_wheel_speed: 3.0},"
               " generate: {count: 1200, layout: random_disk, radius: 40, center: [20, 28],"
               " min_spacing: 1.2}}"},
              {"graph", "{k_nearest: 4}"},
              {"controller", "{law: formation, c: 2.25}"},
              {"physics", physics},
              {"duration", duration},
              {"record.every", record_every},
              {"avoidance.r_detection", "2.0"}});
}

// The graph search, the law's evaluation and box2d's wheels (traction, grip with its skid count
// and largest slip, the states read back) split over the threads above 1,024 robots (512 a
// thread): a k-nearest formation of 1,200 robots among fig7's obstacles, with avoidance, on both
// backends (kinematic above kinematic.adaptive_up_to too), gives the same bytes on 1, 2 and 3.
TEST(Crowd1200, ResultsDoNotDependOnTheThreadCount) {
  for (const char* physics : {"box2d", "kinematic"}) {
    Scenario crowd = crowd1200(physics, "0.5", "0.05");
    crowd.threads = 1;
    const RunResult one = run_scenario(crowd);
    EXPECT_GT(one.metrics.time_in_avoidance, 0.0) << physics;
    for (int threads : {2, 3}) {
      crowd.threads = threads;
      const RunResult other = run_scenario(crowd);
      EXPECT_EQ(trajectory_csv(one), trajectory_csv(other))
          << physics << " on " << threads << " threads";
      EXPECT_EQ(one.metrics.skid_events, other.metrics.skid_events) << physics;
      EXPECT_EQ(one.metrics.max_slip, other.metrics.max_slip) << physics;
      EXPECT_EQ(one.metrics.robot_contacts, other.metrics.robot_contacts) << physics;
      // The supervisor's pass is split too; its counts are added in block order.
      EXPECT_EQ(one.metrics.avoidance_switches, other.metrics.avoidance_switches) << physics;
      EXPECT_EQ(one.metrics.time_in_avoidance, other.metrics.time_in_avoidance) << physics;
    }
  }
}

/// The streamed trajectory file of `scenario` run into `dir` (its bytes), with `options`' other
/// settings; `result` gets the run's result.
std::string streamed_run(const Scenario& scenario, const std::string& dir, RunOptions options,
                         RunResult& result) {
  std::filesystem::remove_all(dir);
  const std::unique_ptr<RecordingSink> sink = open_trajectory_sink(dir, scenario);
  options.sink = sink.get();
  options.keep_recording = false;
  result = run_scenario(scenario, options);
  std::ifstream in(result.recording_file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// With a streamed recording and more than one thread, the record stage writes each sample to the
// file on a worker while the main thread runs the next step's act and physics
// (RunOptions::overlap_record). A sample every step (the most overlap), 1,200 robots (the
// stages split too), on both backends: the file has the bytes of the in-memory run's CSV on 1
// thread, and the same bytes (trajectory.h5: the same samples and edges read back) with the
// writing beside physics or not, on 2 and 3 threads, profiled or not; the profile counts the
// writing beside physics exactly when it ran there (box2d: from its first b2World::Step; the
// kinematic backend: from the start of its advance, beside the whole integration).
TEST(Crowd1200, RecordingWrittenBesidePhysicsHasTheBytesOfWritingItAtOnce) {
  const std::string tmp =
      (std::filesystem::temp_directory_path() / ("swarmbox_beside_" + std::to_string(::getpid())))
          .string();
  for (const char* physics : {"box2d", "kinematic"}) {
    Scenario crowd = crowd1200(physics, "0.2", "0.01");
    crowd.threads = 1;
    const std::string expected = trajectory_csv(run_scenario(crowd));
    RunResult once;
    EXPECT_EQ(streamed_run(crowd, tmp + "/swarmbox_beside_1", {}, once), expected) << physics;
    for (int threads : {2, 3})
      for (bool overlap : {true, false})
        for (bool profile : {false, true}) {
          crowd.threads = threads;
          RunOptions options;
          options.overlap_record = overlap;
          options.profile = profile;
          RunResult result;
          const std::string bytes =
              streamed_run(crowd, tmp + "/swarmbox_beside_n", options, result);
          const std::string what = std::string(physics) + " on " + std::to_string(threads) +
                                   " threads, overlap " + (overlap ? "on" : "off");
          EXPECT_EQ(bytes, expected) << what;
          EXPECT_EQ(result.metrics.formation_error, once.metrics.formation_error) << what;
          EXPECT_EQ(result.metrics.min_separation, once.metrics.min_separation) << what;
          if (profile) {
            ASSERT_TRUE(result.profile) << what;
            if (overlap)
              EXPECT_GT(result.profile->cpu.record_overlapped, 0.0) << what;
            else
              EXPECT_EQ(result.profile->cpu.record_overlapped, 0.0) << what;
          }
        }
    // trajectory.h5 with the time-varying graph's edges at every sample.
    crowd.record.format = RecordFormat::hdf5;
    crowd.threads = 1;
    RunResult r;
    streamed_run(crowd, tmp + "/swarmbox_beside_h5_1", {}, r);
    const Recording one = read_recording(r.recording_file);
    ASSERT_TRUE(one.has_edges());
    crowd.threads = 2;
    streamed_run(crowd, tmp + "/swarmbox_beside_h5_2", {}, r);
    const Recording two = read_recording(r.recording_file);
    std::ostringstream a, b;
    write_trajectory_csv(one, a);
    write_trajectory_csv(two, b);
    EXPECT_EQ(a.str(), b.str()) << physics;
    EXPECT_EQ(one.edges, two.edges) << physics;
    EXPECT_EQ(one.edge_offsets, two.edge_offsets) << physics;
    EXPECT_EQ(one.formation_error, two.formation_error) << physics;
    std::filesystem::remove_all(tmp + "/swarmbox_beside_h5_1");
    std::filesystem::remove_all(tmp + "/swarmbox_beside_h5_2");
  }
  std::filesystem::remove_all(tmp);
}

// docs/reproduction.md #6: the predicate's heading part turns false exactly where law (14) steers
// the robot (obstacle abeam), so the pure switch flips almost every step. Measured: 8055
// switches with min_dwell 0 against 104 with the default 0.5 s dwell.
TEST(Fig7Chattering, PureSwitchFlipsFarMoreOftenThanTheDefaultHysteresis) {
  const Scenario defaults = load_scenario_file(kFig7);
  ASSERT_GT(defaults.avoidance.min_dwell, 0.0);
  const Scenario pure = load_scenario_file(
      kFig7, {{"avoidance.min_dwell", "0"}, {"avoidance.r_exit", ""}});  // r_exit = r_detection
  const std::int64_t with_hysteresis = run_scenario(defaults).metrics.avoidance_switches;
  const std::int64_t pure_switches = run_scenario(pure).metrics.avoidance_switches;
  ASSERT_GT(with_hysteresis, 0);
  EXPECT_GT(pure_switches, 20 * with_hysteresis);
}

TEST(Fig3OnBox2d, ClosesTheFormationAndTravelsAtUd) {
  const Scenario fig3 = load_scenario_file(kFig3, {{"physics", "box2d"}});
  ASSERT_EQ(fig3.physics, Physics::box2d);
  const Metrics m = run_scenario(fig3).metrics;
  EXPECT_LE(m.formation_error, 0.05 * std::sqrt(8.0));
  EXPECT_LE(m.heading_error, 0.05);
  EXPECT_NEAR(m.centroid_speed, 0.5, 0.05);
}

TEST(Fig2OnBox2d, GathersIntoAClusterWithoutDeepPenetration) {
  const Scenario fig2 = load_scenario_file(kFig2, {{"physics", "box2d"}});
  ASSERT_EQ(fig2.physics, Physics::box2d);
  const RunResult result = run_scenario(fig2);
  const double r = fig2.model.radius;
  EXPECT_LE(result.metrics.formation_error, 0.1 + 4.0 * r);
  // Resting bodies overlap by up to about b2_linearSlop (~5 mm measured); transient overlaps in
  // the pile-up reach ~11 mm, so the bound is checked on the final, settled state.
  const Recording& rec = result.recording;
  const int last = rec.sample_count() - 1;
  for (int i = 0; i < rec.robot_count; ++i)
    for (int j = i + 1; j < rec.robot_count; ++j) {
      const RobotSample& a = rec.at(last, i);
      const RobotSample& b = rec.at(last, j);
      const double distance = std::hypot(a.x - b.x, a.y - b.y);
      EXPECT_LE(2.0 * r - distance, kBox2dLinearSlop) << "robots " << i << " and " << j;
    }
}

}  // namespace
}  // namespace swarmbox
