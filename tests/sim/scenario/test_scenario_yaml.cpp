// Scenario files: every key read into the model, every mistake reported with file:line:col and
// key path, overrides, robots.generate and the round trip through write_scenario_yaml.
#include "sim/scenario/scenario_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <thread>

#include <gtest/gtest.h>

#include "controllers/avoidance.hpp"

#include "sim/base/errors.hpp"
#include "sim/scenario/layout.hpp"
#include "sim/scenario/scenario_geometry.hpp"
#include "tests/sim/scenario/scenario_errors.hpp"

namespace swarmbox {
namespace {

constexpr double kPi = std::numbers::pi;
double deg(double degrees) {
  return degrees * (kPi / 180.0);
}

using testing::errors_of;
using testing::joined;

/// The load fails with exactly one message, which starts with `prefix`.
void expect_single_error(const std::string& text, const std::string& prefix,
                         const std::vector<Override>& overrides = {}) {
  const auto messages = errors_of(text, overrides);
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0].substr(0, prefix.size()), prefix) << messages[0];
}

/// Two robots, nothing else: the smallest valid file.
constexpr const char* kTwoRobots = R"(robots:
  poses:
    - [0, 0, 0]
    - [2, 0, 0]
)";

constexpr const char* kFullFile = R"(name: full-example
duration: 40.0
dt: 0.02
seed: 7
physics: kinematic
robots:
  model: {radius: 0.25, wheel_base: 0.35, mass: 5.0, max_wheel_speed: 1.5, max_wheel_force: 30,
          lateral_friction: 0.6, traction: independent,
          footprint: [[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]]}
  poses:
    - [-10, 12, 45deg]
    - [12, -12, -90deg]
    - [10, 8, 2.0]
    - [-1, -15, "180deg"]
graph:
  edges: [[0, 1], [1, 2, 1.5], [2, 3], [3, 0]]
  undirected: true
controller:
  law: invariant
  spacing: 3
  sensing: nearest
  gain_limit: 2.5
avoidance:
  strategy: paper
  r_detection: 2.5
  k_u: 0.4
  r_exit: 3.0
  min_dwell: 0.25
  alpha: obstacle_to_heading
sensor: {rays: 72, range: 4.0, fov: 180deg, noise_std: 0.01, detect_robots: true, period: 0.1}
obstacles:
  - {circle: {center: [0, 5], radius: 1.0}}
  - {box: {center: [6, 9], size: [2, 1], angle: 30deg}}
  - {polygon: [[0, 0], [2, 0], [1, 2]]}
arena: {min: [-20, -20], max: [20, 20], wall_thickness: 1.0}
record: {every: 0.1}
metrics: {tolerance: 0.02}
kinematic: {tolerance: 1e-8, saturate: true}
)";

/// kFullFile with law (11) and every one of its parameters: the controller keys are the law's.
std::string full_travel_file() {
  std::string text = kFullFile;
  const std::string invariant =
      "controller:\n  law: invariant\n  spacing: 3\n  sensing: nearest\n  gain_limit: 2.5\n";
  const std::string travel =
      "controller:\n  law: formation_travel\n  spacing: 3\n  u_d: 0.5\n  theta_d: 30deg\n"
      "  bearing: arctan\n  theta_d_sign: printed\n  gain_limit: 2.5\n";
  text.replace(text.find(invariant), invariant.size(), travel);
  return text;
}

// ---------------------------------------------------------------------------------------------
// Valid files

TEST(ScenarioYaml, FullFileFillsEveryField) {
  const Scenario s = load_scenario_text(kFullFile, "dir/full.yaml");
  EXPECT_EQ(s.name, "full-example");
  EXPECT_EQ(s.source, "dir/full.yaml");
  EXPECT_EQ(s.duration, 40.0);
  EXPECT_EQ(s.dt, 0.02);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.physics, Physics::kinematic);
  EXPECT_EQ(s.model.radius, 0.25);
  EXPECT_EQ(s.model.wheel_base, 0.35);
  EXPECT_EQ(s.model.mass, 5.0);
  EXPECT_EQ(s.model.max_wheel_speed, 1.5);
  EXPECT_EQ(s.model.max_wheel_force, 30.0);
  EXPECT_EQ(s.model.lateral_friction, 0.6);
  EXPECT_EQ(s.model.traction, Traction::independent);  // the default is brake_first
  ASSERT_EQ(s.model.footprint.size(), 4u);
  EXPECT_EQ(s.model.footprint[1], Eigen::Vector2d(-0.3, 0.2));
  ASSERT_EQ(s.robot_count(), 4);
  EXPECT_EQ(s.poses[0].x, -10.0);
  EXPECT_EQ(s.poses[0].y, 12.0);
  EXPECT_DOUBLE_EQ(s.poses[0].theta, kPi / 4);
  EXPECT_DOUBLE_EQ(s.poses[1].theta, -kPi / 2);
  EXPECT_EQ(s.poses[2].theta, 2.0);
  EXPECT_DOUBLE_EQ(s.poses[3].theta, kPi);
  EXPECT_FALSE(s.generate);
  EXPECT_EQ(s.graph.kind, GraphKind::edges);
  EXPECT_TRUE(s.graph.undirected);
  ASSERT_EQ(s.graph.edges.size(), 4u);
  EXPECT_EQ(s.graph.edges[1].i, 1);
  EXPECT_EQ(s.graph.edges[1].j, 2);
  EXPECT_EQ(s.graph.edges[1].spacing, 1.5);
  EXPECT_TRUE(std::isnan(s.graph.edges[0].spacing));
  EXPECT_EQ(s.controller.law().name, "invariant");
  EXPECT_EQ(s.controller.c, 9.0);  // spacing 3 -> c = 9
  EXPECT_EQ(s.controller.sensing, Sensing::nearest);
  EXPECT_EQ(s.controller.parameters.optional_number("gain_limit"), 2.5);
  EXPECT_TRUE(s.avoidance.enabled);
  EXPECT_EQ(s.avoidance.r_detection, 2.5);
  EXPECT_EQ(s.avoidance.k_u, 0.4);
  EXPECT_EQ(s.avoidance.r_exit, 3.0);
  EXPECT_EQ(s.avoidance.min_dwell, 0.25);
  EXPECT_EQ(s.avoidance.alpha, AlphaConvention::obstacle_to_heading);
  EXPECT_EQ(s.sensor.rays, 72);
  EXPECT_EQ(s.sensor.range, 4.0);
  EXPECT_DOUBLE_EQ(s.sensor.fov, kPi);
  EXPECT_EQ(s.sensor.noise_std, 0.01);
  EXPECT_TRUE(s.sensor.detect_robots);
  EXPECT_EQ(s.sensor.period, 0.1);
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].shape, ObstacleShape::circle);
  EXPECT_EQ(s.obstacles[0].center, Eigen::Vector2d(0, 5));
  EXPECT_EQ(s.obstacles[0].radius, 1.0);
  EXPECT_EQ(s.obstacles[1].shape, ObstacleShape::box);
  EXPECT_EQ(s.obstacles[1].center, Eigen::Vector2d(6, 9));
  EXPECT_EQ(s.obstacles[1].size, Eigen::Vector2d(2, 1));
  EXPECT_DOUBLE_EQ(s.obstacles[1].angle, kPi / 6);
  EXPECT_EQ(s.obstacles[2].shape, ObstacleShape::polygon);
  ASSERT_EQ(s.obstacles[2].vertices.size(), 3u);
  EXPECT_EQ(s.obstacles[2].vertices[2], Eigen::Vector2d(1, 2));
  EXPECT_TRUE(s.arena.enabled);
  EXPECT_EQ(s.arena.min, Eigen::Vector2d(-20, -20));
  EXPECT_EQ(s.arena.max, Eigen::Vector2d(20, 20));
  EXPECT_EQ(s.arena.wall_thickness, 1.0);
  EXPECT_EQ(s.record.every, 0.1);
  EXPECT_EQ(s.metrics.tolerance, 0.02);
  EXPECT_EQ(s.kinematic.tolerance, 1e-8);
  EXPECT_TRUE(s.kinematic.saturate);
}

TEST(ScenarioYaml, EveryParameterOfTheLawIsRead) {
  const Scenario s = load_scenario_text(full_travel_file(), "dir/full.yaml");
  const ParameterValues& p = s.controller.parameters;
  EXPECT_EQ(s.controller.law().name, "formation_travel");
  EXPECT_EQ(s.controller.c, 9.0);  // spacing 3 -> c = 9
  EXPECT_EQ(p.number("u_d"), 0.5);
  EXPECT_DOUBLE_EQ(p.number("theta_d"), kPi / 6);
  EXPECT_EQ(p.choice_name("bearing"), "arctan");
  EXPECT_EQ(p.choice_name("theta_d_sign"), "printed");
  EXPECT_EQ(p.optional_number("gain_limit"), 2.5);
  EXPECT_EQ(s.controller.sensing, Sensing::graph);  // law (11) senses its graph neighbours
}

TEST(ScenarioYaml, AbsentKeysKeepTheModelDefaults) {
  const Scenario s = load_scenario_text(kTwoRobots, "some/where/two-robots.yaml");
  const Scenario defaults;
  EXPECT_EQ(s.name, "two-robots");  // the file's stem
  EXPECT_EQ(s.duration, defaults.duration);
  EXPECT_EQ(s.dt, defaults.dt);
  EXPECT_EQ(s.seed, defaults.seed);
  EXPECT_EQ(s.physics, defaults.physics);
  EXPECT_EQ(s.model.radius, defaults.model.radius);
  EXPECT_TRUE(s.model.footprint.empty());
  EXPECT_EQ(s.graph.kind, defaults.graph.kind);
  EXPECT_EQ(&s.controller.law(), &defaults.controller.law());
  EXPECT_EQ(s.controller.law().name, kDefaultLaw);
  EXPECT_EQ(s.controller.c, defaults.controller.c);
  EXPECT_FALSE(s.controller.parameters.optional_number("gain_limit"));
  EXPECT_FALSE(s.avoidance.enabled);
  EXPECT_FALSE(s.avoidance.r_exit);
  EXPECT_EQ(s.sensor.rays, defaults.sensor.rays);
  EXPECT_EQ(s.sensor.fov, defaults.sensor.fov);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_FALSE(s.arena.enabled);
  EXPECT_EQ(s.record.every, defaults.record.every);
  EXPECT_FALSE(s.metrics.tolerance);
  EXPECT_EQ(s.kinematic.tolerance, defaults.kinematic.tolerance);
  ASSERT_EQ(s.robot_count(), 2);
  EXPECT_EQ(s.poses[1].x, 2.0);
}

TEST(ScenarioYaml, EmptySectionsEnableAvoidanceAndArenaWithDefaults) {
  const Scenario s =
      load_scenario_text(std::string(kTwoRobots) + "avoidance: {}\narena:\n", "t.yaml");
  EXPECT_TRUE(s.avoidance.enabled);
  EXPECT_EQ(s.avoidance.r_detection, AvoidanceSpec{}.r_detection);
  EXPECT_TRUE(s.arena.enabled);
  const Scenario off = load_scenario_text(
      std::string(kTwoRobots) + "avoidance: {enabled: false, strategy: paper, k_u: 0.25}\n",
      "t.yaml");
  EXPECT_FALSE(off.avoidance.enabled);
  EXPECT_EQ(off.avoidance.k_u, 0.25);
}

