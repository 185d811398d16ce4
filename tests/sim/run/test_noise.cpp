// `noise` and `comm` (docs/noise.md): each injected noise has the mean and spread it is said to
// have (fixed seeds, bounds computed from the sample size: a true law fails them with probability
// about 1e-5 per check), zero settings are byte-identical to none, the same seed repeats a run and
// another seed does not, and a delayed or lossy law gives the command computed by hand from the
// states it should have seen.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/controller.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/random.hpp"
#include "sim/run/control_stage.hpp"
#include "sim/run/neighbour_information.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"
#include "sim/sensing/graph.hpp"

namespace swarmbox {
namespace {

constexpr double kZ = 4.42;  // two-sided normal quantile for p = 1e-5

/// What the probe laws saw last (the stage runs on one thread).
struct Seen {
  Observation observation;
  std::vector<NeighbourView> neighbours;
};
Seen seen;

class Probe final : public Controller {
 public:
  UnicycleCommand command(const Observation& o) const override {
    seen.observation = o;
    seen.neighbours.assign(o.neighbours.begin(), o.neighbours.end());
    return {0.5, 0.25};
  }
};

void register_probes() {
  static const bool done = [] {
    for (const bool inertial : {true, false}) {
      LawDefinition probe;
      probe.name = inertial ? "noise_probe_inertial" : "noise_probe_local";
      probe.description = "notes its observation, drives at (0.5, 0.25)";
      probe.frame = inertial ? ObservationFrame::inertial : ObservationFrame::local;
      probe.error_kind = FormationErrorKind::group_diameter;
      probe.heading_reference = HeadingReference{HeadingReference::Kind::none, 0.0, {}};
      probe.default_tolerance = [](const ToleranceInputs&) { return 0.1; };
      probe.make = [](const ParameterValues&) { return std::make_unique<Probe>(); };
      register_law(std::move(probe));
    }
    return true;
  }();
  EXPECT_TRUE(done);
}

Scenario scenario_of(const std::string& extra, const std::string& law = "noise_probe_inertial") {
  register_probes();
  return load_scenario_text(R"(duration: 1000
dt: 0.01
physics: kinematic
robots:
  poses: [[0, 0, 0.3], [4, 3, 0], [-2, 1, 1]]
controller: {law: )" + law + "}\n" +
                                extra,
                            "noise.yaml");
}

std::vector<RobotState> states_of(const Scenario& s) {
  std::vector<RobotState> states;
  for (const Pose& p : s.poses) states.push_back({p.x, p.y, p.theta, 0.0, 0.0, 0.0});
  return states;
}

struct Moments {
  double mean = 0.0, std = 0.0;
  std::size_t n = 0;
};
Moments moments(const std::vector<double>& xs) {
  Moments m;
  m.n = xs.size();
  for (double x : xs) m.mean += x;
  m.mean /= static_cast<double>(m.n);
  double ss = 0.0;
  for (double x : xs) ss += (x - m.mean) * (x - m.mean);
  m.std = std::sqrt(ss / static_cast<double>(m.n - 1));
  return m;
}

/// The sample mean of N draws of N(0, sigma^2) lies within kZ sigma / sqrt(N) of 0, and the sample
/// standard deviation within kZ sigma / sqrt(2 (N - 1)) of sigma (its large-N normal law).
void expect_normal(const std::vector<double>& xs, double sigma, const char* what) {
  const Moments m = moments(xs);
  const double n = static_cast<double>(m.n);
  EXPECT_LE(std::abs(m.mean), kZ * sigma / std::sqrt(n)) << what << ": mean " << m.mean;
  EXPECT_LE(std::abs(m.std - sigma), kZ * sigma / std::sqrt(2.0 * (n - 1.0)))
      << what << ": std " << m.std << " vs " << sigma;
}

/// Runs the control stage for `periods` periods at fixed states and collects f(observation).
template <class F>
std::vector<double> observe(const Scenario& s, int periods, F&& f) {
  const CommunicationGraph graph(s);
  ControlStage stage(s, graph, /*within_period=*/false);
  const std::vector<RobotState> states = states_of(s);
  std::vector<int> nearest(states.size(), -1);
  std::vector<UnicycleCommand> commands(states.size());
  std::vector<double> out;
  for (int k = 0; k < periods; ++k) {
    stage.run(states, {}, {}, nearest, k * s.dt, commands);  // robot 2 is evaluated last
    out.push_back(f(states, seen.observation, seen.neighbours));
  }
  return out;
}

constexpr int kPeriods = 20000;

TEST(Noise, RangeNoiseIsGaussianWithItsStd) {
  const Scenario s = scenario_of("noise: {range_std: 0.05}");
  const auto xs = observe(s, kPeriods, [](const auto& st, const Observation& o, const auto& nb) {
    // robot 2's view of robot 0 (inertial: position relative to its own exact position)
    const Eigen::Vector2d true_d(st[0].x - st[2].x, st[0].y - st[2].y);
    return (nb[0].position - o.position).norm() - true_d.norm();
  });
  expect_normal(xs, 0.05, "range");
}

TEST(Noise, BearingNoiseIsGaussianWithItsStdInTheLocalFrame) {
  const Scenario s = scenario_of("noise: {bearing_std: 0.1}", "noise_probe_local");
  const auto xs = observe(s, kPeriods, [](const auto& st, const Observation&, const auto& nb) {
    const double dx = st[1].x - st[2].x, dy = st[1].y - st[2].y;
    const double c = std::cos(st[2].theta), si = std::sin(st[2].theta);
    const double true_b = std::atan2(-si * dx + c * dy, c * dx + si * dy);
    const double b = std::atan2(nb[1].relative.y(), nb[1].relative.x());
    return std::remainder(b - true_b, 2.0 * std::numbers::pi);
  });
  expect_normal(xs, 0.1, "bearing");
}

TEST(Noise, HeadingNoiseIsGaussianWithItsStd) {
  const Scenario s = scenario_of("noise: {heading_std: 0.02}");
  const auto xs = observe(s, kPeriods, [](const auto& st, const Observation& o, const auto& nb) {
    EXPECT_EQ(nb[0].position, Eigen::Vector2d(st[0].x, st[0].y));  // neighbours stay exact
    return o.theta - st[2].theta;
  });
  expect_normal(xs, 0.02, "heading");
}

TEST(Noise, WheelNoiseMultipliesEachWheelSpeed) {
  const Scenario s = scenario_of("noise: {wheel_std: 0.1}");
  const CommunicationGraph graph(s);
  ControlStage stage(s, graph, false);
  const std::vector<RobotState> states = states_of(s);
  std::vector<int> nearest(3, -1);
  std::vector<UnicycleCommand> commands(3);
  std::vector<double> left, right;
  const double b = s.model.wheel_base;
  for (int k = 0; k < kPeriods; ++k) {
    stage.run(states, {}, {}, nearest, k * s.dt, commands);
    ASSERT_EQ(commands[1].u, 0.5);  // the law's command itself is untouched (recorded as u_cmd)
    const UnicycleCommand a = stage.actuated(commands)[1];
    std::vector<UnicycleCommand> loop(3);  // the closed loop a backend integrates: the same
    stage.commands(states, loop);
    ASSERT_EQ(loop[1].u, a.u);
    ASSERT_EQ(loop[1].omega, a.omega);
    left.push_back((a.u - a.omega * b / 2) / (0.5 - 0.25 * b / 2) - 1.0);
    right.push_back((a.u + a.omega * b / 2) / (0.5 + 0.25 * b / 2) - 1.0);
  }
  expect_normal(left, 0.1, "left wheel");
  expect_normal(right, 0.1, "right wheel");
  // The two wheels are independent: |sample correlation| <= kZ / sqrt(N) under independence.
  const Moments l = moments(left), r = moments(right);
  double cov = 0.0;
  for (int k = 0; k < kPeriods; ++k) cov += (left[k] - l.mean) * (right[k] - r.mean);
  cov /= (kPeriods - 1) * l.std * r.std;
  EXPECT_LE(std::abs(cov), kZ / std::sqrt(double(kPeriods)));
}

TEST(Noise, DropoutLosesTheGivenFractionOfMessages) {
  const Scenario s = scenario_of("comm: {dropout: 0.3}");
  const CommunicationGraph graph(s);
  NeighbourInformation info(s, graph.most_neighbours(), true);
  const std::vector<RobotState> states = states_of(s);
  std::int64_t delivered = 0, total = 0;
  for (int k = 0; k < kPeriods; ++k) {
    info.receive(k, states, graph, {});
    for (int i = 0; i < 3; ++i)
      for (const HeldMessage& m : info.messages(i)) {
        delivered += m.step == k;
        ++total;
      }
  }
  // Every neighbour is heard by step ~20 (0.3^20), so total counts almost every message.
  EXPECT_GE(total, 6 * kPeriods - 60);
  const double p = 0.3, n = static_cast<double>(total);
  const double lost = 1.0 - static_cast<double>(delivered) / n;
  EXPECT_LE(std::abs(lost - p), kZ * std::sqrt(p * (1 - p) / n)) << "lost fraction " << lost;
}

TEST(Noise, DrawsOfARobotDoNotDependOnOtherRobots) {
  const Scenario three = scenario_of("noise: {range_std: 0.05, bearing_std: 0.1}");
  Scenario four = three;
  four.poses.push_back({9, 9, 0});
  const CommunicationGraph g3(three), g4(four);
  NeighbourInformation a(three, g3.most_neighbours(), true), b(four, g4.most_neighbours(), true);
  for (std::int64_t k = 0; k < 50; ++k) {
    EXPECT_EQ(a.measurement_noise(0, 1, k), b.measurement_noise(0, 1, k));
    EXPECT_NE(a.measurement_noise(0, 1, k), a.measurement_noise(0, 2, k));
    EXPECT_NE(a.measurement_noise(0, 1, k), a.measurement_noise(1, 0, k));
  }
}

/// fig3 (law (11), ring of four) for 5 s with extra `--set`s (space-separated), on one backend.
Recording run_of(const std::string& extra, Physics physics, std::uint64_t seed = 1) {
  std::vector<Override> overrides{parse_override("duration=5")};
  std::size_t from = 0;
  while (from < extra.size()) {
    const std::size_t to = std::min(extra.find(' ', from), extra.size());
    overrides.push_back(parse_override(extra.substr(from, to - from)));
    from = to + 1;
  }
  Scenario s = load_scenario_file(
      std::string(SWARMBOX_SCENARIO_DIR) + "/paper/fig3_formation_travel.yaml", overrides);
  s.physics = physics;
  s.seed = seed;
  return run_scenario(s).recording;
}

bool same(const Recording& a, const Recording& b) {
  if (a.time != b.time || a.formation_error != b.formation_error) return false;
  if (a.samples.size() != b.samples.size()) return false;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const RobotSample &p = a.samples[k], &q = b.samples[k];
    if (p.x != q.x || p.y != q.y || p.theta != q.theta || p.u != q.u || p.omega != q.omega ||
        p.u_cmd != q.u_cmd || p.omega_cmd != q.omega_cmd || p.slip != q.slip || p.mode != q.mode)
      return false;
  }
  return true;
}

