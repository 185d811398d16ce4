// The kinematic backend: the paper's unicycle model (1),
//   x' = u cos(theta),  y' = u sin(theta),  theta' = omega,
// integrated one of two ways (`kinematic.integrator`):
// - closed loop (adaptive, rk4): the control law evaluated continuously, as in the paper's
//   analysis. adaptive integrates each control period by Dormand-Prince 5(4) with step control,
//   so the stiff start of docs/reproduction.md #7 (|u| of tens of m/s, k_d down to -e^c) is taken
//   in as many small internal steps as accuracy needs while calm stretches take one step per
//   period; rk4 takes one classic Runge-Kutta 4 step per period.
// - sampled data (hold): the period's command held (zero-order hold, as box2d and a digital
//   controller do) and each robot moved exactly along the arc that a constant (u, omega) draws;
//   one law evaluation per period.
// No contacts, no saturation unless `kinematic.saturate` asks for the wheel-speed limit of the
// robot model; robot contacts are counted as footprint overlaps that begin (OverlapCounter).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/base/errors.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/physics/kinematic/kinematic_backend.hpp"

namespace swarmbox {

namespace {

// Dormand-Prince 5(4) tableau.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
// Error weights: b - b_hat (the 4th-order solution).
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
static_assert(c2 > 0 && c3 > 0 && c4 > 0 && c5 > 0);  // stages are only used through a_ij

/// Bearing jumps per control period that are located in time (see advance()).
constexpr int kLocatedJumpsPerPeriod = 2;

/// Internal steps allowed in one control period before the run is declared too stiff.
constexpr int kMaxInternalSteps = 200000;

}  // namespace

void unicycle_arc(double& x, double& y, double& theta, double u, double omega, double dt) {
  // The chord of the arc: length u dt sinc(omega dt / 2), along the mean heading.
  const double half_turn = 0.5 * omega * dt;
  const double a2 = half_turn * half_turn;
  // sin(a)/a; below |a| = 1e-3 its series (the next term, a^6/5040, is under 1e-21).
  const double sinc =
      a2 < 1e-6 ? 1.0 - a2 / 6.0 * (1.0 - a2 / 20.0) : std::sin(half_turn) / half_turn;
  const double chord = u * dt * sinc;
  const double mid = theta + half_turn;
  x += chord * std::cos(mid);
  y += chord * std::sin(mid);
  theta += omega * dt;
}

namespace {

/// Robot pairs whose footprints overlap, for the kinematic backend's contact count (it has no
/// contact solver, so contacts are geometric overlaps that begin): circles of the model's
/// radius whose centres are closer than two radii (with mixed robots, the pair's two radii).
/// The pairs are looked for among candidates (a Verlet list): the pairs closer than the contact
/// distance plus a skin when the list was made, which holds every overlapping pair until some
/// robot has moved half the skin; only then is the list made again (a grid search). A team of
/// up to SpatialGrid::kDirectUpTo robots takes every pair as a candidate, once. The pairs
/// found are those of a search at every call, in the same (sorted) order.
class OverlapCounter {
 public:
  OverlapCounter(int robots, double contact_distance)
      : contact_distance_(contact_distance),
        skin_(contact_distance),
        positions_(static_cast<std::size_t>(robots)),
        anchors_(static_cast<std::size_t>(robots)) {}
  /// Each robot's own radius: pairs closer than r_i + r_j.
  explicit OverlapCounter(std::vector<double> radii)
      : contact_distance_(2.0 * *std::max_element(radii.begin(), radii.end())),
        skin_(contact_distance_),
        radii_(std::move(radii)),
        positions_(radii_.size()),
        anchors_(radii_.size()) {}

  /// Counts the pairs that overlap at these states and did not at the last call.
  void update(std::span<const RobotState> states) {
    const int n = static_cast<int>(positions_.size());
    if (n < 2) return;
    for (int i = 0; i < n; ++i) positions_[i] = {states[i].x, states[i].y};
    if (!candidates_valid()) find_candidates();
    const double contact2 = contact_distance_ * contact_distance_;
    current_.clear();
    for (const std::uint64_t pair : candidates_) {
      const auto i = static_cast<std::size_t>(pair >> 32);
      const auto j = static_cast<std::size_t>(pair & 0xffffffffu);
      const Eigen::Vector2d d = positions_[j] - positions_[i];
      if (d.squaredNorm() <= contact2 && (radii_.empty() || d.norm() <= radii_[i] + radii_[j]))
        current_.push_back(pair);
    }
    // Both lists are sorted (the candidates are): the pairs new since the last call.
    std::size_t p = 0;
    for (const std::uint64_t pair : current_) {
      while (p < previous_.size() && previous_[p] < pair) ++p;
      if (p == previous_.size() || previous_[p] != pair) ++begin_events_;
    }
    previous_.swap(current_);
  }

