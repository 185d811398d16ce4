// Running a scenario: the five-stage step (sense, control, act, physics, record) over one of
// the two backends, and the results of a run.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "controllers/controller.hpp"
#include "sim/physics/backend.hpp"
#include "sim/recording/recording.hpp"
#include "sim/recording/recording_sink.hpp"
#include "sim/run/metrics.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

struct RunOptions {
  /// Called now and then with the fraction of simulated time done (0..1); may be empty.
  std::function<void(double)> progress;
  /// When set and true, the run stops at the next step and throws RuntimeFailure("cancelled").
  const std::atomic<bool>* cancel = nullptr;
  /// When set, every trajectory sample goes to this file as the run goes (streamed), and
  /// finish() completes it; the caller owns it. On failure the file is left unfinished (its
  /// destructor removes the temporary file).
  RecordingSink* sink = nullptr;
  /// Keep the samples in RunResult::recording too (false: only time and formation_error, so
  /// that a streamed big run's memory stays bounded).
  bool keep_recording = true;
  /// Time every stage of every step (RunResult::profile); a few clock reads per step.
  bool profile = false;
  /// With `sink` and more than one thread: write each sample to the file on a worker from the
  /// next step's physics on (box2d's b2World::Step), joined before the next sample (false, or
  /// kinematic: in the record stage). The same bytes either way.
  bool overlap_record = true;
};

/// Seconds a run spent in each stage of its steps, summed over the steps.
struct StageTimes {
  double sense = 0.0;
  double control = 0.0;
  double act = 0.0;
  double physics = 0.0;
  double record = 0.0;
  /// The record stage's file writing that ran on a worker beside the stages (from the start of
  /// the next physics on; not in total(): on the wall clock it was hidden, but for a wait for it
  /// before the next sample, which is record's; on the CPU clock it is work besides the stages').
  double record_overlapped = 0.0;
  double total() const { return sense + control + act + physics + record; }
};

/// RunOptions::profile: each stage's wall seconds, and the CPU seconds of the whole process
/// (every thread) during it, which measure the stage's work even on a machine shared with other
/// work. act is the backend's separate act pass (box2d's wheel traction and grip); the
/// kinematic backend's law evaluations inside the period are physics. With the record stage's
/// writing beside the stages (RunOptions::overlap_record), its worker's CPU seconds (read off
/// that thread's own clock) are record_overlapped, taken out of the stages it ran beside.
struct StageProfile {
  StageTimes wall, cpu;
};

struct RunResult {
  Recording recording;
  std::string recording_file;  ///< the streamed trajectory file (RunOptions::sink), else empty
  Metrics metrics;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
  std::optional<StageProfile> profile;  ///< with RunOptions::profile
};

/// A run one control period at a time, for programs that drive it (the Python module): the same
/// five-stage step as run_scenario, whose result it gives at the same step for the same scenario.
/// step(commands) replaces the scenario's law for one period by commands from outside (held for
/// the whole period on every backend; robots in avoidance still follow law (14)).
class Simulation {
 public:
  /// `scenario` must outlive the Simulation. Throws as run_scenario does.
  explicit Simulation(const Scenario& scenario);
  /// Not from a temporary: it would be gone after the constructor (a dangling reference).
  Simulation(Scenario&&) = delete;
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  int robot_count() const;
  double time() const;  ///< s: steps_done() * dt
  std::int64_t steps_done() const;
  std::int64_t step_count() const;  ///< steps of the whole run (duration / dt)
  bool done() const;                ///< steps_done() == step_count()
  std::span<const RobotState> states() const;

  /// One control period with the scenario's law. Throws RuntimeFailure after the last step.
  void step();
  /// One control period in which `commands` (one per robot, finite) replace the law. Throws
  /// InputError for a wrong count or a non-finite command.
  void step(std::span<const UnicycleCommand> commands);

  /// What robot `robot`'s law sees for the coming step (runs its sense stage now, which the step
  /// then uses: observing changes nothing). The neighbours go to `neighbours`, which must hold
  /// most_neighbours() views; the result is valid until the next call.
  Observation observe(int robot, std::span<NeighbourView> neighbours);
  std::size_t most_neighbours() const;
  std::span<const double> ray_angles() const;  ///< of the sensor's beams; empty without one

  /// The metrics so far (formation_error as of the latest trajectory sample).
  Metrics metrics();
  const Recording& recording() const;
  /// The result as run_scenario gives it (wall_seconds 0); the Simulation is spent.
  RunResult finish();

  class Loop;  // simulation.cpp

 private:
  std::unique_ptr<Loop> loop_;
  const Scenario* scenario_ = nullptr;
};

/// Runs the scenario to its end. Throws InputError for a scenario the backend cannot build
/// (e.g. overlapping robots) and RuntimeFailure for a run that cannot finish.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace swarmbox
