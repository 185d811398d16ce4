// A law written outside swarmbox, as a user's own project would write it: a row, an evaluator and
// register_law(). Nothing else in swarmbox changes, yet the loader validates its keys, scenario
// files select it (`controller.law: user_drive`), the run uses its evaluator, frame, sensing and
// metrics rules, and scenario.yaml writes it back exactly.
#include <cmath>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/controller.hpp"
#include "sim/base/errors.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {
namespace {

constexpr double pi = std::numbers::pi;

/// user_drive: every robot drives at a constant (u, omega) from its parameters, one of each kind.
class Drive final : public Controller {
 public:
  explicit Drive(const ParameterValues& values)
      : u_(values.number("speed") * (values.flag("reverse") ? -1.0 : 1.0) *
           (values.choice_name("mode") == "scaled" ? values.number("repeat") : 1.0)),
        omega_(values.number("turn")),
        cap_(values.optional_number("cap")) {}
  UnicycleCommand command(const Observation&) const override {
    return {cap_ ? std::min(u_, *cap_) : u_, omega_};
  }

 private:
  double u_, omega_;
  std::optional<double> cap_;
};

/// What user_probe saw first of each robot (a test's window into the control stage).
struct Seen {
  std::mutex mutex;
  std::vector<Observation> observations;
  std::vector<std::vector<NeighbourView>> neighbours;
};
Seen seen;

/// user_probe: a local-frame spacing law that may sense the nearest robot; it stands still and
/// notes what it observes.
class Probe final : public Controller {
 public:
  UnicycleCommand command(const Observation& observation) const override {
    std::lock_guard lock(seen.mutex);
    seen.observations.push_back(observation);
    seen.neighbours.emplace_back(observation.neighbours.begin(), observation.neighbours.end());
    return {};
  }
};

/// user_scan: u = the range of beam 0 (straight ahead), or -1 without a scan; omega = the
/// angle of beam 1. A window on Observation::ranges and ray_angles.
class Scan final : public Controller {
 public:
  UnicycleCommand command(const Observation& o) const override {
    if (o.ranges.empty()) return {-1.0, 0.0};
    return {std::min(o.ranges[0], 100.0), o.ray_angles[1] + (std::isinf(o.ranges[1]) ? 0.0 : 10.0)};
  }
};

void register_user_laws() {
  static const bool registered = [] {
    using Kind = ParameterSpec::Kind;
    LawDefinition drive;
    drive.name = "user_drive";
    drive.description = "constant speed and turn rate";
    drive.frame = ObservationFrame::inertial;
    drive.error_kind = FormationErrorKind::group_diameter;
    drive.heading_reference = HeadingReference{HeadingReference::Kind::fixed, 0.25, {}};
    drive.default_tolerance = [](const ToleranceInputs& in) { return 0.3 + 0 * in.robots; };
    drive.parameters = {
        {"speed", Kind::number, 0.5, 0.0, 10.0, false, false, {}, "m/s", "forward speed"},
        {"turn", Kind::angle, 0.0, -pi, pi, false, false, {}, "rad/s", "turn rate"},
        {"mode", Kind::choice, 0, 0, 1, false, false, {"plain", "scaled"}, "", "scale u?"},
        {"repeat", Kind::integer, 1, 1, 5, false, false, {}, "", "speed factor when scaled"},
        {"reverse", Kind::boolean, 0, 0, 1, false, false, {}, "", "drive backwards"},
        {"cap", Kind::optional_number, kNotObserved, 0, 100, true, false, {}, "m/s", "u limit"}};
    drive.make = [](const ParameterValues& values) { return std::make_unique<Drive>(values); };
    LawDefinition scan = drive;  // same rules, its own evaluator and no parameters
    register_law(std::move(drive));

    LawDefinition probe;
    probe.name = "user_probe";
    probe.description = "stands still, notes its observations";
    probe.frame = ObservationFrame::local;
    probe.uses_spacing = true;
    probe.nearest_sensing = true;
    probe.error_kind = FormationErrorKind::edge_spacing;
    probe.heading_reference = HeadingReference{HeadingReference::Kind::none, 0.0, {}};
    probe.default_tolerance = [](const ToleranceInputs& in) { return 0.1 * in.smallest_spacing; };
    probe.make = [](const ParameterValues&) { return std::make_unique<Probe>(); };
    register_law(std::move(probe));

    scan.name = "user_scan";
    scan.description = "drives at the range of its first beam, turns at the second beam's angle";
    scan.parameters.clear();
    scan.make = [](const ParameterValues&) { return std::make_unique<Scan>(); };
    register_law(std::move(scan));
    return true;
  }();
  EXPECT_TRUE(registered);
}

constexpr const char* kRobots = R"(duration: 2.0
dt: 0.01
physics: kinematic
robots:
  poses:
    - [0, 0, 0]
    - [5, 0, 1.0]
    - [5.5, 3, -2.0]
)";