TEST(ScenarioYaml, DefaultRecordPeriodIsNeverFinerThanAStep) {
  const Scenario s = load_scenario_text(std::string(kTwoRobots) + "dt: 0.1\n", "t.yaml");
  EXPECT_EQ(s.record.every, 0.1);
  EXPECT_EQ(s.record_stride(), 1);
}

TEST(ScenarioYaml, DegreeStringsAreAcceptedWhereverAnAngleIs) {
  const Scenario s = load_scenario_text(R"(robots:
  poses: [[0, 0, -90deg], [1, 0, "45 deg"], [2, 0, 0.5]]
controller: {theta_d: 120deg}
sensor: {fov: 360deg}
obstacles: [{box: {center: [5, 5], size: [1, 1], angle: -30deg}}]
)",
                                        "t.yaml");
  EXPECT_DOUBLE_EQ(s.poses[0].theta, -kPi / 2);
  EXPECT_DOUBLE_EQ(s.poses[1].theta, kPi / 4);
  EXPECT_EQ(s.poses[2].theta, 0.5);
  EXPECT_DOUBLE_EQ(s.controller.parameters.number("theta_d"), deg(120));
  EXPECT_EQ(s.sensor.fov, 2 * kPi);
  EXPECT_DOUBLE_EQ(s.obstacles[0].angle, -kPi / 6);
  const Scenario g = load_scenario_text(
      "robots: {generate: {count: 3, layout: circle, radius: 2, heading: 90deg}}\n", "t.yaml");
  ASSERT_TRUE(g.generate->heading);
  EXPECT_DOUBLE_EQ(*g.generate->heading, kPi / 2);
  EXPECT_DOUBLE_EQ(g.poses[2].theta, kPi / 2);
  // Degrees are only for angles.
  expect_single_error(std::string(kTwoRobots) + "controller: {u_d: 45deg}\n",
                      "test.yaml:5:19: controller.u_d: expected a number, got \"45deg\"");
}

TEST(ScenarioYaml, GraphForms) {
  const auto graph_of = [](const std::string& graph) {
    return load_scenario_text(std::string(kTwoRobots) + "graph: " + graph + "\n", "t.yaml").graph;
  };
  EXPECT_EQ(graph_of("complete").kind, GraphKind::complete);
  EXPECT_EQ(graph_of("ring").kind, GraphKind::ring);
  const GraphSpec k = graph_of("{k_nearest: 1}");
  EXPECT_EQ(k.kind, GraphKind::k_nearest);
  EXPECT_EQ(k.k, 1);
  const GraphSpec disk = graph_of("{disk: 3.5}");
  EXPECT_EQ(disk.kind, GraphKind::disk);
  EXPECT_EQ(disk.radius, 3.5);
  const GraphSpec edges = graph_of("{edges: [[1, 0]]}");
  EXPECT_EQ(edges.kind, GraphKind::edges);
  EXPECT_FALSE(edges.undirected);
  ASSERT_EQ(edges.edges.size(), 1u);
  EXPECT_EQ(edges.edges[0].i, 1);
  EXPECT_EQ(edges.edges[0].j, 0);
}

TEST(ScenarioYaml, LoadsFromAFile) {
  const auto path = std::filesystem::temp_directory_path() / "swarmbox_test_scenario_yaml.yaml";
  { std::ofstream(path) << kTwoRobots << "controller:\n  c: eight\n"; }
  try {
    load_scenario_file(path.string());
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ":6:6: controller.c: expected a number, got \"eight\"");
  }
  { std::ofstream(path) << kTwoRobots; }
  const Scenario s = load_scenario_file(path.string(), {{"controller.c", "4"}});
  EXPECT_EQ(s.name, "swarmbox_test_scenario_yaml");
  EXPECT_EQ(s.source, path.string());
  EXPECT_EQ(s.controller.c, 4.0);
  std::filesystem::remove(path);
}

// ---------------------------------------------------------------------------------------------
// Malformed files: every message says file:line:col, the key path and what was expected.

TEST(ScenarioYamlErrors, NotANumberNamesLineColumnAndPath) {
  expect_single_error(std::string(kTwoRobots) + "controller:\n  law: formation\n  c: eight\n",
                      "test.yaml:7:6: controller.c: expected a number, got \"eight\"");
}

TEST(ScenarioYamlErrors, NonFiniteNumbersAreRejected) {
  for (const char* value : {".nan", ".inf", "-.inf", ".NaN", "1e999"}) {
    SCOPED_TRACE(value);
    expect_single_error(
        std::string(kTwoRobots) + "duration: " + value + "\n",
        std::string("test.yaml:5:11: duration: expected a finite number, got ") + value);
  }
  expect_single_error(std::string(kTwoRobots) + "dt: 0x10\n",
                      "test.yaml:5:5: dt: expected a number, got \"0x10\"");
  expect_single_error(std::string(kTwoRobots) + "dt: [1]\n",
                      "test.yaml:5:5: dt: expected a number, got 1 number");
  expect_single_error(std::string(kTwoRobots) + "dt:\n",
                      "test.yaml:5:1: dt: expected a number, got nothing");
}

TEST(ScenarioYamlErrors, OutOfRangeValuesAreRejected) {
  const std::string base = kTwoRobots;
  expect_single_error(base + "dt: 0\n", "test.yaml:5:5: dt: expected a number > 0 and <= 1, got 0");
  expect_single_error(base + "dt: 2\n", "test.yaml:5:5: dt: expected a number > 0 and <= 1, got 2");
  expect_single_error(base + "duration: -1\n", "test.yaml:5:11: duration: expected a number > 0");
  expect_single_error(base + "duration: 1e6\ndt: 1e-3\n",
                      "test.yaml:5:11: duration: expected duration / dt <= 1e8 steps, got 1000000 "
                      "/ 0.001 = 1000000000 steps");
  expect_single_error(
      base + "record: {every: 0.001}\n",
      "test.yaml:5:17: record.every: expected record.every >= dt = 0.01, got 0.001");
  expect_single_error(base + "sensor:\n  rays: 0\n",
                      "test.yaml:6:9: sensor.rays: expected an integer from 1 to 1024, got 0");
  expect_single_error(base + "sensor:\n  rays: 2000\n", "test.yaml:6:9: sensor.rays:");
  expect_single_error(base + "sensor:\n  rays: 3.5\n",
                      "test.yaml:6:9: sensor.rays: expected an integer from 1 to 1024, got 3.5");
  expect_single_error(base + "sensor: {range: 0}\n",
                      "test.yaml:5:17: sensor.range: expected a number > 0");
  expect_single_error(base + "sensor: {fov: 400deg}\n",
                      "test.yaml:5:15: sensor.fov: expected an angle > 0 and <= 6.283185307179586 "
                      "rad, got 400deg");
  expect_single_error(base + "controller: {c: 0}\n",
                      "test.yaml:5:17: controller.c: expected a number > 0");
  expect_single_error(base + "controller: {c: -4}\n",
                      "test.yaml:5:17: controller.c: expected a number > 0");
  expect_single_error(base + "seed: -1\n", "test.yaml:5:7: seed: expected an integer from 0 to");
  expect_single_error(
      "robots:\n  model: {radius: 0}\n  poses: [[0, 0, 0]]\n",
      "test.yaml:2:19: robots.model.radius: expected a number > 0 and <= 100, got 0");
  expect_single_error(
      "robots: {generate: {count: 0}}\n",
      "test.yaml:1:28: robots.generate.count: expected an integer from 1 to 100000, got 0");
  expect_single_error(
      "robots: {generate: {count: 200000}}\n",
      "test.yaml:1:28: robots.generate.count: expected an integer from 1 to 100000");
}

TEST(ScenarioYamlErrors, UnknownKeysSuggestTheClosestKnownKey) {
  expect_single_error("robots:\n  model: {raduis: 0.3}\n  poses: [[0, 0, 0]]\n",
                      "test.yaml:2:11: robots.model.raduis: unknown key, did you mean `radius`?");
  expect_single_error(std::string(kTwoRobots) + "contoller: {c: 1}\n",
                      "test.yaml:5:1: contoller: unknown key, did you mean `controller`?");
  expect_single_error(std::string(kTwoRobots) + "controller: {gain: 3}\n",
                      "test.yaml:5:14: controller.gain: unknown key, did you mean `gain_limit`?");
  // A top-level key that belongs to a section says which (handy with --set).
  expect_single_error(kTwoRobots, "--set c=4: c: unknown key, did you mean `controller.c`?",
                      {{"c", "4"}});
  expect_single_error(std::string(kTwoRobots) + "tolerance: 1\n",
                      "test.yaml:5:1: tolerance: unknown key, did you mean `metrics.tolerance` or "
                      "`kinematic.tolerance`?");
  const auto far = errors_of(std::string(kTwoRobots) + "banana: 1\n");
  ASSERT_EQ(far.size(), 1u);
  EXPECT_NE(far[0].find("test.yaml:5:1: banana: unknown key (known keys: name, duration"),
            std::string::npos)
      << far[0];
}

TEST(ScenarioYaml, TractionDefaultsToBrakeFirst) {
  EXPECT_EQ(load_scenario_text(kTwoRobots, "test.yaml").model.traction, Traction::brake_first);
}

TEST(ScenarioYamlErrors, EnumTyposSuggestTheClosestName) {
  expect_single_error(std::string(kTwoRobots) + "controller: {law: formaton}\n",
                      "test.yaml:5:19: controller.law: expected one of rendezvous, formation, "
                      "formation_travel, invariant, got \"formaton\", did you mean `formation`?");
  expect_single_error(std::string(kTwoRobots) + "graph: rign\n",
                      "test.yaml:5:8: graph: expected complete, ring, or a map");
  expect_single_error(std::string(kTwoRobots) + "physics: mujoco\n",
                      "test.yaml:5:10: physics: expected one of box2d, kinematic, got \"mujoco\"");
  expect_single_error("robots:\n  model: {traction: brake}\n  poses: [[0, 0, 0]]\n",
                      "test.yaml:2:21: robots.model.traction: expected one of brake_first, "
                      "independent, got \"brake\", did you mean `brake_first`?");
}

TEST(ScenarioYamlErrors, MissingRequiredKeys) {
  expect_single_error("duration: 5\n",
                      "test.yaml:1:1: robots: missing, expected a map {model: ..., poses");
  expect_single_error("robots:\n  model: {radius: 0.1}\n",
                      "test.yaml:2:3: robots: expected poses: [[x, y, theta], ...] or generate");
  expect_single_error("robots:\n  poses: [[0, 0, 0]]\n  generate: {count: 3}\n",
                      "test.yaml:3:13: robots.generate: give either poses or generate, not both");
  expect_single_error("robots:\n  generate: {layout: grid}\n",
                      "test.yaml:2:13: robots.generate.count: missing");
  expect_single_error(std::string(kTwoRobots) + "obstacles:\n  - {circle: {radius: 1}}\n",
                      "test.yaml:6:14: obstacles.0.circle.center: missing, expected [x, y]");
}

