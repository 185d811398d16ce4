// The step loop. One step is five stages, and every robot sees the same pre-step world, so the
// result never depends on robot order:
//   sense   - the communication graph (recomputed if time-varying), nearest robots, ray scans;
//   control - per robot: the switching supervisor picks the law or avoidance (14), and the law's
//             evaluator gives the command (control_stage.hpp);
//   act     - the commands go to the backend (wheel speeds on box2d);
//   physics - the backend advances one control period dt;
//   record  - every record stride: a trajectory sample and the formation error. With a streamed
//             recording and more than one thread, the sample's writing to the file (formatting
//             and I/O) runs on a worker beside the next step's physics (box2d: started when its
//             act pass is done, as Box2D's single-threaded step begins) and on if need be,
//             from the stage's own copy of the sample, joined before the next sample is taken:
//             the file's bytes, and everything else, are those of writing it at once.
//             (kinematic: started at the beginning of its advance, beside the integration.)
// The Scenario is never changed; all mutable state of the run lives in Simulation. Nothing here
// depends on which law or which backend runs: the law table and the Backend interface say.
#include "sim/run/simulation.hpp"

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "sim/base/errors.hpp"
#include "sim/base/worker_pool.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/physics/backend.hpp"
#include "sim/run/control_stage.hpp"
#include "sim/run/formation_metrics.hpp"
#include "sim/sensing/graph.hpp"
#include "sim/sensing/ray_sensor.hpp"

namespace swarmbox {

namespace {

/// Fewer robots than this: a due sample is written after the advance, not on the worker beside
/// it. A small sample writes in microseconds, less than handing it to the worker and joining it:
/// paper/fig3 (4 robots, kinematic) ran 7 % slower with the hand-off (perf stat -r 30: 81.3 ms
/// against 76.2 ms), 100 robots broke even, 1,000 ran 3 % faster. The bytes are the same either
/// way.
constexpr int kOverlapRecordMinRobots = 100;

/// The scenario the backend starts from: every pose's heading at the representative the law
/// integrates from (Controller::start_heading: within pi of theta_d in the invariant form of
/// (6), (9), (11); as given otherwise). Positions and everything else as in `scenario`.
Scenario starting_scenario(const Scenario& scenario) {
  Scenario start = scenario;
  const std::unique_ptr<Controller> controller =
      scenario.controller.law().make(scenario.controller.parameters);
  for (Pose& pose : start.poses) pose.theta = controller->start_heading(pose.theta);
  return start;
}

/// A closed loop that holds given commands for the whole period: a controller outside swarmbox
/// (Simulation::step(commands)) is evaluated once per period, whatever the backend.
class HeldCommands final : public ClosedLoop {
 public:
  explicit HeldCommands(std::span<const UnicycleCommand> held) : held_(held) {}
  void commands(std::span<const RobotState> /*states*/,
                std::span<UnicycleCommand> out) const override {
    std::copy(held_.begin(), held_.end(), out.begin());
  }