std::string with_controller(const std::string& controller) {
  return std::string(kRobots) + "controller: " + controller + "\n";
}

std::vector<std::string> errors_of(const std::string& text) {
  try {
    load_scenario_text(text, "user.yaml");
  } catch (const InputError& error) {
    return error.messages();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return {};
}

TEST(UserLaw, IsSelectedAndValidatedLikeThePapersLaws) {
  register_user_laws();
  const Scenario s = load_scenario_text(
      with_controller("{law: user_drive, speed: 0.4, turn: 30deg, mode: scaled, repeat: 3, "
                      "reverse: true, cap: 7}"),
      "user.yaml");
  const ParameterValues& p = s.controller.parameters;
  EXPECT_EQ(s.controller.law().name, "user_drive");
  EXPECT_EQ(p.number("speed"), 0.4);
  EXPECT_DOUBLE_EQ(p.number("turn"), pi / 6);
  EXPECT_EQ(p.choice_name("mode"), "scaled");
  EXPECT_EQ(p.number("repeat"), 3.0);
  EXPECT_TRUE(p.flag("reverse"));
  EXPECT_EQ(p.optional_number("cap"), 7.0);

  const auto one = [](const std::string& controller) {
    const auto messages = errors_of(with_controller(controller));
    EXPECT_EQ(messages.size(), 1u);
    return messages.empty() ? std::string() : messages[0];
  };
  EXPECT_EQ(one("{law: user_drive, repeat: 2.5}"),
            "user.yaml:9:39: controller.repeat: expected an integer from 1 to 5, got 2.5");
  EXPECT_NE(one("{law: user_drive, reverse: maybe}").find("controller.reverse: expected"),
            std::string::npos);
  EXPECT_NE(one("{law: user_drive, mode: scald}").find("did you mean `scaled`?"),
            std::string::npos);
  EXPECT_NE(one("{law: user_drive, speed: -1}").find("expected a number >= 0 and <= 10"),
            std::string::npos);
  EXPECT_EQ(one("{law: user_drive, c: 4}"),
            "user.yaml:9:31: controller.c: not a parameter of law user_drive; c is a parameter "
            "of formation, formation_travel, invariant and user_probe");
  EXPECT_EQ(one("{law: rendezvous, speed: 1}"),
            "user.yaml:9:31: controller.speed: not a parameter of law rendezvous (6); speed is "
            "a parameter of user_drive");
  EXPECT_NE(one("{law: user_drve}").find("did you mean `user_drive`?"), std::string::npos);
  // --set selects it too (sweeps' --param take the same path).
  const Scenario set = load_scenario_text(with_controller("{law: rendezvous}"), "user.yaml",
                                          {{"controller", "{law: user_drive, speed: 2}"}});
  EXPECT_EQ(set.controller.law().name, "user_drive");
  EXPECT_EQ(set.controller.parameters.number("speed"), 2.0);
}

TEST(UserLaw, ScenarioYamlWritesItBackExactly) {
  register_user_laws();
  const Scenario s = load_scenario_text(
      with_controller("{law: user_drive, speed: 0.1, turn: 0.3, mode: scaled, repeat: 4, "
                      "reverse: true, cap: 0.35}"),
      "user.yaml");
  const std::string written = write_scenario_yaml(s);
  for (const char* line :
       {"  law: user_drive", "  speed: 0.1  # m/s", "  turn: 0.3  # rad/s", "  mode: scaled",
        "  repeat: 4", "  reverse: true", "  cap: 0.35  # m/s"})
    EXPECT_NE(written.find(std::string(line) + "\n"), std::string::npos) << line << "\n" << written;
  EXPECT_EQ(written.find("  c: "), std::string::npos) << "no spacing: no c";
  const Scenario again = load_scenario_text(written, "scenario.yaml");
  EXPECT_EQ(&again.controller.law(), &s.controller.law());
  EXPECT_TRUE(again.controller.parameters == s.controller.parameters);
  EXPECT_EQ(write_scenario_yaml(again), write_scenario_yaml([&] {
              Scenario same = s;
              same.source = "scenario.yaml";
              return same;
            }()));
}

TEST(UserLaw, RunsWithItsEvaluatorAndItsRowsMetrics) {
  register_user_laws();
  const double turn = 0.5, speed = 0.4;
  const Scenario s =
      load_scenario_text(with_controller("{law: user_drive, speed: 0.4, turn: 0.5}"), "user.yaml");
  const RunResult result = run_scenario(s);
  // Constant (u, omega): each robot on its circle, x = x0 + u/omega (sin th - sin th0).
  const int last = result.recording.sample_count() - 1;
  for (int i = 0; i < s.robot_count(); ++i) {
    const Pose& p0 = s.poses[i];
    const double theta = p0.theta + turn * s.duration;
    const RobotSample& r = result.recording.at(last, i);
    EXPECT_NEAR(r.theta, theta, 1e-9);
    EXPECT_NEAR(r.x, p0.x + speed / turn * (std::sin(theta) - std::sin(p0.theta)), 1e-5);
    EXPECT_NEAR(r.y, p0.y - speed / turn * (std::cos(theta) - std::cos(p0.theta)), 1e-5);
    EXPECT_EQ(r.u_cmd, speed);
    EXPECT_EQ(r.omega_cmd, turn);
  }
  EXPECT_EQ(result.metrics.tolerance, 0.3);  // the row's rule
  ASSERT_TRUE(result.metrics.heading_error);
  double worst = 0.0;  // against the row's fixed reference, 0.25 rad
  for (int i = 0; i < s.robot_count(); ++i)
    worst = std::max(worst,
                     std::abs(std::remainder(result.recording.at(last, i).theta - 0.25, 2 * pi)));
  EXPECT_NEAR(*result.metrics.heading_error, worst, 1e-12);
}

TEST(UserLaw, ALocalLawWithNearestSensingSeesOnlyItsNearestRobotInItsOwnFrame) {
  register_user_laws();
  {
    std::lock_guard lock(seen.mutex);
    seen.observations.clear();
    seen.neighbours.clear();
  }
  Scenario s = load_scenario_text(
      with_controller("{law: user_probe, spacing: 2, sensing: nearest}"), "user.yaml");
  s.duration = s.dt;  // one step: one evaluation per robot at the start, then the integrator's
  const RunResult result = run_scenario(s);
  ASSERT_GE(seen.observations.size(), 3u);
  // Robot 1 at (5, 0) heading 1 rad: its nearest robot is 2 at (5.5, 3).
  const Observation& o = seen.observations[1];
  const std::vector<NeighbourView>& views = seen.neighbours[1];
  EXPECT_EQ(o.robot, 1);
  EXPECT_EQ(o.time, 0.0);
  EXPECT_EQ(o.dt, 0.01);
  EXPECT_TRUE(std::isnan(o.position.x()) && std::isnan(o.theta));  // not observed: local
  ASSERT_EQ(views.size(), 1u);
  EXPECT_EQ(views[0].id, 2);
  EXPECT_TRUE(std::isnan(views[0].position.x()));
  const double dx = 0.5, dy = 3.0, th = 1.0;
  EXPECT_NEAR(views[0].relative.x(), std::cos(th) * dx + std::sin(th) * dy, 1e-12);
  EXPECT_NEAR(views[0].relative.y(), -std::sin(th) * dx + std::cos(th) * dy, 1e-12);
  EXPECT_EQ(views[0].c, 4.0);
  EXPECT_EQ(views[0].spacing, 2.0);
  EXPECT_TRUE(std::isnan(views[0].branch));  // the law has no angle that jumps
  // formation_error over the nearest pairs (edge_spacing), the tolerance from the row.
  EXPECT_NEAR(result.metrics.tolerance, 0.2, 1e-12);
  const double d01 = 5.0, d12 = std::hypot(0.5, 3.0);
  EXPECT_NEAR(result.metrics.formation_error, std::max(std::abs(d01 - 2), std::abs(d12 - 2)), 1e-9);
}

TEST(UserLaw, ObservesItsRayScan) {
  register_user_laws();
  // One robot at the origin heading +x, a wall whose near face is 2 m ahead; 4 beams (0, 90,
  // 180, 270 degrees), 3 m range: beam 0 reads 2 m, beam 1 nothing (+infinity).
  const std::string robot = R"(duration: 0.01
dt: 0.01
physics: kinematic
robots:
  poses:
    - [0, 0, 0]
controller: {law: user_scan}
obstacles:
  - {box: {center: [2.5, 0], size: [1, 4]}}
)";
  const Scenario with_sensor = load_scenario_text(
      robot + "avoidance: {strategy: paper, r_detection: 0.1}\nsensor: {rays: 4, range: 3.0}\n",
      "user.yaml");
  const RobotSample first = run_scenario(with_sensor).recording.at(1, 0);
  EXPECT_NEAR(first.u_cmd, 2.0, 1e-12);
  EXPECT_NEAR(first.omega_cmd, pi / 2, 1e-12);  // beam 1's angle; it hit nothing
  // No avoidance, no sensor: no scan.
  const Scenario without = load_scenario_text(robot, "user.yaml");
  EXPECT_EQ(run_scenario(without).recording.at(1, 0).u_cmd, -1.0);
}

}  // namespace
}  // namespace swarmbox
