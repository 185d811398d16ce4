// The step loop. One step is five stages, and every robot sees the same pre-step world, so the
// result never depends on robot order:
//   sense   - the communication graph (recomputed if time-varying), nearest robots, ray scans;
//   control - per robot: the switching supervisor picks the formation law or avoidance (14);
//   act     - the commands go to the backend (wheel speeds on box2d);
//   physics - the backend advances one control period dt;
//   record  - every record stride: a trajectory sample and the formation error.
// The Scenario is never changed; all mutable state of the run lives in Simulation.
#include "sim/run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "controllers/laws.hpp"
#include "controllers/supervisor.hpp"
#include "sim/base/errors.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/physics/backend.hpp"
#include "sim/run/formation_metrics.hpp"
#include "sim/sensing/graph.hpp"
#include "sim/sensing/ray_sensor.hpp"

namespace swarmbox {

namespace {

LawParameters law_parameters(const ControllerSpec& c) {
  LawParameters p;
  p.bearing = c.bearing;
  p.theta_d_sign = c.theta_d_sign;
  p.u_d = c.u_d;
  p.theta_d = c.theta_d;
  p.gain_limit = c.gain_limit;
  return p;
}

/// The control stage as a function of poses: what the laws command for given robot states, with
/// this step's neighbour sets and modes. Robots in avoidance hold their command (14) for the
/// period. Evaluated once per step (box2d) or at every integrator stage (kinematic).
class ControlStage final : public ClosedLoop {
 public:
  ControlStage(const Scenario& scenario, const CommunicationGraph& graph)
      : scenario_(scenario), graph_(graph), params_(law_parameters(scenario.controller)) {}

  /// Sense-stage inputs, fixed for the period: modes, held commands, nearest robots, and the
  /// branch of every bearing phi_ij at the period's start (see bearing_on_branch).
  void set_period_inputs(std::span<const RobotState> states, std::span<const char> avoiding,
                         std::span<const Command> held, std::span<const int> nearest) {
    avoiding_ = avoiding;
    held_ = held;
    nearest_ = nearest;
    rebranch(states);
    std::size_t widest = 1;
    for (int i = 0; i < graph_.robot_count(); ++i)
      widest = std::max(widest, graph_.neighbours(i).size());
    if (inertial_.size() < widest) {  // grows only when a disk graph gets denser
      inertial_.resize(widest);
      local_.resize(widest);
    }
  }

  bool jump_due(std::span<const RobotState> states) const override {
    if (scenario_.controller.law == Law::invariant) return false;
    for (int i = 0; i < graph_.robot_count(); ++i) {
      const auto heard = graph_.neighbours(i);
      const double* held = branch_.data() + graph_.row_start(i);
      const Eigen::Vector2d r_i(states[i].x, states[i].y);
      for (std::size_t e = 0; e < heard.size(); ++e) {
        const double raw = bearing_eq4(r_i, {states[heard[e]].x, states[heard[e]].y},
                                       scenario_.controller.bearing);
        if (bearing_on_branch(raw, held[e], scenario_.controller.bearing) != raw) return true;
      }
    }
    return false;
  }

  void rebranch(std::span<const RobotState> states) override {
    if (scenario_.controller.law == Law::invariant) return;
    if (scenario_.physics == Physics::box2d) {
      // The law is evaluated once per period, at these very poses: no branch to hold.
      branch_.assign(graph_.edge_count(), std::numeric_limits<double>::quiet_NaN());
      return;
    }
    branch_.resize(graph_.edge_count());
    for (int i = 0; i < graph_.robot_count(); ++i) {
      const auto heard = graph_.neighbours(i);
      double* branch = branch_.data() + graph_.row_start(i);
      const Eigen::Vector2d r_i(states[i].x, states[i].y);
      for (std::size_t e = 0; e < heard.size(); ++e)
        branch[e] = bearing_eq4(r_i, {states[heard[e]].x, states[heard[e]].y},
                                scenario_.controller.bearing);
    }
  }

  void commands(std::span<const RobotState> states, std::span<Command> out) const override {
    for (int i = 0; i < static_cast<int>(states.size()); ++i)
      out[i] = avoiding_[i] ? held_[i] : law_command(i, states);
  }