 private:
  std::span<const UnicycleCommand> held_;
};

}  // namespace

class Simulation::Loop {
 public:
  /// `sink` (may be null) receives every trajectory sample as it is taken; `keep_recording`
  /// keeps them in memory too (recording()); `profile` times each stage (RunResult::profile).
  explicit Loop(const Scenario& scenario, RecordingSink* sink = nullptr, bool keep_recording = true,
                bool profile = false, bool overlap_record = true)
      : scenario_(scenario),
        n_(scenario.robot_count()),
        pool_(scenario.threads),
        start_(starting_scenario(scenario)),
        backend_(make_backend(start_)),
        graph_(scenario),
        control_(scenario, graph_, backend_->evaluates_loop_within_period()),
        criteria_(convergence_criteria(scenario)),
        sensor_stride_(
            std::max<std::int64_t>(1, std::llround(scenario.sensor.period / scenario.dt))),
        positions_(n_),
        headings_(n_),
        nearest_(n_, -1),
        readings_(n_),
        commands_(n_),
        sink_(sink),
        keep_samples_(keep_recording),
        overlap_record_(overlap_record && sink != nullptr && scenario.threads > 1 &&
                        n_ >= kOverlapRecordMinRobots) {
    if (scenario.mixed()) {  // min_clearance: each pair's surface gap, by their own radii
      radii_.resize(static_cast<std::size_t>(n_));
      for (int i = 0; i < n_; ++i)
        radii_[static_cast<std::size_t>(i)] = scenario.robot_model(i).radius;
      radius_spread_ = *std::max_element(radii_.begin(), radii_.end()) -
                       *std::min_element(radii_.begin(), radii_.end());
    }
    if (scenario.avoidance.enabled) {
      sensor_ = std::make_unique<RaySensor>(scenario);
      sensor_->use_pool(&pool_);
      ranges_.assign(static_cast<std::size_t>(n_) * control_.ray_angles().size(),
                     std::numeric_limits<double>::infinity());
      robot_hits_.assign(ranges_.size(), 0);
      control_.use_robot_hits(robot_hits_);
      robot_ids_.assign(ranges_.size(), -1);
      control_.use_robot_ids(robot_ids_);
    }
    const std::int64_t samples = scenario.step_count() / scenario.record_stride() + 1;
    recorded_ = scenario.record.robots;
    if (recorded_.empty())
      for (int i = 0; i < n_; ++i) recorded_.push_back(i);
    recording_.robot_count = static_cast<int>(recorded_.size());
    if (!scenario.record.robots.empty()) recording_.robot_ids = scenario.record.robots;
    // trajectory.h5 has room for the time-varying graph: its edges at every sample.
    record_edges_ = scenario.record.format == RecordFormat::hdf5 && graph_.time_varying();
    rows_.resize(recorded_.size());
    recording_.time.reserve(samples);
    recording_.formation_error.reserve(samples);
    heading_errors_.reserve(samples);
    centroids_.reserve(samples);
    if (keep_samples_) {
      recording_.samples.reserve(static_cast<std::size_t>(samples) * recorded_.size());
      if (record_edges_) recording_.edge_offsets.reserve(samples + 1);
    }
    if (record_edges_) recording_.edge_offsets.push_back(0);
    graph_.use_pool(&pool_);
    control_.use_pool(&pool_);
    backend_->use_pool(&pool_);
    if (profile) {
      profile_.emplace();
      backend_->set_profiling(true);
    }
    read_positions();
    find_nearest(/*graph_current=*/false);
    record(0.0);
  }

  Loop(const Loop&) = delete;
  Loop& operator=(const Loop&) = delete;
  ~Loop() {
    // A run that failed may leave the last sample's writing running: it reads this Loop.
    try {
      pool_.join_beside();
    } catch (...) {  // (the run's own failure is the one reported)
    }
  }

  /// One step; `external` (when not empty) replaces the law for it (ControlStage::run).
  void step(std::span<const UnicycleCommand> external = {}) {
    if (profile_) return profiled_step(external);
    // 1. sense: neighbours over the graph, the nearest robot, the obstacle scan.
    if (!sensed_) sense();
    sensed_ = false;

    // 2. control: the supervisor of Section V chooses law or avoidance, then each command.
    control_.run(backend_->states(), readings(), ranges(), nearest_, now(), commands_, external);
    arm_writing();  // the last sample's writing, beside the physics
    act_and_physics(external);
    write_if_not_started();
    // 5. record: the new state; a trajectory sample every record stride and at the end.
    record_stage();
  }