TEST(ScenarioYamlErrors, MalformedPoses) {
  expect_single_error("robots:\n  poses:\n    - [0, 0, 0]\n    - [1, 0, 0]\n    - [2, 0]\n",
                      "test.yaml:5:7: robots.poses.2: expected [x, y, theta], got 2 numbers");
  expect_single_error("robots:\n  poses:\n    - [0, 0, north]\n",
                      "test.yaml:3:14: robots.poses.0.2: expected an angle (radians, or a string "
                      "like \"45deg\"), got \"north\"");
  expect_single_error("robots:\n  poses: []\n",
                      "test.yaml:2:10: robots.poses: expected 1 to 100000 poses [x, y, theta], got "
                      "an empty list");
  expect_single_error("robots:\n  poses: {x: 1}\n",
                      "test.yaml:2:10: robots.poses: expected a list");
}

TEST(ScenarioYamlErrors, BadGraphs) {
  const std::string base = kTwoRobots;
  expect_single_error(
      base + "graph:\n  edges: [[0, 1], [1, 2]]\n",
      "test.yaml:6:23: graph.edges.1.1: robot 2 does not exist (there are 2 robots, "
      "ids 0 to 1)");
  expect_single_error(
      base + "graph:\n  edges: [[0, 1], [1, 1]]\n",
      "test.yaml:6:19: graph.edges.1: self-loop [1, 1]: a robot cannot hear itself");
  expect_single_error(base + "graph:\n  edges: [[0, 1], [0, 1]]\n",
                      "test.yaml:6:19: graph.edges.1: duplicate edge [0, 1], already given as "
                      "graph.edges.0");
  expect_single_error(base + "graph:\n  edges: [[0, 1], [1, 0]]\n  undirected: true\n",
                      "test.yaml:6:19: graph.edges.1: edge [1, 0] is the reverse of graph.edges.0");
  expect_single_error(base + "graph:\n  edges: [[0, 1, 0]]\n",
                      "test.yaml:6:18: graph.edges.0.2: expected a number > 0");
  expect_single_error(
      base + "graph: {k_nearest: 2}\n",
      "test.yaml:5:20: graph.k_nearest: expected at most 1 neighbours (the other robots), got 2");
  expect_single_error(
      base + "graph: {k_nearest: 1, disk: 2}\n",
      "test.yaml:5:8: graph: expected exactly one of edges, k_nearest or disk, got 2");
  expect_single_error(base + "graph: {disk: 2, undirected: true}\n",
                      "test.yaml:5:30: graph.undirected: undirected only applies to an edges list");
}

TEST(ScenarioYamlErrors, CAndSpacingAreAlternatives) {
  expect_single_error(std::string(kTwoRobots) + "controller:\n  c: 4\n  spacing: 2\n",
                      "test.yaml:7:12: controller.spacing: give either c or spacing, not both "
                      "(c = spacing^2)");
  expect_single_error(std::string(kTwoRobots) + "controller: {spacing: -2}\n",
                      "test.yaml:5:23: controller.spacing: expected a number > 0");
}

TEST(ScenarioYamlErrors, AvoidanceExitRadiusBelowDetection) {
  expect_single_error(
      std::string(kTwoRobots) + "avoidance: {strategy: paper, r_detection: 2, r_exit: 1.5}\n",
      "test.yaml:5:54: avoidance.r_exit: expected r_exit >= r_detection = 2, got 1.5");
}

TEST(ScenarioYamlErrors, AvoidanceStrategyAndItsKeys) {
  expect_single_error(std::string(kTwoRobots) + "avoidance: {strategy: papr}\n",
                      "test.yaml:5:23: avoidance.strategy: expected one of cbf, paper, got "
                      "\"papr\", did you mean `paper`?");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {k_u: 0.5}\n",
                      "test.yaml:5:18: avoidance.k_u: k_u is read only by strategy paper, not by "
                      "strategy cbf");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {strategy: paper, decay: 1}\n",
                      "test.yaml:5:37: avoidance.decay: decay is read only by strategy cbf, not "
                      "by strategy paper");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {clearence: 0.2}\n",
                      "test.yaml:5:13: avoidance.clearence: unknown key, did you mean "
                      "`clearance`?");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {look_ahead: 0}\n",
                      "test.yaml:5:25: avoidance.look_ahead: expected a number > 0");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {}\nsensor: {detect_robots: false}\n",
                      "test.yaml:6:25: sensor.detect_robots: avoidance strategy cbf keeps robots "
                      "clear of the robots it scans: detect_robots cannot be false (use "
                      "strategy: paper for obstacles only)");
  const Scenario s = load_scenario_text(std::string(kTwoRobots) + "avoidance: {}\n", "t.yaml");
  EXPECT_EQ(s.avoidance.strategy, AvoidanceStrategy::cbf);
  EXPECT_TRUE(scan_detects_robots(s));
  const Scenario p =
      load_scenario_text(std::string(kTwoRobots) + "avoidance: {strategy: paper}\n", "t.yaml");
  EXPECT_FALSE(scan_detects_robots(p));
}

TEST(ScenarioYamlErrors, BoundaryFollowingKeys) {
  // Defaults are the filter's own constants; values are read; bad ones are file:line:col errors.
  const Scenario d = load_scenario_text(std::string(kTwoRobots) + "avoidance: {}\n", "t.yaml");
  EXPECT_EQ(d.avoidance.follow_after, SafetyFilterParameters{}.follow_after);
  EXPECT_EQ(d.avoidance.follow_speed, SafetyFilterParameters{}.follow_speed);
  EXPECT_EQ(d.avoidance.follow_max, SafetyFilterParameters{}.follow_max);
  const Scenario s =
      load_scenario_text(std::string(kTwoRobots) +
                             "avoidance: {follow_after: 0.5, follow_speed: 0.3, follow_max: 5}\n",
                         "t.yaml");
  EXPECT_EQ(s.avoidance.follow_after, 0.5);
  EXPECT_EQ(s.avoidance.follow_speed, 0.3);
  EXPECT_EQ(s.avoidance.follow_max, 5.0);
  EXPECT_EQ(load_scenario_text(std::string(kTwoRobots) + "avoidance: {follow_after: 0}\n", "t.yaml")
                .avoidance.follow_after,
            0.0);  // 0 = never follow
  expect_single_error(std::string(kTwoRobots) + "avoidance: {follow_after: -1}\n",
                      "test.yaml:5:27: avoidance.follow_after: expected a number >= 0");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {follow_speed: 0}\n",
                      "test.yaml:5:27: avoidance.follow_speed: expected a number > 0");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {follow_max: fast}\n",
                      "test.yaml:5:25: avoidance.follow_max: expected a number, got");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {follow_mx: 5}\n",
                      "test.yaml:5:13: avoidance.follow_mx: unknown key, did you mean "
                      "`follow_max`?");
  expect_single_error(std::string(kTwoRobots) + "avoidance: {strategy: paper, follow_max: 5}\n",
                      "test.yaml:5:42: avoidance.follow_max: follow_max is read only by strategy "
                      "cbf, not by strategy paper");
}

TEST(ScenarioYamlErrors, SeparationKeys) {
  // controller.separate_from's third choice and controller.separation_reach: read, defaults,
  // and validated like every key.
  const std::string base = std::string(kTwoRobots) + "controller: {law: formation_travel, u_d: 0.5";
  const Scenario s = load_scenario_text(base + "}\n", "t.yaml");
  EXPECT_EQ(s.controller.parameters.choice_name("separate_from"), "non_adjacent");
  EXPECT_EQ(s.controller.parameters.number("separation_reach"), 1.6);
  const Scenario r =
      load_scenario_text(base + ", separate_from: robots, separation_reach: 2.5}\n", "t.yaml");
  EXPECT_EQ(r.controller.parameters.choice_name("separate_from"), "robots");
  EXPECT_EQ(r.controller.parameters.number("separation_reach"), 2.5);
  expect_single_error(base + ", separation_reach: 0}\n",
                      "test.yaml:5:65: controller.separation_reach: expected a number > 0 and <= "
                      "4, got 0");
  expect_single_error(base + ", separation_rech: 2}\n",
                      "test.yaml:5:47: controller.separation_rech: unknown key, did you mean "
                      "`separation_reach`?");
  expect_single_error(base + ", separate_from: neighbours}\n",
                      "test.yaml:5:62: controller.separate_from: expected one of robots, all, "
                      "non_adjacent, got \"neighbours\"");
}

TEST(ScenarioYamlErrors, BadObstacles) {
  const std::string base = std::string(kTwoRobots) + "obstacles:\n";
  expect_single_error(base + "  - {polygon: [[0, 0], [1, 0]]}\n",
                      "test.yaml:6:15: obstacles.0.polygon: expected a polygon with 3 to 1024 "
                      "vertices, got 2");
  expect_single_error(
      base + "  - {polygon: [[0, 0], [1, 1], [2, 2]]}\n",
      "test.yaml:6:15: obstacles.0.polygon: expected a polygon with a non-zero area");
  expect_single_error(base + "  - {polygon: [[0, 0], [4, 2], [4, 0], [0, 3]]}\n",
                      "test.yaml:6:15: obstacles.0.polygon: expected a polygon whose edges do not "
                      "cross, got a self-intersecting polygon");
  expect_single_error(
      base + "  - {circle: {center: [0, 0], radius: 1}, box: {center: [0, 0], size: [1, 1]}}\n",
      "test.yaml:6:5: obstacles.0: expected one shape per obstacle");
  expect_single_error(base + "  - {cirle: {center: [0, 0], radius: 1}}\n",
                      "test.yaml:6:6: obstacles.0.cirle: unknown key, did you mean `circle`?");
  expect_single_error(base + "  - {box: {center: [0, 0], size: [1, 0]}}\n",
                      "test.yaml:6:38: obstacles.0.box.size.1: expected a number > 0");
  expect_single_error(base + "  - {box: {center: [0, 0, 0], size: [1, 1]}}\n",
                      "test.yaml:6:20: obstacles.0.box.center: expected [x, y], got 3 numbers");
  expect_single_error(
      std::string(kTwoRobots) + "obstacles: {circle: {center: [0, 0], radius: 1}}\n",
      "test.yaml:5:12: obstacles: expected a list of obstacles");
  // A concave polygon is fine for an obstacle (the Box2D backend decomposes it) ...
  EXPECT_NO_THROW(load_scenario_text(
      base + "  - {polygon: [[0, 10], [4, 10], [4, 14], [2, 11], [0, 14]]}\n", "t.yaml"));
  // ... but not for a robot footprint.
  expect_single_error(
      "robots:\n  model: {footprint: [[0, 0], [4, 0], [4, 4], [2, 1], [0, 4]]}\n"
      "  poses: [[0, 0, 0]]\n",
      "test.yaml:2:22: robots.model.footprint: expected a convex footprint polygon, got a concave "
      "one");
}