  Command law_command(int i, std::span<const RobotState> states) const {
    const RobotState& me = states[i];
    const Law law = scenario_.controller.law;
    UnicycleCommand command;
    if (law == Law::invariant) {
      // Eq. (13) sees only the neighbour's position in the robot's own frame.
      const double cos_t = std::cos(me.theta), sin_t = std::sin(me.theta);
      auto local = [&](int j, double c) {
        const double dx = states[j].x - me.x, dy = states[j].y - me.y;
        return LocalNeighbourObservation{{cos_t * dx + sin_t * dy, -sin_t * dx + cos_t * dy}, c};
      };
      std::size_t count = 0;
      if (scenario_.controller.sensing == Sensing::nearest) {
        if (nearest_[i] >= 0) local_[count++] = local(nearest_[i], scenario_.controller.c);
      } else {
        const auto heard = graph_.neighbours(i);
        const auto c = graph_.edge_c(i);
        for (std::size_t e = 0; e < heard.size(); ++e) local_[count++] = local(heard[e], c[e]);
      }
      command = invariant_eq13({local_.data(), count}, params_);
    } else {
      const auto heard = graph_.neighbours(i);
      const auto c = graph_.edge_c(i);
      const double* branch = branch_.data() + graph_.row_start(i);
      for (std::size_t e = 0; e < heard.size(); ++e)
        inertial_[e] = {{states[heard[e]].x, states[heard[e]].y}, c[e], branch[e]};
      const RobotObservation observation{{me.x, me.y}, me.theta, {inertial_.data(), heard.size()}};
      switch (law) {
        case Law::rendezvous:
          command = rendezvous_eq6(observation, params_);
          break;
        case Law::formation:
          command = formation_eq9(observation, params_);
          break;
        case Law::formation_travel:
          command = formation_travel_eq11(observation, params_);
          break;
        case Law::invariant:
          break;
      }
    }
    return {command.u, command.omega};
  }

 private:
  const Scenario& scenario_;
  const CommunicationGraph& graph_;
  LawParameters params_;
  std::span<const char> avoiding_;
  std::span<const Command> held_;
  std::span<const int> nearest_;
  // Scratch observations (single-threaded control stage), sized to the widest row.
  mutable std::vector<NeighbourObservation> inertial_;
  mutable std::vector<LocalNeighbourObservation> local_;
  std::vector<double> branch_;  // per edge, rad
};

/// Robot pairs whose footprints overlap, for the kinematic backend's contact count (it has no
/// contact solver, so contacts are geometric overlaps that begin).
class OverlapCounter {
 public:
  void update(const SpatialGrid& grid, std::span<const Eigen::Vector2d> positions,
              double contact_distance, std::int64_t& begin_events) {
    current_.clear();
    for (int i = 0; i < static_cast<int>(positions.size()); ++i)
      grid.for_each_within(i, contact_distance, [&](int j) {
        if (j > i)
          current_.push_back(static_cast<std::uint64_t>(i) << 32 | static_cast<std::uint32_t>(j));
      });
    std::sort(current_.begin(), current_.end());
    for (std::uint64_t pair : current_)
      if (!std::binary_search(previous_.begin(), previous_.end(), pair)) ++begin_events;
    previous_.swap(current_);
  }

 private:
  std::vector<std::uint64_t> previous_, current_;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario)
      : scenario_(scenario),
        n_(scenario.robot_count()),
        backend_(make_backend(scenario)),
        graph_(scenario),
        control_(scenario, graph_),
        supervisor_params_{scenario.avoidance.r_detection,
                           scenario.avoidance.r_exit.value_or(scenario.avoidance.r_detection),
                           scenario.avoidance.min_dwell},
        tolerance_(default_tolerance(scenario)),
        sensor_stride_(
            std::max<std::int64_t>(1, std::llround(scenario.sensor.period / scenario.dt))),
        positions_(n_),
        headings_(n_),
        nearest_(n_, -1),
        readings_(n_),
        supervisors_(n_),
        avoiding_(n_, 0),
        commands_(n_) {
    if (scenario.avoidance.enabled) {
      sensor_ = std::make_unique<RaySensor>(scenario);
      sensor_->set_thread_count(scenario.sensor.threads);
    }
    const std::int64_t samples = scenario.step_count() / scenario.record_stride() + 1;
    recording_.robot_count = n_;
    recording_.time.reserve(samples);
    recording_.formation_error.reserve(samples);
    recording_.samples.reserve(static_cast<std::size_t>(samples) * n_);
    read_positions();
    find_nearest(/*graph_current=*/false);
    record(0.0);
  }

