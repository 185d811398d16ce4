// The files of a finished run: trajectory.csv, summary.json and scenario.yaml.
#pragma once

#include <string>

#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// summary.json: scenario, physics, law, seed, robots, duration, dt, steps, wall_seconds,
/// real_time_factor and the metrics; deterministic apart from wall_seconds / real_time_factor.
std::string summary_json(const Scenario& scenario, const RunResult& result);

/// Writes trajectory.csv, summary.json and scenario.yaml into `dir` (created if missing), each
/// atomically (write_file_atomically): a failure throws RuntimeFailure naming the file and leaves
/// no half-written output.
void write_run_outputs(const std::string& dir, const Scenario& scenario, const RunResult& result);

}  // namespace swarmbox