  std::int64_t begin_events() const { return begin_events_; }

 private:
  /// Whether every robot is within 0.45 skin of where it was when the candidates were found (a
  /// pair overlapping now was then closer than the contact distance plus the skin).
  bool candidates_valid() const {
    if (!found_) return false;
    if (all_pairs_) return true;
    const double limit2 = 0.45 * skin_ * 0.45 * skin_;
    for (std::size_t i = 0; i < positions_.size(); ++i)
      if (!((positions_[i] - anchors_[i]).squaredNorm() <= limit2)) return false;
    return true;
  }

  void find_candidates() {
    candidates_.clear();
    const int n = static_cast<int>(positions_.size());
    if (n <= SpatialGrid::kDirectUpTo) {  // a small team: every pair, for good (no grid)
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          candidates_.push_back(static_cast<std::uint64_t>(i) << 32 |
                                static_cast<std::uint32_t>(j));
      all_pairs_ = found_ = true;
      return;
    }
    grid_.build(positions_);
    const double reach = contact_distance_ + skin_;
    for (int i = 0; i < static_cast<int>(positions_.size()); ++i)
      grid_.for_each_within(i, reach, [&](int j) {
        if (j > i)
          candidates_.push_back(static_cast<std::uint64_t>(i) << 32 |
                                static_cast<std::uint32_t>(j));
      });
    std::sort(candidates_.begin(), candidates_.end());
    anchors_ = positions_;
    found_ = true;
  }

  double contact_distance_;
  double skin_;                // m, of the candidate list
  std::vector<double> radii_;  // empty = every robot's radius is contact_distance_ / 2
  std::vector<Eigen::Vector2d> positions_;
  std::vector<Eigen::Vector2d> anchors_;  // positions when the candidates were found
  SpatialGrid grid_;
  bool found_ = false;
  bool all_pairs_ = false;  // the candidates are every pair (up to SpatialGrid::kDirectUpTo robots)
  std::vector<std::uint64_t> candidates_;  // sorted pairs (i < j), i << 32 | j
  std::vector<std::uint64_t> previous_, current_;
  std::int64_t begin_events_ = 0;
};

class KinematicBackend final : public Backend {
 public:
  explicit KinematicBackend(const Scenario& scenario)
      : n_(scenario.robot_count()),
        tolerance_(scenario.kinematic.tolerance),
        min_step_(scenario.kinematic.min_step),
        locate_jumps_(scenario.robot_count() <= scenario.kinematic.locate_jumps_up_to),
        integrator_(integrator_of(scenario)),
        saturate_(scenario.kinematic.saturate),
        turn_first_(scenario.model.saturation == WheelSaturation::turn_first),
        group_(scenario.model.saturation == WheelSaturation::group),
        mixed_(scenario.mixed()),
        half_wheel_base_(static_cast<std::size_t>(scenario.robot_count())),
        max_wheel_speed_(static_cast<std::size_t>(scenario.robot_count())),
        h_(scenario.dt),
        overlaps_(scenario.mixed()
                      ? OverlapCounter(radii_of(scenario))
                      : OverlapCounter(scenario.robot_count(), 2.0 * scenario.model.radius)) {
    for (int i = 0; i < n_; ++i) {  // each robot's own wheels (robots.groups)
      const RobotModel& model = scenario.robot_model(i);
      half_wheel_base_[static_cast<std::size_t>(i)] = 0.5 * model.wheel_base;
      max_wheel_speed_[static_cast<std::size_t>(i)] = model.max_wheel_speed;
    }
    const std::size_t size = 3 * static_cast<std::size_t>(n_);
    y_.resize(size);
    states_.resize(n_);
    if (integrator_ != KinematicIntegrator::hold) {  // the closed loop's stages and scratch
      for (auto* k : {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &stage_, &y_new_}) k->resize(size);
      for (auto* t : {&cos_, &sin_, &cos_new_, &sin_new_, &stage_cos_, &stage_sin_})
        t->resize(static_cast<std::size_t>(n_));
      scratch_states_.resize(n_);
      commands_.resize(n_);
    }
    for (int i = 0; i < n_; ++i) {
      const Pose& p = scenario.poses[i];
      y_[3 * i] = p.x;
      y_[3 * i + 1] = p.y;
      y_[3 * i + 2] = p.theta;
      states_[i] = {p.x, p.y, p.theta, 0.0, 0.0, 0.0};
    }
    if (integrator_ != KinematicIntegrator::hold) remember_headings(y_, cos_, sin_);
    overlaps_.update(states_);
  }