  void step() {
    const double dt = scenario_.dt;
    const std::span<const RobotState> states = backend_->states();

    // 1. sense: neighbours over the graph, the nearest robot, the obstacle scan.
    graph_.update(positions_);
    find_nearest(/*graph_current=*/true);
    track_separation();  // of the state every robot senses
    // A sensor slower than the control rate (sensor.period) keeps its last scan in between.
    if (sensor_ && step_ % sensor_stride_ == 0) sensor_->scan(states, step_, readings_);

    // 2. control: the supervisor of Section V chooses the law, then each robot's command.
    if (sensor_) {
      for (int i = 0; i < n_; ++i) {
        const ObstacleReading& reading = readings_[i];
        double alpha_o = alpha_o_of(reading.d_o, states[i].theta);
        if (scenario_.avoidance.alpha == AlphaConvention::obstacle_to_heading) alpha_o = -alpha_o;
        if (update_supervisor(supervisors_[i], reading.detected, reading.distance, states[i].u,
                              alpha_o, supervisor_params_, dt))
          ++avoidance_switches_;
        avoiding_[i] = supervisors_[i].avoiding;
        if (avoiding_[i]) {
          const UnicycleCommand avoid = avoidance_eq14(alpha_o, scenario_.avoidance.k_u);
          commands_[i] = {avoid.u, avoid.omega};
          time_in_avoidance_ += dt;
        }
      }
    }
    control_.set_period_inputs(states, avoiding_, commands_, nearest_);
    for (int i = 0; i < n_; ++i)
      if (!avoiding_[i]) commands_[i] = control_.law_command(i, states);

    // 3. act and 4. physics: the backend holds the commands for dt (the kinematic backend
    // integrates the closed loop through `control_`).
    backend_->advance(dt, commands_, control_);
    ++step_;

    // 5. record.
    read_positions();
    if (step_ % scenario_.record_stride() == 0 || step_ == scenario_.step_count())
      record(static_cast<double>(step_) * dt);
  }

  RunResult finish(double wall_seconds) {
    find_nearest(/*graph_current=*/false);
    track_separation();  // the final state, which no sense stage saw
    RunResult result;
    result.steps = step_;
    result.wall_seconds = wall_seconds;
    Metrics& m = result.metrics;
    m.formation_error = recording_.formation_error.back();
    m.heading_error = heading_error(scenario_, headings_);
    m.tolerance = tolerance_;
    m.convergence_time = convergence_time(recording_.time, recording_.formation_error, tolerance_);
    m.converged = m.convergence_time.has_value();
    if (std::isfinite(min_separation_)) m.min_separation = min_separation_;
    const BackendCounters counters = backend_->counters();
    m.robot_contacts = counters.robot_contacts + overlap_contacts_;
    m.obstacle_contacts = counters.obstacle_contacts;
    m.skid_events = counters.skid_events;
    m.max_slip = counters.max_slip;
    m.avoidance_switches = avoidance_switches_;
    m.time_in_avoidance = time_in_avoidance_;
    m.centroid_speed = centroid_speed();
    result.recording = std::move(recording_);
    return result;
  }

