// The files of a finished run: trajectory.csv or trajectory.h5, summary.json and scenario.yaml.
#pragma once

#include <memory>
#include <string>

#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// summary.json: scenario, physics, law, seed, robots, duration, dt, steps, wall_seconds,
/// real_time_factor and the metrics; deterministic apart from wall_seconds / real_time_factor.
std::string summary_json(const Scenario& scenario, const RunResult& result);

/// What trajectory.h5 records of `scenario` (its attributes, the recorded robots, edges or not).
RecordingHeader recording_header(const Scenario& scenario);

/// The streamed trajectory file of `scenario`'s record.format in `dir` (created if missing):
/// DIR/trajectory.csv or DIR/trajectory.h5, complete once the run's finish() has run.
std::unique_ptr<RecordingSink> open_trajectory_sink(const std::string& dir,
                                                    const Scenario& scenario);

/// Writes the trajectory file (unless the run streamed it: result.recording_file), summary.json
/// and scenario.yaml into `dir` (created if missing), each atomically: a failure throws
/// RuntimeFailure naming the file and leaves no half-written output. A trajectory file of the
/// other format left by an earlier run is removed.
void write_run_outputs(const std::string& dir, const Scenario& scenario, const RunResult& result);

}  // namespace swarmbox
