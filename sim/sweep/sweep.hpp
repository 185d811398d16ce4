// Running a sweep: the runs of a plan (sweep_plan.hpp) on `jobs` worker threads, each run's row
// appended to DIR/results.csv as it finishes (finish order; sort by run_id to compare), resumable,
// splittable into shards, and the shards merged back into one folder.
//
// Each run builds its own scenario and world (a sweep copies scenarios, never simulations), so
// workers share nothing but the results file. A run that throws InputError or RuntimeFailure
// becomes an `error` row and the sweep goes on; a run cancelled by `stop` leaves no row.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/run/metrics.hpp"
#include "sim/sweep/sweep_plan.hpp"
#include "sim/sweep/sweep_results.hpp"

namespace swarmbox {

/// Runs one planned run and returns its metrics; throws InputError / RuntimeFailure for a run
/// that cannot be built or finished. Must stop soon (throwing) once `cancel` becomes true. Called
/// from several threads at once. scenario_runner() (sweep_runner.hpp) is the real one.
using SweepRunner = std::function<Metrics(const PlannedRun& run, const std::atomic<bool>& cancel)>;

struct SweepProgress {
  std::size_t done = 0;          ///< runs of this shard with a row, including resumed ones
  std::size_t failed = 0;        ///< of which `error`
  std::size_t total = 0;         ///< runs of this shard
  std::size_t resumed = 0;       ///< rows kept from an earlier results.csv
  double elapsed_seconds = 0.0;  ///< since this sweep process started running
};

struct SweepSettings {
  std::string dir;             ///< output folder, created if missing
  int jobs = 0;                ///< worker threads; 0 = std::thread::hardware_concurrency()
  bool resume = false;         ///< keep DIR's finished rows and run only the missing ids
  std::optional<Shard> shard;  ///< run only this shard's runs
  /// When it becomes true (e.g. on SIGINT): dispatch no more runs and cancel the running ones.
  const std::atomic<bool>* stop = nullptr;
  /// Called after every finished run (and once at the start), from one thread at a time.
  std::function<void(const SweepProgress&)> progress;
  /// Called once on the thread that called run_sweep() while the workers run (that thread
  /// waits otherwise): work for after the sweep that needs no result, e.g. making the plots' GL
  /// context. An exception from it is rethrown once the workers have finished.
  std::function<void()> while_running;
};

struct SweepOutcome {
  SweepProgress progress;    ///< at the end
  bool interrupted = false;  ///< `stop` ended the sweep before every run had a row
};

/// Checks DIR (without --resume it must not hold results yet; with it, its sweep.json must be
/// this plan and shard), writes DIR/sweep.json, and runs the missing runs. Throws InputError for
/// a DIR that does not fit, before running anything.
SweepOutcome run_sweep(const SweepPlan& plan, const SweepSettings& settings,
                       const SweepRunner& runner);

/// The rows of DIR/results.csv sorted by plan order (= run id), checked against DIR/sweep.json.
std::vector<ResultRow> read_sweep_rows(const std::string& dir, const SweepPlan& plan);

struct MergeOutcome {
  std::size_t rows = 0;              ///< rows written to OUT/results.csv
  std::size_t planned = 0;           ///< runs in the whole plan
  std::vector<std::string> missing;  ///< run ids no folder had
};

/// Joins shard folders (each with sweep.json + results.csv) into OUT: results.csv sorted by run
/// id, sweep.json of the whole plan, sweep_summary.csv. Throws InputError when the folders hold
/// different plans, a run id appears twice, or OUT already holds results.
MergeOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace swarmbox