  /// step() with every stage timed into profile_ (the same calls in the same order).
  void profiled_step(std::span<const UnicycleCommand> external) {
    using Clock = std::chrono::steady_clock;
    struct Mark {
      Clock::time_point wall;
      double cpu;  // the process's
      double job;  // of it, the sample writing's beside the stages (writing_cpu())
    };
    const auto mark = [this] {
      const double job = writing_cpu();  // (first: the process clock then holds at least it)
      return Mark{Clock::now(), cpu_seconds(CLOCK_PROCESS_CPUTIME_ID), job};
    };
    // A stage's CPU seconds: the process's during it, less the writing's on its worker.
    const auto add = [](double& wall, double& cpu, const Mark& a, const Mark& b) {
      wall += std::chrono::duration<double>(b.wall - a.wall).count();
      cpu += (b.cpu - a.cpu) - (b.job - a.job);
    };
    const Mark start = mark();
    if (!sensed_) sense();
    sensed_ = false;
    const Mark sensed = mark();
    control_.run(backend_->states(), readings(), ranges(), nearest_, now(), commands_, external);
    const Mark controlled = mark();
    const double act_before = backend_->act_seconds();
    const double act_cpu_before = backend_->act_cpu_seconds();
    arm_writing();
    act_and_physics(external);
    const Mark advanced = mark();
    write_if_not_started();  // (a due sample not started beside, written now: record's)
    record_stage();          // (a wait for the writing beside, if any: record's)
    const Mark recorded = mark();
    StageProfile& p = *profile_;
    add(p.wall.sense, p.cpu.sense, start, sensed);
    add(p.wall.control, p.cpu.control, sensed, controlled);
    const double act = backend_->act_seconds() - act_before;
    const double act_cpu = backend_->act_cpu_seconds() - act_cpu_before;
    add(p.wall.physics, p.cpu.physics, controlled, advanced);
    p.wall.act += act;
    p.cpu.act += act_cpu;
    p.wall.physics -= act;
    p.cpu.physics -= act_cpu;
    add(p.wall.record, p.cpu.record, advanced, recorded);
    p.cpu.record_overlapped = recorded.job;
  }

  /// Stages 3 and 4.
  void act_and_physics(std::span<const UnicycleCommand> external) {
    // 3. act and 4. physics: the backend holds the commands for dt (one that integrates inside
    // the period evaluates the closed loop through control_; external commands are held). With
    // noise.wheel_std the backend is given the commands as the noisy wheels carry them out.
    if (external.empty()) {
      backend_->advance(scenario_.dt, control_.actuated(commands_), control_);
    } else {
      const auto actuated = control_.actuated(commands_);
      HeldCommands held(actuated);
      backend_->advance(scenario_.dt, actuated, held);
    }
    ++step_;
  }

  /// Robot i's observation for the coming step (its sense stage, run now if not yet run).
  Observation observe(int i, std::span<NeighbourView> neighbours) {
    if (!sensed_) sense();
    sensed_ = true;
    return control_.observe(backend_->states(), ranges(), nearest_, now(), i, neighbours);
  }

  std::span<const RobotState> states() const { return backend_->states(); }
  std::int64_t steps_done() const { return step_; }
  const ControlStage& control() const { return control_; }
  const Recording& recording() const { return recording_; }

  RunResult finish(double wall_seconds) {
    join_writing();
    if (profile_) profile_->cpu.record_overlapped = job_cpu_done_;
    if (writing_due_) {  // the last sample (no step after it)
      write_sample();
      writing_due_ = false;
    }
    RunResult result;
    result.steps = step_;
    result.wall_seconds = wall_seconds;
    result.metrics = metrics();
    if (sink_) {
      sink_->finish(recording_.formation_error);
      result.recording_file = sink_->path();
    }
    result.recording = std::move(recording_);
    result.profile = profile_;
    return result;
  }

  /// The metrics of the run so far (formation_error at the latest trajectory sample).
  Metrics metrics() {
    if (!sensed_) {  // (a sense stage already done for the coming step has seen this state)
      find_nearest(/*graph_current=*/false);
      track_separation();  // the final state, which no sense stage saw
    }
    Metrics m;
    m.formation_error = recording_.formation_error.back();
    m.heading_error = heading_error(scenario_, headings_);
    m.tolerance = criteria_.tolerance;
    m.heading_tolerance = criteria_.heading_tolerance;
    m.speed_tolerance = criteria_.speed_tolerance;
    m.convergence_time = convergence_time();
    m.converged = m.convergence_time.has_value();
    if (std::isfinite(min_separation_)) m.min_separation = min_separation_;
    if (std::isfinite(min_clearance_)) m.min_clearance = min_clearance_;
    const BackendCounters counters = backend_->counters();
    m.robot_contacts = counters.robot_contacts;
    m.obstacle_contacts = counters.obstacle_contacts;
    m.skid_events = counters.skid_events;
    m.max_slip = counters.max_slip;
    m.avoidance_switches = control_.avoidance_switches();
    m.time_in_avoidance = control_.time_in_avoidance();
    m.centroid_speed = centroid_speed();
    return m;
  }