TEST(ScenarioYamlErrors, BadArena) {
  expect_single_error(std::string(kTwoRobots) + "arena: {min: [0, 0], max: [10, -5]}\n",
                      "test.yaml:5:27: arena.max: expected max > min in both x and y, got min [0, "
                      "0] and max [10, -5]");
  expect_single_error(
      "robots:\n  poses: [[0, 0, 0], [30, 0, 0]]\narena: {min: [-20, -20], max: [20, 20]}\n",
      "test.yaml:2:22: robots.poses.1: robot 1 at (30, 0) does not fit inside the arena");
}

// ---------------------------------------------------------------------------------------------
// What a backend would build is validated at load (validate_scenario), each problem at its key.

/// Eight robots, 3 and 7 0.31 m apart (radius 0.2): pose k is on line 3 + k.
std::string eight_robots(const std::string& physics, const std::string& pose7 = "[0.31, 5, 0]") {
  return "physics: " + physics +
         "\n"
         "robots:\n"
         "  poses:\n"
         "    - [0, 0, 0]\n"
         "    - [5, 0, 0]\n"
         "    - [10, 0, 0]\n"
         "    - [0, 5, 0]\n"
         "    - [5, 5, 0]\n"
         "    - [10, 5, 0]\n"
         "    - [20, 20, 0]\n"
         "    - " +
         pose7 + "\n";
}

TEST(ScenarioYamlValidation, AStartOverlapIsReportedAtThePoseOnBox2d) {
  expect_single_error(eight_robots("box2d"),
                      "test.yaml:7:7: robots.poses.3: robots 3 and 7 overlap at the start "
                      "(distance 0.31 m < 0.40 m)");
  // Kinematic robots may start overlapping ...
  EXPECT_NO_THROW(load_scenario_text(eight_robots("kinematic"), "test.yaml"));
  // ... unless --physics box2d (an override of physics) asks for the box2d world.
  expect_single_error(eight_robots("kinematic"),
                      "test.yaml:7:7: robots.poses.3: robots 3 and 7 overlap at the start",
                      {{"physics", "box2d"}});
}

TEST(ScenarioYamlValidation, APoseMovedByAnOverrideIsNamedByIt) {
  const std::string apart = eight_robots("box2d", "[20, 5, 0]");
  EXPECT_NO_THROW(load_scenario_text(apart, "test.yaml"));
  // The pair is named at the robot the override moved, whichever of the two it is.
  expect_single_error(apart,
                      "--set robots.poses.7.0=0.31: robots.poses.7: robots 3 and 7 overlap at the "
                      "start (distance 0.31 m < 0.40 m)",
                      {{"robots.poses.7.0", "0.31"}});
  expect_single_error(apart,
                      "--set robots.poses.3.0=19.69: robots.poses.3: robots 3 and 7 overlap at the "
                      "start (distance 0.31 m < 0.40 m)",
                      {{"robots.poses.3.0", "19.69"}});
  expect_single_error(apart,
                      "--set robots.poses.3=[19.69, 5, 0]: robots.poses.3: robots 3 and 7 overlap",
                      {{"robots.poses.3", "[19.69, 5, 0]"}});
}

TEST(ScenarioYamlValidation, ARobotInAnObstacleIsReportedAtThePose) {
  const std::string text =
      "robots:\n  poses:\n    - [0, 0, 0]\n    - [3, 0, 0]\n    - [9.8, 0, 0]\n"
      "obstacles: [{circle: {center: [3.5, 0], radius: 0.5}}]\n"
      "arena: {min: [-10, -10], max: [10, 10]}\n";
  expect_single_error(text,
                      "test.yaml:4:7: robots.poses.1: robot 1 overlaps obstacles.0 (circle) at the "
                      "start (0.20 m deep)");
  // A robot that does not fit inside the arena is said so once (not also as a wall overlap).
  const auto messages = errors_of(text, {{"robots.poses.2.0", "9.9"}});
  ASSERT_EQ(messages.size(), 1u) << joined(messages);
  EXPECT_EQ(messages[0].rfind("--set robots.poses.2.0=9.9: robots.poses.2: robot 2 at (9.9, 0) "
                              "does not fit inside the arena",
                              0),
            0u)
      << messages[0];
}

TEST(ScenarioYamlValidation, ManyOverlapsEndWithACountAfterTheLastListed) {
  std::string text = "robots:\n  poses:\n";
  for (int i = 0; i < 30; ++i) text += "    - [" + std::to_string(0.3 * i) + ", 0, 0]\n";
  const auto messages = errors_of(text);
  ASSERT_EQ(messages.size(), 21u) << joined(messages);
  EXPECT_EQ(messages[0].rfind("test.yaml:3:7: robots.poses.0: robots 0 and 1 overlap", 0), 0u);
  EXPECT_EQ(messages[19].rfind("test.yaml:22:7: robots.poses.19: robots 19 and 20 overlap", 0), 0u);
  EXPECT_EQ(messages[20], "test.yaml:22:7: robots.poses: ... and 9 more overlaps at the start");
}

// Each of these the old loader accepted and only the world refused (or Box2D aborted on), on
// box2d alone; now the loader refuses them at their key, whatever the physics.
TEST(ScenarioYamlValidation, ShapesTheWorldCannotBuildAreRefusedAtLoad) {
  const std::string base = "physics: kinematic\nrobots:\n  poses: [[0, 0, 0]]\n";
  // An edge Box2D would weld (the world said "vertices 1 and 2 are closer than 5 mm").
  expect_single_error(
      base + "obstacles:\n  - {polygon: [[10, 10], [11, 10], [11, 10.003], [10, 11]]}\n",
      "test.yaml:5:15: obstacles.0.polygon: expected a polygon with no edge "
      "shorter than 0.005 m (Box2D welds closer vertices), got vertices 1 and 2 "
      "0.003 m apart");
  // A sliver of 5e-8 m^2: the world built it and b2PolygonShape::Set aborted the process.
  expect_single_error(
      base + "obstacles:\n  - {polygon: [[10, 10], [11, 10], [10.5, 10.0000001]]}\n",
      "test.yaml:5:15: obstacles.0.polygon: expected a polygon with a non-zero "
      "area, got only 5e-08 m^2");
  // A box side Box2D would weld.
  expect_single_error(base + "obstacles:\n  - {box: {center: [10, 10], size: [1, 0.003]}}\n",
                      "test.yaml:5:36: obstacles.0.box.size: expected both sides at least 0.005 m");
  // Walls thinner than Box2D's slop.
  expect_single_error(
      base + "arena: {min: [-5, -5], max: [5, 5], wall_thickness: 0.001}\n",
      "test.yaml:4:53: arena.wall_thickness: expected walls at least 0.005 m thick");
  // A footprint vertex on a straight edge (Box2D drops it; the world refused it).
  expect_single_error(
      "physics: kinematic\nrobots:\n  model: {footprint: [[0.2, -0.1], [0.2, 0], [0.2, 0.1], "
      "[-0.2, 0.1], [-0.2, -0.1]]}\n  poses: [[0, 0, 0]]\n",
      "test.yaml:3:22: robots.model.footprint: expected a convex footprint polygon without "
      "collinear vertices (Box2D drops them), got 5 vertices of which 4 are corners");
  // Bad shapes are all reported at once, each at its own key.
  const auto messages = errors_of(base +
                                  "obstacles:\n  - {polygon: [[0, 0], [4, 2], [4, 0], [0, 3]]}\n"
                                  "  - {box: {center: [10, 10], size: [1, 0.003]}}\n");
  ASSERT_EQ(messages.size(), 2u) << joined(messages);
  EXPECT_EQ(messages[0].rfind("test.yaml:5:15: obstacles.0.polygon: expected a polygon whose edges "
                              "do not cross",
                              0),
            0u);
  EXPECT_EQ(messages[1].rfind("test.yaml:6:36: obstacles.1.box.size:", 0), 0u) << messages[1];
}

TEST(ScenarioYamlValidation, AShapeSetByAnOverrideIsNamedByIt) {
  expect_single_error(
      "physics: kinematic\nrobots:\n  poses: [[0, 0, 0]]\n"
      "obstacles:\n  - {polygon: [[10, 10], [11, 10], [10, 11]]}\n",
      "--set obstacles.0.polygon.1=[10.003, 10]: obstacles.0.polygon: expected a "
      "polygon with no edge shorter than 0.005 m",
      {{"obstacles.0.polygon.1", "[10.003, 10]"}});
}

TEST(ScenarioYamlValidation, EveryLoadedScenarioPassesValidateScenario) {
  for (const char* physics : {"box2d", "kinematic"}) {
    const Scenario s = load_scenario_text(kFullFile, "full.yaml", {{"physics", physics}});
    EXPECT_TRUE(validate_scenario(s).empty());
  }
}

TEST(ScenarioYamlErrors, DuplicateKeysAreReported) {
  expect_single_error(std::string(kTwoRobots) + "dt: 0.01\ndt: 0.02\n",
                      "test.yaml:6:1: dt: duplicate key (first given on line 5)");
}

TEST(ScenarioYamlErrors, BadNames) {
  expect_single_error(std::string(kTwoRobots) + "name: ../etc\n",
                      "test.yaml:5:7: name: expected a name usable as a folder name");
  expect_single_error(std::string(kTwoRobots) + "name: [a, b]\n",
                      "test.yaml:5:7: name: expected a string");
}

TEST(ScenarioYamlErrors, WholeFileProblems) {
  expect_single_error("", "test.yaml:1:1: empty scenario file: expected a map of scenario keys");
  expect_single_error("# only a comment\n\n", "test.yaml:1:1: empty scenario file");
  expect_single_error("- 1\n- 2\n",
                      "test.yaml:1:1: expected a map of scenario keys (name, duration, dt, robots, "
                      "graph, controller, ...), got 2 numbers");
  expect_single_error("hello\n", "test.yaml:1:1: expected a map of scenario keys");
  expect_single_error(std::string(kTwoRobots) + "---\nduration: 3\n",
                      "test.yaml:5:1: expected one YAML document, got a second one");
  expect_single_error(std::string(kTwoRobots) + "...\nduration: 3\n",
                      "test.yaml:6:1: expected one YAML document, got a second one");
  EXPECT_NO_THROW(
      load_scenario_text("%YAML 1.2\n---\n" + std::string(kTwoRobots) + "...\n# end\n", "t.yaml"));
  // A stray flow indicator is a syntax error (yaml-cpp's LoadAll would loop forever on it).
  expect_single_error(std::string(kTwoRobots) + "dt: 0.1\n,\n", "test.yaml:6:1: YAML syntax error");
  expect_single_error(std::string(kTwoRobots) + "}\n", "test.yaml:5:1: YAML syntax error");
  expect_single_error(",\n",
                      "test.yaml:1:1: expected a map of scenario keys (name, duration, dt, "
                      "robots, graph, controller, ...), got no value");
  expect_single_error("robots:\n  poses: [[0, 0, 0]\nduration: 3\n", "test.yaml:3:");
  const auto syntax = errors_of("robots:\n  poses: [[0, 0, 0]\nduration: 3\n");
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_NE(syntax[0].find("YAML syntax error"), std::string::npos) << syntax[0];
  expect_single_error("robots:\n\tposes: [[0, 0, 0]]\n",
                      "test.yaml:2:7: YAML syntax error: illegal map value (this line is indented "
                      "with a tab; YAML allows only spaces)");
  expect_single_error(std::string("robots: \x01\x02\x03\n", 13),
                      "test.yaml:1:9: not a text file: control character 0x01");
  expect_single_error(std::string("\x7f"
                                  "ELF\x02\x01\x01\x00\x00",
                                  9),
                      "test.yaml:1:5: not a text file: control character 0x02");
  expect_single_error(
      "\xff\xfe"
      "d\0u\0r\0",
      "test.yaml:1:1: not a UTF-8 text file: invalid byte 0xff");
  expect_single_error("name: caf\xc3\n",
                      "test.yaml:1:10: not a UTF-8 text file: invalid byte 0xc3");
  // Valid UTF-8 is fine, a byte order mark too.
  const Scenario s =
      load_scenario_text("\xEF\xBB\xBFname: caf\xC3\xA9\n" + std::string(kTwoRobots), "t.yaml");
  EXPECT_EQ(s.name, "caf\xC3\xA9");
}

