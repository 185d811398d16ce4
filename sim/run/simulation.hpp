// Running a scenario: the five-stage step (sense, control, act, physics, record) over one of
// the two backends, and the results of a run.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "sim/recording/recording.hpp"
#include "sim/run/metrics.hpp"
#include "sim/scenario/scenario.hpp"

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

}  // namespace swarmbox
