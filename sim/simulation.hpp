// Running a scenario: the five-stage step (sense, control, act, physics, record) over one of
// the two backends, and the results of a run.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "sim/metrics.hpp"
#include "sim/recording.hpp"
#include "sim/scenario.hpp"

namespace swarmbox {

struct RunOptions {
  /// Called now and then with the fraction of simulated time done (0..1); may be empty.
  std::function<void(double)> progress;
  /// When set and true, the run stops at the next step and throws RuntimeFailure("cancelled").
  const std::atomic<bool>* cancel = nullptr;
};

struct RunResult {
  Recording recording;
  Metrics metrics;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
};

/// Runs the scenario to its end. Throws InputError for a scenario the backend cannot build
/// (e.g. overlapping robots) and RuntimeFailure for a run that cannot finish.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

/// summary.json of DESIGN.md, deterministic apart from wall_seconds / real_time_factor.
std::string summary_json(const Scenario& scenario, const RunResult& result);

/// Writes trajectory.csv, summary.json and scenario.yaml into `dir` (created if missing). Files
/// are written under temporary names and renamed, so a failure leaves no half-written output.
void write_run_outputs(const std::string& dir, const Scenario& scenario, const RunResult& result);

}  // namespace swarmbox