TEST(ScenarioYamlErrors, MissingFileAndDirectory) {
  try {
    load_scenario_file("/nonexistent/nope.yaml");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "cannot open /nonexistent/nope.yaml: No such file or directory");
  }
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    load_scenario_file(dir);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "cannot open " + dir + ": is a directory, expected a scenario file (.yaml)");
  }
}

TEST(ScenarioYamlErrors, ControllerKeysAreThoseOfItsLaw) {
  // A parameter of another law says which law has it.
  expect_single_error(std::string(kTwoRobots) + "controller: {law: rendezvous, u_d: 0.5}\n",
                      "test.yaml:5:31: controller.u_d: not a parameter of law rendezvous (6); "
                      "u_d is a parameter of formation_travel");
  expect_single_error(std::string(kTwoRobots) + "controller: {law: rendezvous, c: 4}\n",
                      "test.yaml:5:31: controller.c: not a parameter of law rendezvous (6); c is a "
                      "parameter of formation, formation_travel and invariant");
  expect_single_error(std::string(kTwoRobots) + "controller: {law: formation, sensing: nearest}\n",
                      "test.yaml:5:30: controller.sensing: not a parameter of law formation (9); "
                      "sensing is a parameter of invariant");
  // The law is read first, wherever it stands in the map.
  expect_single_error(std::string(kTwoRobots) + "controller: {theta_d: 1, law: invariant}\n",
                      "test.yaml:5:14: controller.theta_d: not a parameter of law invariant (13); "
                      "theta_d is a parameter of formation_travel");
  // --set controller.law= switches the keys the rest of the map may have.
  expect_single_error(std::string(kTwoRobots) + "controller: {u_d: 0.5}\n",
                      "test.yaml:5:14: controller.u_d: not a parameter of law formation (9)",
                      {{"controller.law", "formation"}});
  // Unknown everywhere: the closest key of this law.
  expect_single_error(std::string(kTwoRobots) + "controller: {law: rendezvous, bearng: atan2}\n",
                      "test.yaml:5:31: controller.bearng: unknown key, did you mean `bearing`?");
  expect_single_error(std::string(kTwoRobots) + "controller: {law: invariant, gain_limt: 2}\n",
                      "test.yaml:5:30: controller.gain_limt: unknown key, did you mean "
                      "`gain_limit`?");
}

TEST(ScenarioYamlErrors, LawParametersAreValidatedByTheirSpecs) {
  expect_single_error(std::string(kTwoRobots) + "controller: {u_d: 2000}\n",
                      "test.yaml:5:19: controller.u_d: expected a number >= -1000 and <= 1000, got "
                      "2000");
  expect_single_error(std::string(kTwoRobots) + "controller: {theta_d: 99999deg}\n",
                      "test.yaml:5:23: controller.theta_d: expected an angle >= -1000 and <= 1000 "
                      "rad, got");
  expect_single_error(std::string(kTwoRobots) + "controller: {bearing: atan}\n",
                      "test.yaml:5:23: controller.bearing: expected one of atan2, arctan, got "
                      "\"atan\", did you mean `atan2`?");
  expect_single_error(std::string(kTwoRobots) + "controller: {theta_d_sign: print}\n",
                      "test.yaml:5:28: controller.theta_d_sign: expected one of corrected, "
                      "printed, got \"print\", did you mean `printed`?");
  expect_single_error(
      std::string(kTwoRobots) + "controller: {gain_limit: 0}\n",
      "test.yaml:5:26: controller.gain_limit: expected a number > 0 and <= 1000000, got 0");
  expect_single_error(std::string(kTwoRobots) + "controller: {law: invariant, sensing: closest}\n",
                      "test.yaml:5:39: controller.sensing: expected one of graph, nearest, got "
                      "\"closest\"");
  // An optional parameter: null or an empty value is absent.
  for (const char* absent : {"null", ""}) {
    SCOPED_TRACE(absent);
    const Scenario s = load_scenario_text(
        std::string(kTwoRobots) + "controller:\n  gain_limit: " + absent + "\n", "t.yaml");
    EXPECT_FALSE(s.controller.parameters.optional_number("gain_limit"));
  }
}

TEST(ScenarioYamlErrors, EveryProblemOfAFileIsReportedInFileOrder) {
  const auto messages = errors_of(R"(name: many-problems
duration: forever
robots:
  model: {radius: -1, colour: red}
  poses:
    - [0, 0, 0]
    - [1, 2]
graph: {edges: [[0, 5]]}
controller:
  law: formaton
  c: eight
sensor: {rays: 0}
record: {every: .nan}
)");
  ASSERT_EQ(messages.size(), 8u) << joined(messages);
  EXPECT_EQ(messages[0], "test.yaml:2:11: duration: expected a number, got \"forever\"");
  EXPECT_EQ(messages[1].substr(0, 35), "test.yaml:4:19: robots.model.radius");
  EXPECT_EQ(messages[2].substr(0, 36), "test.yaml:4:23: robots.model.colour:");
  EXPECT_EQ(messages[3], "test.yaml:7:7: robots.poses.1: expected [x, y, theta], got 2 numbers");
  // The robot count is unknown (a pose is broken), so [0, 5] is not range-checked: no cascade.
  EXPECT_EQ(messages[4].substr(0, 32), "test.yaml:10:8: controller.law: ");
  EXPECT_EQ(messages[5], "test.yaml:11:6: controller.c: expected a number, got \"eight\"");
  EXPECT_EQ(messages[6].substr(0, 28), "test.yaml:12:16: sensor.rays");
  EXPECT_EQ(messages[7], "test.yaml:13:17: record.every: expected a finite number, got .nan");
}

// ---------------------------------------------------------------------------------------------
// --set overrides

TEST(ScenarioYamlOverrides, ParseOverride) {
  const Override o = parse_override("controller.c=4");
  EXPECT_EQ(o.path, "controller.c");
  EXPECT_EQ(o.value, "4");
  EXPECT_EQ(parse_override("obstacles=[]").value, "[]");
  EXPECT_EQ(parse_override("name=a=b").value, "a=b");
  EXPECT_THROW(parse_override("controller.c"), InputError);
  EXPECT_THROW(parse_override("=4"), InputError);
  EXPECT_THROW(parse_override("controller..c=4"), InputError);
}

TEST(ScenarioYamlOverrides, ScalarsSequenceItemsAndMaps) {
  const std::string file = full_travel_file();
  const Scenario s = load_scenario_text(
      file, "t.yaml",
      {parse_override("controller.u_d=0.25"), parse_override("robots.poses.0.2=0"),
       parse_override("robots.poses.1.0=-3"), parse_override("graph=ring"),
       parse_override("obstacles=[]"), parse_override("sensor={rays: 8}"),
       parse_override("controller.theta_d=90deg"), parse_override("seed=99"),
       parse_override("controller.gain_limit=")});
  EXPECT_EQ(s.controller.parameters.number("u_d"), 0.25);
  EXPECT_EQ(s.poses[0].theta, 0.0);
  EXPECT_EQ(s.poses[1].x, -3.0);
  EXPECT_EQ(s.poses[1].y, -12.0);  // the rest of the pose stays
  EXPECT_EQ(s.graph.kind, GraphKind::ring);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_EQ(s.sensor.rays, 8);
  EXPECT_EQ(s.sensor.range, SensorSpec{}.range);  // the whole sensor map was replaced
  EXPECT_DOUBLE_EQ(s.controller.parameters.number("theta_d"), kPi / 2);
  EXPECT_EQ(s.seed, 99u);
  EXPECT_FALSE(s.controller.parameters.optional_number("gain_limit"));  // an empty value = absent
  EXPECT_EQ(s.controller.law().name, "formation_travel");               // untouched keys stay
  EXPECT_EQ(s.controller.parameters.choice_name("bearing"), "arctan");
}

TEST(ScenarioYamlOverrides, CreateMissingMapsAndReplaceScalarsInTheWay) {
  const Scenario s = load_scenario_text(std::string(kTwoRobots) + "graph: ring\n", "t.yaml",
                                        {{"avoidance.strategy", "paper"},
                                         {"avoidance.k_u", "0.3"},
                                         {"graph.k_nearest", "1"},
                                         {"robots.poses.2", "[4, 0, 0]"},
                                         {"arena.max", "[10, 10]"},
                                         {"arena.min", "[-10, -10]"}});
  EXPECT_TRUE(s.avoidance.enabled);
  EXPECT_EQ(s.avoidance.k_u, 0.3);
  EXPECT_EQ(s.graph.kind, GraphKind::k_nearest);
  EXPECT_EQ(s.graph.k, 1);
  ASSERT_EQ(s.robot_count(), 3);  // index == size appends
  EXPECT_EQ(s.poses[2].x, 4.0);
  EXPECT_TRUE(s.arena.enabled);
}

TEST(ScenarioYamlOverrides, LaterOverridesWin) {
  const Scenario s = load_scenario_text(kTwoRobots, "t.yaml", {{"dt", "0.1"}, {"dt", "0.05"}});
  EXPECT_EQ(s.dt, 0.05);
}