 private:
  /// Stage 1: the graph, the nearest robots (and min_separation) and, when due, the scan.
  void sense() {
    // (A graph the record stage already built from these positions is current.)
    if (!graph_current_) graph_.update(positions_);
    graph_current_ = false;
    find_nearest(/*graph_current=*/true);
    track_separation();  // of the state every robot senses
    // A sensor slower than the control rate (sensor.period) keeps its last scan in between.
    if (sensor_ && step_ % sensor_stride_ == 0)
      sensor_->scan(backend_->states(), step_, readings_, ranges_, robot_hits_, robot_ids_);
  }

  /// Stage 5: the new state read (and checked), recorded every stride and at the end.
  void record_stage() {
    read_positions();
    if (step_ % scenario_.record_stride() == 0 || step_ == scenario_.step_count()) record(now());
  }

  /// The latest obstacle readings; empty without a sensor (then no robot avoids).
  std::span<const ObstacleReading> readings() const {
    if (!sensor_) return {};
    return readings_;
  }
  std::span<const double> ranges() const { return ranges_; }

  /// Simulated time at the current step, s.
  double now() const { return static_cast<double>(step_) * scenario_.dt; }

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
    if (graph_current && scenario_.graph.kind == GraphKind::k_nearest && n_ > 1) {
      for (int i = 0; i < n_; ++i) nearest_[i] = graph_.neighbours(i)[0];
      return;
    }
    grid_.nearest_of_each(positions_, nearest_);
  }

  /// min_separation from nearest_; with mixed robots also min_clearance, the smallest
  /// d_ij - r_i - r_j: a pair with a smaller gap than i's nearest centre is closer than
  /// d_nearest + (largest - smallest radius).
  void track_separation() {
    for (int i = 0; i < n_; ++i)
      if (nearest_[i] >= 0)
        min_separation_ =
            std::min(min_separation_, (positions_[i] - positions_[nearest_[i]]).norm());
    if (radii_.empty() || n_ < 2) return;
    clearance_grid_.build(positions_);
    for (int i = 0; i < n_; ++i) {
      const double reach = (positions_[i] - positions_[nearest_[i]]).norm() + radius_spread_;
      clearance_grid_.for_each_within(i, reach * (1.0 + 1e-12) + 1e-12, [&](int j) {
        min_clearance_ = std::min(min_clearance_, (positions_[i] - positions_[j]).norm() -
                                                      radii_[static_cast<std::size_t>(i)] -
                                                      radii_[static_cast<std::size_t>(j)]);
      });
    }
  }