constexpr const char* kZeros =
    "noise.range_std=0 noise.bearing_std=0 noise.heading_std=0 noise.wheel_std=0 "
    "comm.dropout=0 comm.delay=0";

TEST(Noise, ZeroSettingsAreByteIdenticalToNone) {
  for (const Physics physics : {Physics::kinematic, Physics::box2d})
    EXPECT_TRUE(same(run_of("", physics), run_of(kZeros, physics))) << to_string(physics);
}

TEST(Noise, SameSeedRepeatsARunAndAnotherSeedDoesNot) {
  const std::vector<std::string> settings = {
      "noise.range_std=0.05", "noise.bearing_std=0.02", "noise.heading_std=0.02",
      "noise.wheel_std=0.05", "comm.dropout=0.3",       "comm.dropout=0.3 comm.delay=0.2"};
  for (const Physics physics : {Physics::kinematic, Physics::box2d})
    for (const std::string& setting : settings) {
      const Recording a = run_of(setting, physics, 1);
      EXPECT_TRUE(same(a, run_of(setting, physics, 1))) << setting;
      EXPECT_FALSE(same(a, run_of(setting, physics, 2))) << setting;
      EXPECT_FALSE(same(a, run_of("", physics, 1))) << setting << ": the setting acts";
    }
  // Delay alone is deterministic: the seed does not matter, but it acts.
  const Recording d = run_of("comm.delay=0.2", Physics::kinematic, 1);
  EXPECT_TRUE(same(d, run_of("comm.delay=0.2", Physics::kinematic, 2)));
  EXPECT_FALSE(same(d, run_of("", Physics::kinematic, 1)));
}