  std::span<const RobotState> states() const override { return states_; }

  bool evaluates_loop_within_period() const override {
    return integrator_ != KinematicIntegrator::hold;
  }

  BackendCounters counters() const override {
    BackendCounters counters;
    counters.robot_contacts = overlaps_.begin_events();
    return counters;
  }

  void advance(double dt, std::span<const UnicycleCommand> commands, ClosedLoop& loop) override {
    // Work the caller hands to a worker (the record stage's writing of the last sample) starts
    // now and runs beside the whole integration: it reads none of the backend's state.
    physics_begins();
    set_group_scale(commands);
    if (integrator_ == KinematicIntegrator::hold) return hold(dt, commands);
    // k1 at the period's start is the command the step loop already computed (at y_, whose
    // headings' cosines and sines cos_ / sin_ hold).
    for (int i = 0; i < n_; ++i) derivative(i, commands[i], cos_, sin_, k1_);
    if (integrator_ == KinematicIntegrator::adaptive)
      integrate_adaptively(dt, loop);
    else
      runge_kutta_4(dt, loop);
    // Publish the state; the achieved velocities are the closed-loop command at the new state.
    for (int i = 0; i < n_; ++i) {
      const double x = y_[3 * i], y = y_[3 * i + 1], theta = y_[3 * i + 2];
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(theta))
        throw RuntimeFailure("robot " + std::to_string(i) + " reached a non-finite state");
      const double u = cos_[i] * k1_[3 * i] + sin_[i] * k1_[3 * i + 1];
      states_[i] = {x, y, theta, u, k1_[3 * i + 2], 0.0};
    }
    overlaps_.update(states_);
  }

 private:
  static KinematicIntegrator integrator_of(const Scenario& scenario) {
    const KinematicIntegrator chosen = scenario.kinematic.integrator;
    if (chosen != KinematicIntegrator::automatic) return chosen;
    return scenario.robot_count() <= scenario.kinematic.adaptive_up_to
               ? KinematicIntegrator::adaptive
               : KinematicIntegrator::hold;
  }

  /// Sampled data: every robot's (limited) command held over the period and the unicycle moved
  /// exactly (unicycle_arc); the achieved velocities are the held command.
  void hold(double dt, std::span<const UnicycleCommand> commands) {
    for (int i = 0; i < n_; ++i) {
      const UnicycleCommand c = limited(i, commands[i]);
      double* pose = &y_[3 * static_cast<std::size_t>(i)];
      unicycle_arc(pose[0], pose[1], pose[2], c.u, c.omega, dt);
      if (!std::isfinite(pose[0]) || !std::isfinite(pose[1]) || !std::isfinite(pose[2]))
        throw RuntimeFailure("robot " + std::to_string(i) + " reached a non-finite state");
      states_[i] = {pose[0], pose[1], pose[2], c.u, c.omega, 0.0};
    }
    overlaps_.update(states_);
  }

  /// One classic Runge-Kutta 4 step over the period (k1_ known); leaves k1_ the loop's
  /// derivative at the new state, as the adaptive path does. A bearing jump inside the period
  /// is taken at its end (the next period's control stage rebranches).
  void runge_kutta_4(double dt, ClosedLoop& loop) {
    const std::size_t size = y_.size();
    for (std::size_t s = 0; s < size; ++s) stage_[s] = y_[s] + 0.5 * dt * k1_[s];
    evaluate(stage_, loop, k2_);
    for (std::size_t s = 0; s < size; ++s) stage_[s] = y_[s] + 0.5 * dt * k2_[s];
    evaluate(stage_, loop, k3_);
    for (std::size_t s = 0; s < size; ++s) stage_[s] = y_[s] + dt * k3_[s];
    evaluate(stage_, loop, k4_);
    for (std::size_t s = 0; s < size; ++s)
      y_[s] += dt / 6.0 * (k1_[s] + 2.0 * k2_[s] + 2.0 * k3_[s] + k4_[s]);
    evaluate(y_, loop, k1_, cos_, sin_);
  }