  /// A trajectory sample of the recorded robots (to memory and/or the sink), and over ALL robots
  /// the per-sample series the metrics need (formation_error, heading_error, centroid), so that
  /// a subset or a streamed recording gives the same metrics as a full one in memory.
  void record(double t) {
    join_writing();  // the last sample's writing reads rows_ and edge_rows_
    const std::span<const RobotState> states = backend_->states();
    recording_.time.push_back(t);
    recording_.formation_error.push_back(formation_error(scenario_, graph_, positions_, nearest_));
    heading_errors_.push_back(heading_error(scenario_, headings_).value_or(kNotObserved));
    Eigen::Vector2d centroid(0.0, 0.0);
    for (int i = 0; i < n_; ++i) centroid += Eigen::Vector2d(states[i].x, states[i].y);
    centroids_.push_back(centroid);
    for (std::size_t r = 0; r < recorded_.size(); ++r) {
      const int i = recorded_[r];
      const RobotState& s = states[i];
      RobotSample& sample = rows_[r];
      sample.x = s.x;
      sample.y = s.y;
      sample.theta = s.theta;
      sample.u = s.u;
      sample.omega = s.omega;
      sample.mode = control_.avoiding(i) ? Mode::avoid : Mode::formation;
      sample.u_cmd = step_ == 0 ? 0.0 : commands_[i].u;
      sample.omega_cmd = step_ == 0 ? 0.0 : commands_[i].omega;
      sample.slip = s.slip;
    }
    if (record_edges_) {
      // The graph of these positions, which the next sense stage then uses as it is.
      graph_.update(positions_);
      graph_current_ = true;
      edge_rows_.clear();
      edge_rows_.reserve(graph_.edge_count());  // (grows only while the graph does)
      for (const int i : recorded_)
        for (const int j : graph_.neighbours(i)) edge_rows_.push_back({i, j});
    }
    if (keep_samples_) {
      recording_.samples.insert(recording_.samples.end(), rows_.begin(), rows_.end());
      if (record_edges_) {
        recording_.edges.insert(recording_.edges.end(), edge_rows_.begin(), edge_rows_.end());
        recording_.edge_offsets.push_back(static_cast<std::int64_t>(recording_.edges.size()));
      }
    }
    if (sink_) {
      writing_time_ = t;
      writing_due_ = true;
      if (!overlap_record_ || step_ >= scenario_.step_count()) {  // (the last: no step after)
        write_sample();
        writing_due_ = false;
      }
    }
  }

  /// The latest sample (rows_, edge_rows_ at writing_time_) to the sink.
  void write_sample() const { sink_->append(writing_time_, rows_, edge_rows_); }

  /// Has the backend start writing the latest sample (if one is due) beside its physics, on a
  /// worker (start_writing); rows_ and edge_rows_ stay unchanged until finish_writing().
  void arm_writing() {
    writing_started_ = false;
    if (writing_due_) backend_->start_beside_physics(&Loop::start_writing, this);
  }
  static void start_writing(void* context) {
    Loop& loop = *static_cast<Loop*>(context);
    if (loop.profile_) {
      loop.job_started_ = false;
      loop.job_ended_ = false;
      loop.job_running_ = true;
      loop.pool_.beside(loop.timed_writer_);
    } else
      loop.pool_.beside(loop.writer_);
    loop.writing_due_ = false;
    loop.writing_started_ = true;
  }
  /// After the advance: writes the due sample now if the backend did not start it beside its
  /// physics (both shipped backends do, when overlap_record_ lets them).
  void write_if_not_started() {
    if (!writing_due_) return;
    backend_->start_beside_physics(nullptr, nullptr);
    write_sample();
    writing_due_ = false;
  }
  /// Waits for the writing beside (if any) and rethrows its failure.
  void join_writing() {
    if (!pool_.beside_pending()) return;
    pool_.join_beside();
    if (profile_) {
      profile_->wall.record_overlapped += job_wall_;
      job_cpu_done_ += job_end_.load() - job_start_.load();
      job_running_ = false;
    }
  }