/// States of three robots that all move every step (so every step's state is distinct).
std::vector<RobotState> moving(int k) {
  std::vector<RobotState> s;
  for (int j = 0; j < 3; ++j)
    s.push_back({-3.0 + 3.0 * j + 0.05 * k * (j + 1), 0.5 * j - 0.02 * k, 0.3 * j + 0.01 * k * j,
                 0.0, 0.0, 0.0});
  return s;
}

/// Runs formation_travel (11) with `extra` for `steps` periods over moving() and checks each
/// robot's command against the law evaluated on the observation `expected(k, i)` built by hand.
template <class Expected>
void expect_commands(const std::string& extra, int steps, Expected&& expected) {
  const Scenario s = scenario_of(extra, "formation_travel");
  const CommunicationGraph graph(s);
  ControlStage stage(s, graph, false);
  const auto law = s.controller.law().make(s.controller.parameters);
  std::vector<int> nearest(3, -1);
  std::vector<UnicycleCommand> commands(3);
  for (int k = 0; k < steps; ++k) {
    const std::vector<RobotState> states = moving(k);
    stage.run(states, {}, {}, nearest, k * s.dt, commands);
    for (int i = 0; i < 3; ++i) {
      std::vector<NeighbourView> views;
      Observation o;
      o.robot = i;
      o.time = k * s.dt;
      o.dt = s.dt;
      o.position = {states[i].x, states[i].y};
      o.theta = states[i].theta;
      for (int j = 0; j < 3; ++j) {
        if (j == i) continue;
        const std::optional<int> from = expected(k, i, j);  // the step whose state i holds of j
        if (!from) continue;
        NeighbourView v;
        v.position = {moving(*from)[j].x, moving(*from)[j].y};
        v.spacing = std::sqrt(s.controller.c);
        v.c = s.controller.c;
        v.id = j;
        views.push_back(v);
      }
      o.neighbours = views;
      const UnicycleCommand want = law->command(o);
      EXPECT_EQ(commands[i].u, want.u) << "step " << k << " robot " << i;
      EXPECT_EQ(commands[i].omega, want.omega) << "step " << k << " robot " << i;
    }
  }
}