  /// Dormand-Prince 5(4) with step control over the period (k1_ known).
  void integrate_adaptively(double dt, ClosedLoop& loop) {
    double t = 0.0;
    int steps = 0;
    int jumps = 0;
    while (t < dt) {
      if (++steps > kMaxInternalSteps)
        throw RuntimeFailure("kinematic integrator needed more than " +
                             std::to_string(kMaxInternalSteps) +
                             " internal steps in one control period: the closed loop is too "
                             "stiff (try a smaller controller.c or set controller.gain_limit)");
      const bool last = t + h_ >= dt * (1.0 - 1e-12);
      const double h = last ? dt - t : h_;
      double error = try_step(h, loop);
      // A bearing jump inside this step: shrink the step until the jump is located to within
      // min_step, then take it between two steps (event location by bisection). A law that
      // chatters on its discontinuity would ask for this at every step, so only the first
      // kLocatedJumpsPerPeriod jumps of a period are located; later ones happen at step ends.
      // In a large swarm some bearing jumps in nearly every step, and locating each would hold
      // the whole swarm's step at min_step: there (more than locate_jumps_up_to robots) jumps
      // are taken at internal step ends, as a sampled controller would take them.
      const bool jump = error <= 1.0 && loop.jump_due(scratch_states_);  // y_new_ (try_step)
      if (jump && locate_jumps_ && h > min_step_ && jumps < kLocatedJumpsPerPeriod)
        error = 2.0;  // reject; the step halves towards the jump
      if (error <= 1.0 || h <= min_step_) {
        t = last ? dt : t + h;
        y_.swap(y_new_);
        cos_.swap(cos_new_);  // y_new_'s headings, from k7_
        sin_.swap(sin_new_);
        k1_.swap(k7_);  // first same as last ...
        if (jump) {     // ... unless a bearing jumped: then the law changes here
          ++jumps;
          loop.rebranch(publish(y_, scratch_states_));
          scratch_commands(cos_, sin_, loop);  // (y_ is published)
          derivatives(cos_, sin_, k1_);
        }
        // A last step cut short to end the period must not shrink the carried step size.
        const double proposal = std::min(next_step(h, error), dt);
        h_ = last ? std::max(std::min(h_, dt), proposal) : proposal;
      } else if (jump) {
        h_ = std::max(0.5 * h, min_step_);
      } else {
        h_ = std::max(next_step(h, error), min_step_);
      }
    }
  }

  static std::vector<double> radii_of(const Scenario& scenario) {
    std::vector<double> radii(static_cast<std::size_t>(scenario.robot_count()));
    for (int i = 0; i < scenario.robot_count(); ++i)
      radii[static_cast<std::size_t>(i)] = scenario.robot_model(i).radius;
    return radii;
  }

  UnicycleCommand limited(int i, UnicycleCommand c) const {
    if (!saturate_) return c;
    if (group_) return {group_scale_ * c.u, group_scale_ * c.omega};
    const double half_wheel_base = half_wheel_base_[static_cast<std::size_t>(i)];
    const double max_wheel_speed = max_wheel_speed_[static_cast<std::size_t>(i)];
    if (turn_first_) return turn_first_limited(c, max_wheel_speed, half_wheel_base);
    // Wheel speeds v = u -+ omega b/2, scaled together to keep the curvature.
    const double largest = std::abs(c.u) + std::abs(c.omega) * half_wheel_base;
    if (largest > max_wheel_speed) {
      const double scale = max_wheel_speed / largest;
      c.u *= scale;
      c.omega *= scale;
    }
    return c;
  }

  /// The team's factor: the smallest of each robot's own (with one model, group_scale of the
  /// team, the same number: max_wheel_speed / the largest wheel speed).
  void set_group_scale(std::span<const UnicycleCommand> commands) {
    if (!saturate_ || !group_) return;
    if (!mixed_) {
      group_scale_ = group_scale(commands, max_wheel_speed_[0], half_wheel_base_[0]);
      return;
    }
    group_scale_ = 1.0;
    for (std::size_t i = 0; i < commands.size(); ++i)
      group_scale_ = std::min(group_scale_, group_scale(commands.subspan(i, 1), max_wheel_speed_[i],
                                                        half_wheel_base_[i]));
  }