 private:
  void read_positions() {
    const std::span<const RobotState> states = backend_->states();
    for (int i = 0; i < n_; ++i) {
      const RobotState& s = states[i];
      if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.theta) ||
          !std::isfinite(s.u) || !std::isfinite(s.omega))
        throw RuntimeFailure("robot " + std::to_string(i) + " reached a non-finite state at t = " +
                             std::to_string(static_cast<double>(step_) * scenario_.dt) + " s");
      positions_[i] = {s.x, s.y};
      headings_[i] = s.theta;
    }
  }

  /// nearest_[i] = robot i's nearest robot at positions_ (-1 for a lone robot), for the
  /// invariant law's nearest sensing, formation_error and min_separation. A k-nearest graph just
  /// built from these positions already knows it (its first neighbour); else one grid search.
  void find_nearest(bool graph_current) {
    grid_current_ = false;
    if (graph_current && scenario_.graph.kind == GraphKind::k_nearest && n_ > 1) {
      for (int i = 0; i < n_; ++i) nearest_[i] = graph_.neighbours(i)[0];
      return;
    }
    grid_.build(positions_);
    grid_current_ = true;
    grid_.nearest_of_each(nearest_);
  }

  /// min_separation from nearest_, and for the kinematic backend the overlap contacts.
  void track_separation() {
    for (int i = 0; i < n_; ++i)
      if (nearest_[i] >= 0)
        min_separation_ =
            std::min(min_separation_, (positions_[i] - positions_[nearest_[i]]).norm());
    if (scenario_.physics != Physics::kinematic || n_ < 2) return;
    if (!grid_current_) grid_.build(positions_);
    grid_current_ = true;
    overlaps_.update(grid_, positions_, 2.0 * scenario_.model.radius, overlap_contacts_);
  }

  void record(double t) {
    const std::span<const RobotState> states = backend_->states();
    recording_.time.push_back(t);
    for (int i = 0; i < n_; ++i) {
      const RobotState& s = states[i];
      RobotSample sample;
      sample.x = s.x;
      sample.y = s.y;
      sample.theta = s.theta;
      sample.u = s.u;
      sample.omega = s.omega;
      sample.mode = avoiding_[i] ? Mode::avoid : Mode::formation;
      sample.u_cmd = step_ == 0 ? 0.0 : commands_[i].u;
      sample.omega_cmd = step_ == 0 ? 0.0 : commands_[i].omega;
      sample.slip = s.slip;
      recording_.samples.push_back(sample);
    }
    recording_.formation_error.push_back(formation_error(scenario_, graph_, positions_, nearest_));
  }

  double centroid_speed() const {
    const auto& times = recording_.time;
    if (times.size() < 2 || n_ == 0) return 0.0;
    const double end = times.back();
    const double start_time = end - 0.1 * scenario_.duration;
    std::size_t start = 0;
    while (start + 1 < times.size() && times[start] < start_time - 1e-9) ++start;
    if (start + 1 >= times.size()) start = times.size() - 2;
    auto centroid = [&](std::size_t k) {
      Eigen::Vector2d c(0.0, 0.0);
      for (int i = 0; i < n_; ++i)
        c += Eigen::Vector2d(recording_.at(static_cast<int>(k), i).x,
                             recording_.at(static_cast<int>(k), i).y);
      return Eigen::Vector2d(c / n_);
    };
    return (centroid(times.size() - 1) - centroid(start)).norm() / (end - times[start]);
  }

  const Scenario& scenario_;
  const int n_;
  std::unique_ptr<Backend> backend_;
  CommunicationGraph graph_;
  ControlStage control_;
  std::unique_ptr<RaySensor> sensor_;
  const SupervisorParameters supervisor_params_;
  const double tolerance_;
  const std::int64_t sensor_stride_;  // control steps between two scans

  // The run's mutable state.
  std::int64_t step_ = 0;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<double> headings_;
  std::vector<int> nearest_;
  std::vector<ObstacleReading> readings_;
  std::vector<SupervisorState> supervisors_;
  std::vector<char> avoiding_;
  std::vector<Command> commands_;
  SpatialGrid grid_;
  bool grid_current_ = false;  // grid_ was built from positions_ as they are now
  OverlapCounter overlaps_;
  double min_separation_ = std::numeric_limits<double>::infinity();
  std::int64_t overlap_contacts_ = 0;
  std::int64_t avoidance_switches_ = 0;
  double time_in_avoidance_ = 0.0;
  Recording recording_;
};

}  // namespace

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (scenario.robot_count() == 0) throw InputError("robots: the scenario has no robots");
  Simulation simulation(scenario);
  const std::int64_t steps = scenario.step_count();
  const std::int64_t report_every = std::max<std::int64_t>(1, steps / 200);
  for (std::int64_t k = 0; k < steps; ++k) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed))
      throw RuntimeFailure("cancelled");
    simulation.step();
    if (options.progress && (k + 1) % report_every == 0)
      options.progress(static_cast<double>(k + 1) / static_cast<double>(steps));
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return simulation.finish(wall);
}

}  // namespace swarmbox