TEST(Noise, ADelayedLawUsesTheStatesOfDelayStepsAgo) {
  // delay 0.03 s = 3 steps; before t = 0.03 s the initial state.
  expect_commands("comm: {delay: 0.03}", 12,
                  [](int k, int, int) -> std::optional<int> { return std::max(0, k - 3); });
}

TEST(Noise, ALossyLawUsesTheLastMessageReceived) {
  const std::uint64_t seed = 1;  // scenario_of's default
  int losses = 0, unheard = 0;
  expect_commands("comm: {dropout: 0.5}", 40, [&](int k, int i, int j) -> std::optional<int> {
    for (int m = k; m >= 0; --m)
      if (random_uniform(seed, i, RandomPurpose::comm_dropout, edge_counter(m, j)) >= 0.5) {
        losses += m != k;
        return m;
      }
    ++unheard;  // never heard yet: left out of the observation
    return std::nullopt;
  });
  EXPECT_GT(losses, 10);  // the test did see held messages
  EXPECT_GT(unheard, 0);  // and neighbours not heard from yet
}

TEST(Noise, ADelayedLocalLawSeesTheRelativePositionMeasuredThen) {
  const Scenario s = scenario_of("comm: {delay: 0.02}", "noise_probe_local");
  const CommunicationGraph graph(s);
  ControlStage stage(s, graph, false);
  std::vector<int> nearest(3, -1);
  std::vector<UnicycleCommand> commands(3);
  for (int k = 0; k < 8; ++k) {
    stage.run(moving(k), {}, {}, nearest, k * s.dt, commands);
    const std::vector<RobotState> then = moving(std::max(0, k - 2));
    const RobotState &me = then[2], &other = then[0];  // robot 2 (last evaluated) of robot 0
    const double c = std::cos(me.theta), si = std::sin(me.theta);
    const double dx = other.x - me.x, dy = other.y - me.y;
    ASSERT_EQ(seen.neighbours.size(), 2u);
    EXPECT_EQ(seen.neighbours[0].relative, Eigen::Vector2d(c * dx + si * dy, -si * dx + c * dy));
  }
}