  /// Robot i's (x', y', theta') under command c, at a heading whose cosine and sine are
  /// cos_theta[i] and sin_theta[i].
  void derivative(int i, UnicycleCommand c, const std::vector<double>& cos_theta,
                  const std::vector<double>& sin_theta, std::vector<double>& out) const {
    c = limited(i, c);
    out[3 * i] = c.u * cos_theta[static_cast<std::size_t>(i)];
    out[3 * i + 1] = c.u * sin_theta[static_cast<std::size_t>(i)];
    out[3 * i + 2] = c.omega;
  }

  /// The cosine and sine of every heading of y: each state's are needed by its derivative, by
  /// the published velocity and by the next period's first stage, and are computed once.
  void remember_headings(const std::vector<double>& y, std::vector<double>& cos_theta,
                         std::vector<double>& sin_theta) const {
    for (int i = 0; i < n_; ++i) {
      const double theta = y[3 * i + 2];
      cos_theta[static_cast<std::size_t>(i)] = std::cos(theta);
      sin_theta[static_cast<std::size_t>(i)] = std::sin(theta);
    }
  }

  std::span<const RobotState> publish(const std::vector<double>& y,
                                      std::vector<RobotState>& out) const {
    for (int i = 0; i < n_; ++i) out[i] = {y[3 * i], y[3 * i + 1], y[3 * i + 2], 0.0, 0.0, 0.0};
    return out;
  }

  /// The closed loop's (group-limited) commands at y, into commands_; y's headings' cosines and
  /// sines are cos_theta / sin_theta (the loop need not compute them again).
  void commands_at(const std::vector<double>& y, const std::vector<double>& cos_theta,
                   const std::vector<double>& sin_theta, const ClosedLoop& loop) {
    publish(y, scratch_states_);
    scratch_commands(cos_theta, sin_theta, loop);
  }

  /// commands_at for the states already in scratch_states_.
  void scratch_commands(const std::vector<double>& cos_theta, const std::vector<double>& sin_theta,
                        const ClosedLoop& loop) {
    loop.commands_at_headings(scratch_states_, cos_theta, sin_theta, commands_);
    set_group_scale(commands_);
  }

  /// The derivative of every robot under commands_ into out.
  void derivatives(const std::vector<double>& cos_theta, const std::vector<double>& sin_theta,
                   std::vector<double>& out) const {
    for (int i = 0; i < n_; ++i) derivative(i, commands_[i], cos_theta, sin_theta, out);
  }

  /// The closed loop's derivative at y into out; y's headings' cosines and sines are left in
  /// cos_theta / sin_theta.
  void evaluate(const std::vector<double>& y, const ClosedLoop& loop, std::vector<double>& out,
                std::vector<double>& cos_theta, std::vector<double>& sin_theta) {
    remember_headings(y, cos_theta, sin_theta);
    commands_at(y, cos_theta, sin_theta, loop);
    derivatives(cos_theta, sin_theta, out);
  }

  /// The same for a stage state whose headings are not needed afterwards.
  void evaluate(const std::vector<double>& y, const ClosedLoop& loop, std::vector<double>& out) {
    evaluate(y, loop, out, stage_cos_, stage_sin_);
  }

  /// The closed loop's derivative at a stage state into out: robot i's (x, y, theta) is
  /// value(3 i), value(3 i + 1), value(3 i + 2), written straight into the states the loop reads
  /// (scratch_states_, whose velocities stay 0), without a copy into a vector and publish(); the
  /// headings' cosines and sines are left in stage_cos_ / stage_sin_.
  template <class Value>
  void evaluate_stage(const Value& value, const ClosedLoop& loop, std::vector<double>& out) {
    RobotState* states = scratch_states_.data();
    for (int i = 0; i < n_; ++i) {
      const std::size_t s = 3 * static_cast<std::size_t>(i);
      states[i].x = value(s);
      states[i].y = value(s + 1);
      states[i].theta = value(s + 2);
    }
    for (int i = 0; i < n_; ++i) {
      const double theta = states[i].theta;
      stage_cos_[static_cast<std::size_t>(i)] = std::cos(theta);
      stage_sin_[static_cast<std::size_t>(i)] = std::sin(theta);
    }
    scratch_commands(stage_cos_, stage_sin_, loop);
    derivatives(stage_cos_, stage_sin_, out);
  }

