// The resource budget of one run, checked at load time: a run that would take hours, fill the
// disk or run out of memory is refused before it starts (exit code 2, nothing written) instead of
// failing hours in. `check` prints the estimate; `--allow-large` (run, sweep, check) lifts the
// limits for a run that really is meant to be that large. See scenarios/README.md ("Resource
// budget").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace swarmbox {

struct RunEstimate {
  double robot_steps = 0.0;  ///< control steps x robots: the work
  double samples = 0.0;      ///< trajectory samples (one row per recorded robot each)
  /// The recording's memory: the whole in-memory recording, or when `streamed` (swarmbox run
  /// --no-png writes it to disk as the run goes) only the file's block buffers and the per-sample
  /// metric series. It dominates a run's memory either way.
  double memory_bytes = 0.0;
  double trajectory_bytes = 0.0;  ///< the trajectory file on disk (trajectory.csv or .h5)
  bool streamed = false;
  RecordFormat format = RecordFormat::csv;
};

/// The limits a run must stay within unless --allow-large.
struct RunLimits {
  double robot_steps = 2e8;               ///< minutes of CPU on one core, not hours
  double memory_bytes = 4.0 * (1 << 30);  ///< 4 GiB
  double trajectory_bytes = 4.0 * (1 << 30);
};

/// What `scenario` will need, from its robots (recorded: record.robots), duration, dt,
/// record.every and record.format; `streamed`: the samples go to disk, not to memory.
RunEstimate estimate_run(const Scenario& scenario, bool streamed = false);

/// One message per limit the estimate exceeds (empty = within the budget), each saying what to
/// change: "needs about 15.8 GB of memory for its recording (limit 4.29 GB); ...".
std::vector<std::string> budget_problems(const RunEstimate& estimate,
                                         const RunLimits& limits = RunLimits{});

/// "1.5 MB", "15.8 GB": bytes for a message (decimal units, 3 significant digits).
std::string byte_text(double bytes);

}  // namespace swarmbox