std::vector<std::string> errors_of(const std::string& text) {
  try {
    load_scenario_text(text, "bad.yaml");
  } catch (const InputError& error) {
    return error.messages();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return {};
}

TEST(Noise, BadSettingsAreErrorsAtTheirKey) {
  const std::string head = "duration: 1\ndt: 0.01\nrobots:\n  poses: [[0, 0, 0], [3, 0, 0]]\n";
  EXPECT_EQ(errors_of(head + "noise:\n  range_std: -0.1\n  whel_std: 0.1\n"),
            (std::vector<std::string>{
                "bad.yaml:6:14: noise.range_std: expected a number >= 0 and <= 1000000, got -0.1",
                "bad.yaml:7:3: noise.whel_std: unknown key, did you mean `wheel_std`?"}));
  EXPECT_EQ(errors_of(head + "noise: {bearing_std: -1deg}\n"),
            (std::vector<std::string>{"bad.yaml:5:22: noise.bearing_std: expected an angle >= 0 "
                                      "and <= 6.283185307179586 rad, got -1deg = "
                                      "-0.017453292519943295 rad"}));
  EXPECT_EQ(errors_of(head + "comm: {dropout: 1}\n"),
            (std::vector<std::string>{
                "bad.yaml:5:17: comm.dropout: expected a number >= 0 and < 1, got 1"}));
  EXPECT_EQ(errors_of(head + "comm: {dropout: -0.1}\n"),
            (std::vector<std::string>{
                "bad.yaml:5:17: comm.dropout: expected a number >= 0 and < 1, got -0.1"}));
  EXPECT_EQ(errors_of(head + "comm:\n  delay: 0.015\n"),
            (std::vector<std::string>{"bad.yaml:6:10: comm.delay: expected a whole number of "
                                      "control periods dt = 0.01 s, got 0.015 s = 1.5 periods"}));
  EXPECT_EQ(errors_of(head + "comm: {delay: 2}\n"),
            (std::vector<std::string>{
                "bad.yaml:5:15: comm.delay: expected a delay <= duration = 1 s, got 2"}));
  EXPECT_EQ(errors_of(head + "cmm: {delay: 0}\n"),
            (std::vector<std::string>{"bad.yaml:5:1: cmm: unknown key, did you mean `comm`?"}));
  // A whole number of periods is accepted, also when dt does not divide it exactly in binary.
  EXPECT_EQ(load_scenario_text(head + "comm: {delay: 0.07}\n", "ok.yaml").delay_steps(), 7);
}

TEST(Noise, ScenarioYamlWritesTheSettingsBack) {
  const Scenario s = scenario_of(
      "noise: {range_std: 0.05, bearing_std: 0.01, heading_std: 0.02, wheel_std: 0.1}\n"
      "comm: {dropout: 0.25, delay: 0.3}\n");
  const Scenario back = load_scenario_text(write_scenario_yaml(s), "back.yaml");
  EXPECT_EQ(back.noise.range_std, 0.05);
  EXPECT_EQ(back.noise.bearing_std, 0.01);
  EXPECT_EQ(back.noise.heading_std, 0.02);
  EXPECT_EQ(back.noise.wheel_std, 0.1);
  EXPECT_EQ(back.comm.dropout, 0.25);
  EXPECT_EQ(back.comm.delay, 0.3);
}

std::vector<std::string> warnings_of(const std::string& extra, const std::string& law,
                                     const std::string& poses = "[[0, 0, 0], [3, 0, 0]]") {
  const Scenario s = load_scenario_text(
      "robots:\n  poses: " + poses + "\ncontroller: {law: " + law + "}\n" + extra, "w.yaml");
  return feasibility_warnings(s, analyse_graph(s));
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(Noise, CheckWarnsWhenANoiseCannotAct) {
  EXPECT_TRUE(mentions(warnings_of("sensor: {noise_std: 0.1}\n", "rendezvous"),
                       "sensor.noise_std perturbs only the obstacle ray scan"));
  EXPECT_FALSE(mentions(warnings_of("sensor: {noise_std: 0.1}\navoidance: {}\n", "rendezvous"),
                        "sensor.noise_std"));
  EXPECT_TRUE(mentions(warnings_of("comm: {dropout: 0.1}\n", "rendezvous", "[[0, 0, 0]]"),
                       "no robot hears another"));
  EXPECT_TRUE(mentions(warnings_of("noise: {range_std: 0.1}\n", "rendezvous", "[[0, 0, 0]]"),
                       "no robot hears another"));
  EXPECT_FALSE(mentions(warnings_of("comm: {dropout: 0.1}\n", "rendezvous"), "hears"));
  EXPECT_TRUE(mentions(warnings_of("noise: {heading_std: 0.1}\n", "invariant"),
                       "noise.heading_std perturbs a robot's own heading"));
  EXPECT_FALSE(mentions(warnings_of("noise: {heading_std: 0.1}\n", "rendezvous"), "heading_std"));
}

TEST(Noise, OnlyRandomScenariosDependOnTheSeed) {
  const auto of = [](const std::string& extra) { return depends_on_seed(scenario_of(extra)); };
  EXPECT_FALSE(of(""));
  EXPECT_FALSE(of("comm: {delay: 0.1}\n"));
  EXPECT_FALSE(of("sensor: {noise_std: 0.1}\n"));  // no avoidance: no rays cast
  EXPECT_TRUE(of("sensor: {noise_std: 0.1}\navoidance: {}\n"));
  for (const char* key : {"range_std", "bearing_std", "heading_std", "wheel_std"})
    EXPECT_TRUE(of(std::string("noise: {") + key + ": 0.1}\n")) << key;
  EXPECT_TRUE(of("comm: {dropout: 0.1}\n"));
}

}  // namespace
}  // namespace swarmbox
