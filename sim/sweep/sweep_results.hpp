// results.csv of a sweep: one row per finished run, appended in finish order, header
//   run_id,<swept keys...>,seed,<every metric of metric_fields()>,min_clearance,wall_seconds,
//   status,error
// (min_clearance: summary.json's, which it has only with mixed robots; else an empty cell).
// Metric cells are shortest round-trip numbers (empty = null); booleans are 0/1.
#pragma once

#include <string>
#include <vector>

#include "sim/run/metrics.hpp"
#include "sim/sweep/sweep_plan.hpp"

namespace swarmbox {

struct ResultRow {
  std::string run_id;
  std::vector<std::string> values;  ///< one per swept key
  std::string seed;
  std::vector<std::string> metrics;  ///< one cell per metric_names() entry; all empty on error
  std::string wall_seconds;          ///< s, to the microsecond
  bool ok = false;                   ///< status `ok` | `error`
  std::string error;                 ///< one line; empty when ok
};

/// The metric columns: metric_fields() in order, then min_clearance.
std::vector<std::string> metric_names();

std::vector<std::string> results_header(const SweepPlan& plan);

ResultRow ok_row(const PlannedRun& run, const Metrics& metrics, double wall_seconds);
/// `message` is made one line (line breaks become "; ").
ResultRow error_row(const PlannedRun& run, const std::string& message, double wall_seconds);

/// The row as one CSV record (no line end).
std::string result_record(const ResultRow& row);

/// Reads results.csv of `plan`: checks the header, drops a torn last line (a run cut off while
/// being written), and checks every row against the plan (known id, same swept values and seed,
/// no id twice). Throws InputError naming the file and line.
std::vector<ResultRow> read_results(const std::string& path, const SweepPlan& plan);

/// Writes header + rows to `path` atomically (temporary file, then rename).
void write_results(const std::string& path, const SweepPlan& plan,
                   const std::vector<ResultRow>& rows);

}  // namespace swarmbox