  /// One Dormand-Prince step of size h from y_ (k1_ known); fills y_new_ and k7_ and returns
  /// the scaled error norm (<= 1 accepts). Leaves y_new_ published in scratch_states_.
  double try_step(double h, ClosedLoop& loop) {
    const std::size_t size = y_.size();
    evaluate_stage([&](std::size_t s) { return y_[s] + h * a21 * k1_[s]; }, loop, k2_);
    evaluate_stage([&](std::size_t s) { return y_[s] + h * (a31 * k1_[s] + a32 * k2_[s]); }, loop,
                   k3_);
    evaluate_stage(
        [&](std::size_t s) { return y_[s] + h * (a41 * k1_[s] + a42 * k2_[s] + a43 * k3_[s]); },
        loop, k4_);
    evaluate_stage(
        [&](std::size_t s) {
          return y_[s] + h * (a51 * k1_[s] + a52 * k2_[s] + a53 * k3_[s] + a54 * k4_[s]);
        },
        loop, k5_);
    evaluate_stage(
        [&](std::size_t s) {
          return y_[s] +
                 h * (a61 * k1_[s] + a62 * k2_[s] + a63 * k3_[s] + a64 * k4_[s] + a65 * k5_[s]);
        },
        loop, k6_);
    for (std::size_t s = 0; s < size; ++s)
      y_new_[s] = y_[s] + h * (b1 * k1_[s] + b3 * k3_[s] + b4 * k4_[s] + b5 * k5_[s] + b6 * k6_[s]);
    evaluate_stage([&](std::size_t s) { return y_new_[s]; }, loop, k7_);
    cos_new_.swap(stage_cos_);  // y_new_'s headings
    sin_new_.swap(stage_sin_);
    // Each component's scaled error (into stage_, unused by this integrator), then the largest.
    const double tolerance = tolerance_;
    double* ratio = stage_.data();
    const double *y = y_.data(), *y_new = y_new_.data(), *k1 = k1_.data(), *k3 = k3_.data(),
                 *k4 = k4_.data(), *k5 = k5_.data(), *k6 = k6_.data(), *k7 = k7_.data();
    for (std::size_t s = 0; s < size; ++s) {
      const double e =
          h * (e1 * k1[s] + e3 * k3[s] + e4 * k4[s] + e5 * k5[s] + e6 * k6[s] + e7 * k7[s]);
      const double scale = tolerance * (1.0 + std::max(std::abs(y[s]), std::abs(y_new[s])));
      ratio[s] = std::abs(e) / scale;
    }
    double error = 0.0;
    for (std::size_t s = 0; s < size; ++s) error = std::max(error, ratio[s]);
    if (!std::isfinite(error)) return 1e10;  // reject and shrink
    return error;
  }

  static double next_step(double h, double error) {
    const double factor = error == 0.0 ? 5.0 : 0.9 * std::pow(error, -0.2);
    return h * std::clamp(factor, 0.2, 5.0);
  }

  int n_;
  double tolerance_;
  double min_step_;
  bool locate_jumps_;
  KinematicIntegrator integrator_;  // adaptive, rk4 or hold (automatic resolved)
  bool saturate_;
  bool turn_first_;  // model.saturation (with saturate_)
  bool group_;
  double group_scale_ = 1.0;             // of the commands being differentiated (group_)
  bool mixed_;                           // robots.groups: per-robot wheels differ
  std::vector<double> half_wheel_base_;  // per robot, m
  std::vector<double> max_wheel_speed_;  // per robot, m/s
  double h_;                             // internal step carried from period to period, s
  std::vector<double> y_, y_new_, stage_, k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  // cos / sin of the headings of y_, of y_new_ (from k7_), and of the last stage state.
  std::vector<double> cos_, sin_, cos_new_, sin_new_, stage_cos_, stage_sin_;
  std::vector<RobotState> states_, scratch_states_;
  std::vector<UnicycleCommand> commands_;
  OverlapCounter overlaps_;
};

}  // namespace

std::unique_ptr<Backend> make_kinematic_backend(const Scenario& scenario) {
  return std::make_unique<KinematicBackend>(scenario);
}

}  // namespace swarmbox