  static double cpu_seconds(clockid_t clock) {
    timespec now{};
    clock_gettime(clock, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
  }
  /// --profile: the CPU seconds of every sample writing beside the stages so far, the one
  /// running included (read off its worker's clock: the worker does nothing else meanwhile).
  double writing_cpu() const {
    if (!job_running_ || !job_started_.load(std::memory_order_acquire)) return job_cpu_done_;
    if (job_ended_.load(std::memory_order_acquire))
      return job_cpu_done_ + (job_end_.load() - job_start_.load());
    const double now = cpu_seconds(job_clock_);
    if (job_ended_.load(std::memory_order_acquire))  // (it ended while the clock was read)
      return job_cpu_done_ + (job_end_.load() - job_start_.load());
    return job_cpu_done_ + std::max(0.0, now - job_start_.load());
  }

  /// The job: write_sample(), and with --profile its wall and thread CPU seconds.
  struct Writer {
    Loop* loop;
    void operator()() const { loop->write_sample(); }
  };
  /// With --profile: and the seconds it takes, on its own thread's clock (which the main thread
  /// reads meanwhile: writing_cpu()).
  struct TimedWriter {
    Loop* loop;
    void operator()() const {
      Loop& l = *loop;
      pthread_getcpuclockid(pthread_self(), &l.job_clock_);
      const auto wall = std::chrono::steady_clock::now();
      l.job_start_ = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
      l.job_started_.store(true, std::memory_order_release);
      struct End {  // (also when the writing throws)
        Loop& l;
        std::chrono::steady_clock::time_point wall;
        ~End() {
          l.job_end_ = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
          l.job_wall_ =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
          l.job_ended_.store(true, std::memory_order_release);
        }
      } end{l, wall};
      l.write_sample();
    }
  };

  /// Earliest sample time from which every criterion holds (convergence_time of
  /// formation_metrics.hpp), from the series record() keeps.
  std::optional<double> convergence_time() const {
    const std::vector<double>& times = recording_.time;
    if (!criteria_.speed)
      return swarmbox::convergence_time(times, recording_.formation_error, criteria_.tolerance);
    std::vector<double> speeds(times.size(), kNotObserved);
    for (std::size_t k = 1; k < times.size(); ++k) {
      const double dt = times[k] - times[k - 1];
      if (dt > 0.0) speeds[k] = (centroid(k) - centroid(k - 1)).norm() / dt;
    }
    return swarmbox::convergence_time(times, recording_.formation_error, heading_errors_, speeds,
                                      criteria_);
  }

  /// The centroid of all robots at sample k.
  Eigen::Vector2d centroid(std::size_t k) const { return Eigen::Vector2d(centroids_[k] / n_); }

  double centroid_speed() const {
    const auto& times = recording_.time;
    if (times.size() < 2 || n_ == 0) return 0.0;
    const double end = times.back();
    const double start_time = end - 0.1 * scenario_.duration;
    std::size_t start = 0;
    while (start + 1 < times.size() && times[start] < start_time - 1e-9) ++start;
    if (start + 1 >= times.size()) start = times.size() - 2;
    return (centroid(times.size() - 1) - centroid(start)).norm() / (end - times[start]);
  }

  const Scenario& scenario_;
  const int n_;
  WorkerPool pool_;       // the stages' threads (the scan, the k-nearest graph, the law)
  const Scenario start_;  // the backend's start (starting_scenario); it may refer to it
  std::unique_ptr<Backend> backend_;
  CommunicationGraph graph_;
  ControlStage control_;
  std::unique_ptr<RaySensor> sensor_;
  const ConvergenceCriteria criteria_;
  const std::int64_t sensor_stride_;  // control steps between two scans

  // The run's mutable state.
  std::int64_t step_ = 0;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<double> headings_;
  std::vector<int> nearest_;
  std::vector<ObstacleReading> readings_;
  std::vector<double> ranges_;  // the latest scan's beam ranges, robots x beams (no sensor: empty)
  std::vector<std::uint8_t> robot_hits_;  // and per beam whether it hit a robot (the same layout)
  std::vector<std::int32_t> robot_ids_;   // and the id of the robot it hit, or -1
  bool sensed_ = false;                   // the coming step's sense stage ran already (observe())
  std::vector<UnicycleCommand> commands_;
  SpatialGrid grid_;
  double min_separation_ = std::numeric_limits<double>::infinity();
  std::vector<double> radii_;   // each robot's radius with robots.groups; else empty
  double radius_spread_ = 0.0;  // largest - smallest radius, m
  SpatialGrid clearance_grid_;
  double min_clearance_ = std::numeric_limits<double>::infinity();

  // The record stage.
  RecordingSink* sink_;            // the streamed file, or null
  bool keep_samples_;              // also keep the samples in recording_
  std::vector<int> recorded_;      // the recorded robots (record.robots, or all)
  bool record_edges_ = false;      // the time-varying graph's edges per sample (trajectory.h5)
  bool graph_current_ = false;     // graph_ was built from positions_ by record()
  std::vector<RobotSample> rows_;  // one sample of the recorded robots
  const bool overlap_record_;      // the sample's writing runs beside the next step's physics
  bool writing_due_ = false;       // rows_ (at writing_time_) is not yet given to the sink
  bool writing_started_ = false;   // this step's advance started writing it beside its physics
  double writing_time_ = 0.0;
  Writer writer_{this};
  TimedWriter timed_writer_{this};
  // --profile: the timed writing beside the stages (TimedWriter sets, writing_cpu() reads).
  bool job_running_ = false;  // one was started and not yet joined
  std::atomic<bool> job_started_{false}, job_ended_{false};
  clockid_t job_clock_{};                              // its worker's CPU clock
  std::atomic<double> job_start_{0.0}, job_end_{0.0};  // on it, s
  double job_wall_ = 0.0;
  double job_cpu_done_ = 0.0;               // of the joined ones, s
  std::vector<RecordedEdge> edge_rows_;     // its edges
  std::vector<double> heading_errors_;      // per sample, over all robots
  std::vector<Eigen::Vector2d> centroids_;  // per sample: sum of all positions (not yet / n)
  Recording recording_;  // time and formation_error always; the samples when keep_samples_
  std::optional<StageProfile> profile_;  // RunOptions::profile
};

Simulation::Simulation(const Scenario& scenario) {
  if (scenario.robot_count() == 0) throw InputError("robots: the scenario has no robots");
  loop_ = std::make_unique<Loop>(scenario);
  scenario_ = &scenario;
}
Simulation::~Simulation() = default;

int Simulation::robot_count() const {
  return scenario_->robot_count();
}
double Simulation::time() const {
  return static_cast<double>(steps_done()) * scenario_->dt;
}
std::int64_t Simulation::steps_done() const {
  return loop_->steps_done();
}
std::int64_t Simulation::step_count() const {
  return scenario_->step_count();
}
bool Simulation::done() const {
  return steps_done() >= step_count();
}
std::span<const RobotState> Simulation::states() const {
  return loop_->states();
}

void Simulation::step() {
  if (done()) throw RuntimeFailure("step: the run has ended (duration reached)");
  loop_->step();
}

void Simulation::step(std::span<const UnicycleCommand> commands) {
  if (done()) throw RuntimeFailure("step: the run has ended (duration reached)");
  if (commands.size() != static_cast<std::size_t>(robot_count()))
    throw InputError("step: " + std::to_string(commands.size()) + " commands for " +
                     std::to_string(robot_count()) + " robots");
  for (std::size_t i = 0; i < commands.size(); ++i)
    if (!std::isfinite(commands[i].u) || !std::isfinite(commands[i].omega))
      throw InputError("step: the command of robot " + std::to_string(i) + " is not finite");
  loop_->step(commands);
}

Observation Simulation::observe(int robot, std::span<NeighbourView> neighbours) {
  if (robot < 0 || robot >= robot_count())
    throw InputError("observe: no robot " + std::to_string(robot));
  if (neighbours.size() < most_neighbours())
    throw InputError("observe: room for fewer neighbours than most_neighbours()");
  return loop_->observe(robot, neighbours);
}

std::size_t Simulation::most_neighbours() const {
  return loop_->control().most_neighbours();
}
std::span<const double> Simulation::ray_angles() const {
  return loop_->control().ray_angles();
}
Metrics Simulation::metrics() {
  return loop_->metrics();
}
const Recording& Simulation::recording() const {
  return loop_->recording();
}
RunResult Simulation::finish() {
  return loop_->finish(0.0);
}

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (scenario.robot_count() == 0) throw InputError("robots: the scenario has no robots");
  Simulation::Loop simulation(scenario, options.sink, options.keep_recording, options.profile,
                              options.overlap_record);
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