TEST(ScenarioYamlOverrides, InvalidOverridesNameTheOverride) {
  expect_single_error(kTwoRobots,
                      "--set controller.c=eight: controller.c: expected a number, got \"eight\"",
                      {parse_override("controller.c=eight")});
  expect_single_error(kTwoRobots,
                      "--set contoller.c=1: contoller: unknown key, did you mean `controller`?",
                      {parse_override("contoller.c=1")});
  expect_single_error(kTwoRobots, "--set controller={c: 0}: controller.c: expected a number > 0",
                      {parse_override("controller={c: 0}")});
  expect_single_error(
      kTwoRobots,
      "--set robots.poses.5.2=0: robots.poses.5: expected an item index from 0 to 2 "
      "(2 appends an item to the list of 2), got \"5\"",
      {parse_override("robots.poses.5.2=0")});
  expect_single_error(kTwoRobots, "--set robots.poses.x=0: robots.poses.x: expected an item index",
                      {parse_override("robots.poses.x=0")});
  expect_single_error(kTwoRobots,
                      "--set graph=[oops: graph: expected a YAML value, got a syntax error",
                      {parse_override("graph=[oops")});
  expect_single_error(
      kTwoRobots,
      "--set robots.poses.0=[1, 2]: robots.poses.0: expected [x, y, theta], got 2 numbers",
      {parse_override("robots.poses.0=[1, 2]")});
  // Override problems come in command-line order, whenever they are found.
  const auto ordered =
      errors_of(kTwoRobots,
                {{"dt", "fast"}, {"robots.poses.9", "[0, 0, 0]"}, {"controller.law", "rendezvus"}});
  ASSERT_EQ(ordered.size(), 3u) << joined(ordered);
  EXPECT_EQ(ordered[0].substr(0, 13), "--set dt=fast");
  EXPECT_EQ(ordered[1].substr(0, 30), "--set robots.poses.9=[0, 0, 0]");
  EXPECT_EQ(ordered[2].substr(0, 30), "--set controller.law=rendezvus");
  EXPECT_NE(ordered[2].find("did you mean `rendezvous`?"), std::string::npos) << ordered[2];
  // A file problem keeps its file position next to an override problem.
  const auto both = errors_of(std::string(kTwoRobots) + "dt: fast\n", {{"sensor.rays", "0"}});
  ASSERT_EQ(both.size(), 2u) << joined(both);
  EXPECT_EQ(both[0], "test.yaml:5:5: dt: expected a number, got \"fast\"");
  EXPECT_EQ(both[1], "--set sensor.rays=0: sensor.rays: expected an integer from 1 to 1024, got 0");
}

// ---------------------------------------------------------------------------------------------
// robots.generate

double min_pair_distance(const std::vector<Pose>& poses) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < poses.size(); ++a)
    for (std::size_t b = a + 1; b < poses.size(); ++b)
      best = std::min(best, std::hypot(poses[a].x - poses[b].x, poses[a].y - poses[b].y));
  return best;
}

Scenario generated(const std::string& generate, std::uint64_t seed = 1,
                   const std::string& extra = "") {
  return load_scenario_text(
      "seed: " + std::to_string(seed) + "\nrobots:\n  generate: " + generate + "\n" + extra,
      "t.yaml");
}

TEST(ScenarioYamlGenerate, RandomDiskHonoursCountSpacingAndRadius) {
  const Scenario s =
      generated("{count: 300, layout: random_disk, radius: 20, min_spacing: 1.5, center: [5, -5]}");
  ASSERT_EQ(s.robot_count(), 300);
  ASSERT_TRUE(s.generate);
  EXPECT_EQ(s.generate->count, 300);
  EXPECT_EQ(s.generate->layout, Layout::random_disk);
  EXPECT_GE(min_pair_distance(s.poses), 1.5);
  double min_heading = 10, max_heading = -10;
  for (const Pose& p : s.poses) {
    EXPECT_LE(std::hypot(p.x - 5, p.y + 5), 20.0);
    min_heading = std::min(min_heading, p.theta);
    max_heading = std::max(max_heading, p.theta);
  }
  // Headings are random in [-pi, pi) when not given.
  EXPECT_GE(min_heading, -kPi);
  EXPECT_LT(max_heading, kPi);
  EXPECT_GT(max_heading - min_heading, 5.0);
}

TEST(ScenarioYamlGenerate, DeterministicForASeedDifferentForAnother) {
  const std::string spec = "{count: 50, radius: 10}";
  const Scenario a = generated(spec, 3);
  const Scenario b = generated(spec, 3);
  const Scenario c = generated(spec, 4);
  ASSERT_EQ(a.robot_count(), 50);
  int same_as_other_seed = 0;
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(a.poses[k].x, b.poses[k].x);
    EXPECT_EQ(a.poses[k].y, b.poses[k].y);
    EXPECT_EQ(a.poses[k].theta, b.poses[k].theta);
    same_as_other_seed += a.poses[k].x == c.poses[k].x ? 1 : 0;
  }
  EXPECT_EQ(same_as_other_seed, 0);
}

TEST(ScenarioYamlGenerate, RobotsKeepClearOfObstaclesAndInsideTheArena) {
  const std::string obstacles = R"(obstacles:
  - {circle: {center: [0, 0], radius: 3}}
  - {box: {center: [5, 5], size: [4, 2], angle: 30deg}}
  - {polygon: [[-6, -6], [-2, -6], [-4, -2]]}
arena: {min: [-8, -8], max: [8, 8]}
)";
  for (const char* layout : {"random_disk", "grid"}) {
    SCOPED_TRACE(layout);
    const Scenario s =
        generated(std::string("{count: 60, layout: ") + layout + ", radius: 8, min_spacing: 1}", 1,
                  obstacles);
    ASSERT_EQ(s.robot_count(), 60);
    const double r = s.model.radius;
    EXPECT_GE(min_pair_distance(s.poses), 1.0);
    for (const Pose& p : s.poses) {
      for (const Obstacle& o : s.obstacles) EXPECT_GE(signed_distance(o, {p.x, p.y}), r);
      EXPECT_GE(p.x - r, -8.0);
      EXPECT_LE(p.x + r, 8.0);
      EXPECT_GE(p.y - r, -8.0);
      EXPECT_LE(p.y + r, 8.0);
    }
  }
}

TEST(ScenarioYamlGenerate, GridIsASquareCentredOnTheCentre) {
  const Scenario s = generated(
      "{count: 9, layout: grid, radius: 2, min_spacing: 1, center: [10, 20], heading: 0.5}");
  ASSERT_EQ(s.robot_count(), 9);
  // 3 x 3 filling the square of half-width 2: pitch 2.
  double sx = 0, sy = 0;
  for (const Pose& p : s.poses) {
    sx += p.x;
    sy += p.y;
    EXPECT_EQ(p.theta, 0.5);
    EXPECT_NEAR(std::fmod(std::abs(p.x - 10), 2.0), 0.0, 1e-12);
  }
  EXPECT_NEAR(sx / 9, 10.0, 1e-12);
  EXPECT_NEAR(sy / 9, 20.0, 1e-12);
  EXPECT_NEAR(min_pair_distance(s.poses), 2.0, 1e-12);
  EXPECT_EQ(s.poses.front().x, 8.0);
  EXPECT_EQ(s.poses.front().y, 18.0);
  // The spacing wins over the radius: 4 robots 3 m apart although the square is 1 m wide.
  const Scenario wide = generated("{count: 4, layout: grid, radius: 0.5, min_spacing: 3}");
  EXPECT_NEAR(min_pair_distance(wide.poses), 3.0, 1e-12);
}

TEST(ScenarioYamlGenerate, CircleIsEvenWithOutwardHeadings) {
  const Scenario s = generated("{count: 8, layout: circle, radius: 5, min_spacing: 1}");
  ASSERT_EQ(s.robot_count(), 8);
  for (int k = 0; k < 8; ++k) {
    const double angle = 2 * kPi * k / 8;
    EXPECT_NEAR(s.poses[k].x, 5 * std::cos(angle), 1e-12);
    EXPECT_NEAR(s.poses[k].y, 5 * std::sin(angle), 1e-12);
    EXPECT_NEAR(s.poses[k].theta, angle, 1e-12);
  }
}

TEST(ScenarioYamlGenerate, ImpossiblePlacementsFailWithAClearMessage) {
  expect_single_error(
      "robots:\n  generate: {count: 1000, radius: 5, min_spacing: 1}\n",
      "test.yaml:2:13: robots.generate: cannot place 1000 robots with min_spacing 1 "
      "in radius 5");
  expect_single_error(
      "robots:\n  generate: {count: 100, layout: circle, radius: 5, min_spacing: 1}\n",
      "test.yaml:2:13: robots.generate: cannot place 100 robots with min_spacing 1 on "
      "a circle of radius 5");
  expect_single_error(
      "robots:\n  generate: {count: 4, layout: circle, radius: 5}\n"
      "obstacles: [{circle: {center: [0, 5], radius: 1}}]\n",
      "test.yaml:2:13: robots.generate: cannot place 4 robots with min_spacing 1 on a "
      "circle of radius 5: robot 1 at (3.061616997868383e-16, 5) would overlap obstacles.0");
  // Rejection sampling gives up (the free area is a thin ring) instead of hanging.
  expect_single_error(
      "robots:\n  generate: {count: 80, radius: 10, min_spacing: 1}\n"
      "obstacles: [{circle: {center: [0, 0], radius: 9.5}}]\n",
      "test.yaml:2:13: robots.generate: cannot place 80 robots with min_spacing 1 in "
      "radius 10: placed");
  expect_single_error(
      "robots:\n  generate: {count: 400, layout: grid, radius: 1}\n"
      "arena: {min: [-3, -3], max: [3, 3]}\n",
      "test.yaml:2:13: robots.generate: cannot place 400 robots with min_spacing 1 in "
      "a grid of half-width 1");
}

TEST(ScenarioYamlGenerate, ManyRobots) {
  const Scenario s = generated("{count: 10000, radius: 100, min_spacing: 1}");
  ASSERT_EQ(s.robot_count(), 10000);
  const Scenario grid = generated("{count: 100000, layout: grid, radius: 200}");
  ASSERT_EQ(grid.robot_count(), 100000);
}

// ---------------------------------------------------------------------------------------------
// Round trip: write_scenario_yaml -> load_scenario_text reproduces the scenario field by field.

void expect_same_double(double a, double b, const char* what) {
  if (std::isnan(a) && std::isnan(b)) return;
  EXPECT_EQ(a, b) << what;
}

void expect_same_scenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.physics, b.physics);
  EXPECT_EQ(a.model.radius, b.model.radius);
  EXPECT_EQ(a.model.wheel_base, b.model.wheel_base);
  EXPECT_EQ(a.model.mass, b.model.mass);
  EXPECT_EQ(a.model.max_wheel_speed, b.model.max_wheel_speed);
  EXPECT_EQ(a.model.max_wheel_force, b.model.max_wheel_force);
  EXPECT_EQ(a.model.lateral_friction, b.model.lateral_friction);
  EXPECT_EQ(a.model.footprint, b.model.footprint);
  EXPECT_EQ(a.model.saturation, b.model.saturation);
  EXPECT_EQ(a.model.traction, b.model.traction);
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (std::size_t g = 0; g < a.groups.size(); ++g) {
    const RobotModel& ma = a.groups[g].model;
    const RobotModel& mb = b.groups[g].model;
    EXPECT_EQ(ma.radius, mb.radius) << g;
    EXPECT_EQ(ma.wheel_base, mb.wheel_base) << g;
    EXPECT_EQ(ma.mass, mb.mass) << g;
    EXPECT_EQ(ma.max_wheel_speed, mb.max_wheel_speed) << g;
    EXPECT_EQ(ma.max_wheel_force, mb.max_wheel_force) << g;
    EXPECT_EQ(ma.lateral_friction, mb.lateral_friction) << g;
    EXPECT_EQ(ma.footprint, mb.footprint) << g;
    EXPECT_EQ(ma.saturation, mb.saturation) << g;
    EXPECT_EQ(ma.traction, mb.traction) << g;
    EXPECT_EQ(a.groups[g].first, b.groups[g].first) << g;
    EXPECT_EQ(a.groups[g].count, b.groups[g].count) << g;
  }
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t k = 0; k < a.poses.size(); ++k) {
    EXPECT_EQ(a.poses[k].x, b.poses[k].x) << k;
    EXPECT_EQ(a.poses[k].y, b.poses[k].y) << k;
    EXPECT_EQ(a.poses[k].theta, b.poses[k].theta) << k;
  }
  EXPECT_EQ(a.graph.kind, b.graph.kind);
  EXPECT_EQ(a.graph.undirected, b.graph.undirected);
  EXPECT_EQ(a.graph.k, b.graph.k);
  EXPECT_EQ(a.graph.radius, b.graph.radius);
  ASSERT_EQ(a.graph.edges.size(), b.graph.edges.size());
  for (std::size_t k = 0; k < a.graph.edges.size(); ++k) {
    EXPECT_EQ(a.graph.edges[k].i, b.graph.edges[k].i);
    EXPECT_EQ(a.graph.edges[k].j, b.graph.edges[k].j);
    expect_same_double(a.graph.edges[k].spacing, b.graph.edges[k].spacing, "edge spacing");
  }
  EXPECT_EQ(a.controller.law().name, b.controller.law().name);
  EXPECT_EQ(a.controller.c, b.controller.c);
  // Every parameter of the law, each value exactly (two absent optionals are equal).
  EXPECT_TRUE(a.controller.parameters == b.controller.parameters);
  ASSERT_EQ(a.controller.parameters.values().size(), b.controller.parameters.values().size());
  for (std::size_t k = 0; k < a.controller.parameters.values().size(); ++k)
    expect_same_double(a.controller.parameters.values()[k], b.controller.parameters.values()[k],
                       a.controller.law().parameters[k].name.c_str());
  EXPECT_EQ(a.controller.sensing, b.controller.sensing);
  EXPECT_EQ(a.avoidance.enabled, b.avoidance.enabled);
  EXPECT_EQ(a.avoidance.r_detection, b.avoidance.r_detection);
  EXPECT_EQ(a.avoidance.k_u, b.avoidance.k_u);
  EXPECT_EQ(a.avoidance.r_exit, b.avoidance.r_exit);
  EXPECT_EQ(a.avoidance.min_dwell, b.avoidance.min_dwell);
  EXPECT_EQ(a.avoidance.alpha, b.avoidance.alpha);
  EXPECT_EQ(a.sensor.rays, b.sensor.rays);
  EXPECT_EQ(a.sensor.range, b.sensor.range);
  EXPECT_EQ(a.sensor.fov, b.sensor.fov);
  EXPECT_EQ(a.sensor.noise_std, b.sensor.noise_std);
  EXPECT_EQ(a.sensor.detect_robots, b.sensor.detect_robots);
  EXPECT_EQ(a.sensor.period, b.sensor.period);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    EXPECT_EQ(a.obstacles[k].shape, b.obstacles[k].shape);
    EXPECT_EQ(a.obstacles[k].center, b.obstacles[k].center);
    EXPECT_EQ(a.obstacles[k].radius, b.obstacles[k].radius);
    EXPECT_EQ(a.obstacles[k].size, b.obstacles[k].size);
    EXPECT_EQ(a.obstacles[k].angle, b.obstacles[k].angle);
    EXPECT_EQ(a.obstacles[k].vertices, b.obstacles[k].vertices);
  }
  EXPECT_EQ(a.arena.enabled, b.arena.enabled);
  EXPECT_EQ(a.arena.min, b.arena.min);
  EXPECT_EQ(a.arena.max, b.arena.max);
  EXPECT_EQ(a.arena.wall_thickness, b.arena.wall_thickness);
  EXPECT_EQ(a.record.every, b.record.every);
  EXPECT_EQ(a.metrics.tolerance, b.metrics.tolerance);
  EXPECT_EQ(a.kinematic.tolerance, b.kinematic.tolerance);
  EXPECT_EQ(a.kinematic.saturate, b.kinematic.saturate);
}

void expect_round_trip(const Scenario& original) {
  const std::string written = write_scenario_yaml(original);
  SCOPED_TRACE(written);
  Scenario reread;
  ASSERT_NO_THROW(reread = load_scenario_text(written, "scenario.yaml")) << written;
  expect_same_scenario(original, reread);
  EXPECT_FALSE(reread.generate);  // the poses are written out
  for (const RobotGroup& g : reread.groups) EXPECT_FALSE(g.generate);
  EXPECT_EQ(reread.source, "scenario.yaml");
  const bool generated_group =
      std::any_of(original.groups.begin(), original.groups.end(),
                  [](const RobotGroup& g) { return g.generate.has_value(); });
  if (!original.generate &&
      !generated_group) {  // then the text is a fixed point too (but for the source comment)
    Scenario same_source = original;
    same_source.source = "scenario.yaml";
    EXPECT_EQ(write_scenario_yaml(reread), write_scenario_yaml(same_source));
  }
}

TEST(ScenarioYamlRoundTrip, FullFile) {
  expect_round_trip(load_scenario_text(kFullFile, "t.yaml"));
}

TEST(ScenarioYamlRoundTrip, FullFileOfLawEleven) {
  expect_round_trip(load_scenario_text(full_travel_file(), "t.yaml"));
}

TEST(ScenarioYamlRoundTrip, EveryRegisteredLawWithItsDefaults) {
  for (const LawDefinition* law : registered_laws()) {
    SCOPED_TRACE(law->name);
    const Scenario s = load_scenario_text(
        std::string(kTwoRobots) + "controller: {law: " + law->name + "}\n", "t.yaml");
    EXPECT_EQ(&s.controller.law(), law);
    expect_round_trip(s);
  }
}

TEST(ScenarioYamlRoundTrip, DefaultsOnly) {
  expect_round_trip(load_scenario_text(kTwoRobots, "t.yaml"));
}

TEST(ScenarioYamlRoundTrip, GeneratedPosesAreWrittenExplicitly) {
  const Scenario s = generated("{count: 40, radius: 7, min_spacing: 0.9}", 12);
  const std::string written = write_scenario_yaml(s);
  EXPECT_NE(written.find("# These poses came from robots.generate"), std::string::npos);
  EXPECT_EQ(written.find("\n  generate:"), std::string::npos);
  expect_round_trip(s);
}

TEST(ScenarioYamlRoundTrip, OtherGraphsAndOptionalValues) {
  for (const char* graph : {"ring", "complete", "{k_nearest: 2}", "{disk: 0.7}", "{edges: []}"}) {
    SCOPED_TRACE(graph);
    expect_round_trip(load_scenario_text(
        std::string("robots: {poses: [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}\ngraph: ") + graph +
            "\navoidance: {enabled: false, strategy: paper, r_exit: 4}\narena: {enabled: false, "
            "min: [-1, -2]}\n",
        "t.yaml"));
  }
}

TEST(ScenarioYamlRoundTrip, DoublesThatDoNotPrintShort) {
  Scenario s;
  s.name = "odd \"name\": with # and é";
  s.duration = 1.0 / 3.0;
  s.dt = 0.1 + 0.2;
  s.seed = 18446744073709551615ull;
  s.physics = Physics::kinematic;
  s.poses = {{std::nextafter(1.0, 2.0), -1e-300, kPi}, {123456.789012345678, 5e-324, -kPi}};
  s.controller.c = 2.0 / 3.0;
  s.controller.parameters.set("theta_d", 1.0 / 7.0);
  s.controller.parameters.set("gain_limit", std::sqrt(2.0));
  s.metrics.tolerance = 1e-7;
  s.kinematic.tolerance = 1.2345678901234567e-10;
  s.sensor.fov = 0.1 * kPi;
  s.record.every = 0.5;
  Obstacle polygon;
  polygon.shape = ObstacleShape::polygon;
  polygon.vertices = {{0.1, 0.2}, {1.0 / 3.0, 0.0}, {0.3, 1.7}};
  s.obstacles.push_back(polygon);
  s.model.footprint = {{0.25, 0.1}, {-0.15, 0.1}, {-0.15, -0.1}};
  s.graph.kind = GraphKind::edges;
  s.graph.edges = {{0, 1, std::numeric_limits<double>::quiet_NaN()}, {1, 0, 1.0 / 9.0}};
  expect_round_trip(s);
}

// ---------------------------------------------------------------------------------------------
// Geometry used by layout (the polygon predicates are tested in tests/sim/geometry)

// ---------------------------------------------------------------------------------------------
// robots.groups: mixed robots, each group with its own model.

constexpr const char* kMixedTeam = R"(robots:
  model: {radius: 0.3, mass: 6, saturation: turn_first}
  groups:
    - model: {radius: 0.1, max_wheel_speed: 0.5}
      poses: [[0, 0, 0], [1, 0, 0]]
    - poses: [[3, 0, 0]]
    - model: {radius: 0.5, wheel_base: 0.8, mass: 20, footprint: [[0.6, 0.3], [-0.6, 0.3], [-0.6, -0.3], [0.6, -0.3]]}
      generate: {count: 5, layout: circle, radius: 8}
)";

TEST(ScenarioYamlGroups, EachGroupHasItsModelAndIdsRunInGroupOrder) {
  const Scenario s = load_scenario_text(kMixedTeam, "t.yaml");
  ASSERT_TRUE(s.mixed());
  ASSERT_EQ(s.groups.size(), 3u);
  ASSERT_EQ(s.robot_count(), 8);
  EXPECT_EQ(s.groups[0].first, 0);
  EXPECT_EQ(s.groups[0].count, 2);
  EXPECT_EQ(s.groups[1].first, 2);
  EXPECT_EQ(s.groups[1].count, 1);
  EXPECT_EQ(s.groups[2].first, 3);
  EXPECT_EQ(s.groups[2].count, 5);
  // Group 0 overrides radius and wheel limit; the rest comes from robots.model, then defaults.
  EXPECT_EQ(s.robot_model(0).radius, 0.1);
  EXPECT_EQ(s.robot_model(1).max_wheel_speed, 0.5);
  EXPECT_EQ(s.robot_model(1).mass, 6.0);
  EXPECT_EQ(s.robot_model(1).wheel_base, RobotModel{}.wheel_base);
  // Group 1 gives no model: it is robots.model's.
  EXPECT_EQ(s.robot_model(2).radius, 0.3);
  EXPECT_EQ(s.robot_model(2).mass, 6.0);
  EXPECT_EQ(s.robot_model(2).max_wheel_speed, RobotModel{}.max_wheel_speed);
  // Group 2 is generated after the given poses: ids 3..7, on its circle, with its footprint.
  EXPECT_EQ(s.group_of(3), 2);
  EXPECT_EQ(s.group_of(7), 2);
  EXPECT_EQ(s.robot_model(7).mass, 20.0);
  EXPECT_EQ(s.robot_model(7).footprint.size(), 4u);
  EXPECT_NEAR(std::hypot(s.poses[3].x, s.poses[3].y), 8.0, 1e-12);
  EXPECT_NEAR(s.poses[3].x, 8.0, 1e-12);
  // Saturation is the team's.
  for (int i = 0; i < s.robot_count(); ++i)
    EXPECT_EQ(s.robot_model(i).saturation, WheelSaturation::turn_first) << i;
  EXPECT_TRUE(validate_scenario(s).empty());
}

TEST(ScenarioYamlGroups, RoundTripKeepsTheGroupsAndTheirModels) {
  const Scenario s = load_scenario_text(kMixedTeam, "t.yaml");
  const std::string written = write_scenario_yaml(s);
  EXPECT_NE(written.find("  groups:"), std::string::npos);
  EXPECT_NE(written.find("# These poses came from robots.generate: {count: 5"), std::string::npos);
  expect_round_trip(s);
  // And with explicit poses only, the written text is a fixed point.
  expect_round_trip(
      load_scenario_text("robots:\n  groups:\n    - {model: {radius: 0.1}, poses: [[0, 0, 0]]}\n"
                         "    - {model: {radius: 0.4, max_wheel_speed: 3}, poses: [[2, 0, 1]]}\n",
                         "t.yaml"));
}

TEST(ScenarioYamlGroups, AGroupWithoutRobotsIsAnErrorAtTheGroup) {
  expect_single_error("robots:\n  groups:\n    - poses: [[0, 0, 0]]\n    - model: {radius: 0.1}\n",
                      "test.yaml:4:7: robots.groups.1: a group without robots: expected poses");
  expect_single_error("robots:\n  groups:\n    - {poses: []}\n",
                      "test.yaml:3:15: robots.groups.0.poses: expected 1 to 100000 poses");
  expect_single_error("robots:\n  groups:\n    - {generate: {count: 0}}\n",
                      "test.yaml:3:26: robots.groups.0.generate.count: ");
  expect_single_error("robots:\n  groups: []\n",
                      "test.yaml:2:11: robots.groups: expected a list of groups");
}

TEST(ScenarioYamlGroups, GroupsAndPosesAreAlternatives) {
  expect_single_error(
      "robots:\n  poses: [[0, 0, 0]]\n  groups:\n    - poses: [[1, 0, 0]]\n",
      "test.yaml:2:10: robots.poses: give either groups (each with its poses or generate) or");
  expect_single_error(
      "robots:\n  groups:\n    - poses: [[1, 0, 0]]\n      generate: {count: 2}\n",
      "test.yaml:4:17: robots.groups.0.generate: give either poses or generate in a group");
  expect_single_error(
      "robots:\n  groups:\n    - model: {saturation: group}\n      poses: [[1, 0, 0]]\n",
      "test.yaml:3:27: robots.groups.0.model.saturation: saturation is the team's");
  expect_single_error(
      "robots:\n  groups:\n    - {model: {radius: 0.1}, poses: [[0, 0, 0]], "
      "gnerate: {count: 2}}\n",
      "test.yaml:3:50: robots.groups.0.gnerate: unknown key, did you mean "
      "`generate`?");
}

TEST(ScenarioYamlGroups, AGeneratedGroupKeepsClearOfOtherGroupsByThePairsRadii) {
  // A big robot at the centre of a small group's circle: the circle runs through it.
  expect_single_error(
      "robots:\n  groups:\n    - {model: {radius: 1.5}, poses: [[2, 0, 0]]}\n"
      "    - {model: {radius: 0.2}, generate: {count: 4, layout: circle, radius: 2}}\n",
      "test.yaml:4:40: robots.groups.1.generate: cannot place 4 robots");
  // Two random groups in the same disk: every cross pair at least r_i + r_j apart, and the
  // second group's draws are not the first's.
  const Scenario s = load_scenario_text(
      "seed: 3\nrobots:\n  groups:\n"
      "    - {model: {radius: 0.6}, generate: {count: 30, radius: 9, min_spacing: 0}}\n"
      "    - {model: {radius: 0.1}, generate: {count: 60, radius: 9, min_spacing: 0}}\n",
      "t.yaml");
  ASSERT_EQ(s.robot_count(), 90);
  double closest_gap = 1e9;
  for (int i = 0; i < 30; ++i)
    for (int j = 30; j < 90; ++j) {
      const double d = std::hypot(s.poses[i].x - s.poses[j].x, s.poses[i].y - s.poses[j].y);
      closest_gap = std::min(closest_gap, d - 0.6 - 0.1);
    }
  EXPECT_GE(closest_gap, 0.0);
  EXPECT_LT(closest_gap, 0.5);  // they do pack: the check is by the pair's radii, not 2 x 0.6
  for (int k = 0; k < 30; ++k) EXPECT_NE(s.poses[k].x, s.poses[30 + k].x) << k;
  EXPECT_TRUE(depends_on_seed(s));
}

TEST(ScenarioYamlGroups, StartOverlapsUseEachPairsRadii) {
  // 0.5 m apart: two 0.2 m robots fit, a 0.2 m and a 0.4 m robot do not.
  const std::string two = "physics: box2d\nrobots:\n  groups:\n";
  EXPECT_NO_THROW(load_scenario_text(two + "    - {model: {radius: 0.2}, poses: [[0, 0, 0]]}\n"
                                           "    - {model: {radius: 0.2}, poses: [[0.5, 0, 0]]}\n",
                                     "t.yaml"));
  expect_single_error(two +
                          "    - {model: {radius: 0.2}, poses: [[0, 0, 0]]}\n"
                          "    - {model: {radius: 0.4}, poses: [[0.5, 0, 0]]}\n",
                      "test.yaml:4:38: robots.groups.0.poses.0: robots 0 and 1 overlap at the "
                      "start (distance 0.50 m < 0.60 m)");
  // A group's model that cannot be built is named at its own key.
  expect_single_error(
      "robots:\n  groups:\n    - {model: {footprint: [[0, 0], [1, 0], [2, 0]]}, "
      "poses: [[0, 0, 0]]}\n",
      "test.yaml:3:27: robots.groups.0.model.footprint: ");
}

TEST(ObstacleGeometry, SignedDistances) {
  Obstacle box;
  box.shape = ObstacleShape::box;
  box.center = {1, 1};
  box.size = {4, 2};
  box.angle = kPi / 2;  // now 2 wide, 4 tall
  EXPECT_NEAR(signed_distance(box, {1, 1}), -1.0, 1e-12);
  EXPECT_NEAR(signed_distance(box, {3, 1}), 1.0, 1e-12);
  EXPECT_NEAR(signed_distance(box, {1, 4}), 1.0, 1e-12);
  Obstacle triangle;
  triangle.shape = ObstacleShape::polygon;
  triangle.vertices = {{0, 0}, {2, 0}, {0, 2}};
  EXPECT_NEAR(signed_distance(triangle, {0, -1}), 1.0, 1e-12);
  EXPECT_LT(signed_distance(triangle, {0.5, 0.5}), 0.0);
  Obstacle circle;
  circle.center = {3, 4};
  circle.radius = 1;
  EXPECT_NEAR(signed_distance(circle, {0, 0}), 4.0, 1e-12);
}

// ParsedScenario (a sweep's runs): the same scenario, warnings and errors as load_scenario_text,
// though it loads a copy of a tree parsed once, whose copies have no file:line:col.

/// What a load gives, as text: the resolved scenario and its warnings, or every error message.
std::string load_outcome(const std::function<Scenario()>& load) {
  try {
    const Scenario s = load();
    std::string text = "source " + s.source + "\n" + write_scenario_yaml(s);
    for (const std::string& warning : s.warnings) text += "warning " + warning + "\n";
    return text;
  } catch (const InputError& error) {
    return "error\n" + joined(error.messages());
  }
}

void expect_same_as_text_load(const std::string& text, const std::vector<Override>& overrides,
                              const std::string& expected_start) {
  SCOPED_TRACE(text);
  const ParsedScenario parsed(text, "dir/test.yaml");
  const std::string from_text =
      load_outcome([&] { return load_scenario_text(text, "dir/test.yaml", overrides); });
  EXPECT_EQ(from_text.substr(0, expected_start.size()), expected_start) << from_text;
  // Twice: a load must not change the parsed tree for the next one.
  for (int k = 0; k < 2; ++k)
    EXPECT_EQ(load_outcome([&] { return parsed.load(overrides); }), from_text);
}

TEST(ParsedScenario, LoadsWhatTheTextLoads) {
  expect_same_as_text_load(kFullFile, {}, "source dir/test.yaml\n");
  expect_same_as_text_load(kFullFile, {{"duration", "12"}, {"seed", "12"}},
                           "source dir/test.yaml\n");
  // Overrides that create maps and append list items.
  expect_same_as_text_load(kTwoRobots, {{"robots.poses.2", "[4, 0, 0]"}, {"graph.k_nearest", "1"}},
                           "source dir/test.yaml\n");
}

TEST(ParsedScenario, ErrorsAndWarningsKeepTheirFileLineAndColumn) {
  // In the file's text (the copied tree has no marks: these must come from the text).
  expect_same_as_text_load(std::string(kTwoRobots) + "dt: 0.01\ndt: 0.02\n", {},
                           "error\ndir/test.yaml:6:1: dt: duplicate key");
  expect_same_as_text_load(std::string(kTwoRobots) + "duration: soon\n", {},
                           "error\ndir/test.yaml:5:11: duration: expected");
  expect_same_as_text_load("robots:\n  poses:\n    - [0, 0, 90]\n    - [2, 0, 0]\n", {},
                           "source dir/test.yaml\n");
  EXPECT_EQ(load_outcome([] {
              return ParsedScenario("robots:\n  poses:\n    - [0, 0, 90]\n    - [2, 0, 0]\n",
                                    "w.yaml")
                  .load();
            }).find("warning w.yaml:3:15: robots.poses.0.2: warning: an angle of 90 rad"),
            std::string::npos)
      << "a warning keeps its file:line:col";
  // In an override, and in both.
  expect_same_as_text_load(kTwoRobots, {{"dt", "-1"}}, "error\n--set dt=-1: dt: expected");
  expect_same_as_text_load(std::string(kTwoRobots) + "duration: soon\n", {{"dt", "[1"}},
                           "error\ndir/test.yaml:5:11: duration: expected");
  // Text that is no scenario map, or no YAML.
  expect_same_as_text_load("- 1\n- 2\n", {}, "error\ndir/test.yaml:1:1: expected a map");
  expect_same_as_text_load("robots: [\n", {}, "error\ndir/test.yaml:");
  expect_same_as_text_load("", {{"dt", "0.1"}}, "error\ndir/test.yaml:1:1: empty scenario file");
}

TEST(ParsedScenario, LoadsFromTwoThreadsAtOnce) {
  const ParsedScenario parsed(kFullFile, "full.yaml");
  const std::string expected = load_outcome([&] { return parsed.load({{"seed", "1"}}); });
  std::vector<std::string> outcomes(2);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 50; ++k) {
        const std::string outcome = load_outcome([&] { return parsed.load({{"seed", "1"}}); });
        if (outcome != expected) outcomes[t] = outcome;
      }
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(outcomes[0], "");
  EXPECT_EQ(outcomes[1], "");
}

}  // namespace
}  // namespace swarmbox
