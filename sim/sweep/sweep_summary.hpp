// Aggregation of a sweep's rows over seeds: per grid point (one combination of swept values) and
// metric, the mean, min and max over the `ok` runs that have the metric, and the point's pass
// fractions (converged, contact-free, both) over its ok runs. These tables feed the sweep plots
// (heatmap for two numeric keys, mean + spread line for one), sweep_summary.csv and the table
// `swarmbox sweep` prints at the end.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sim/sweep/sweep_plan.hpp"
#include "sim/sweep/sweep_results.hpp"

namespace swarmbox {

struct MetricSpread {
  std::size_t count = 0;  ///< ok runs with a value (null metrics are left out)
  double mean = 0.0;      ///< meaningful only when count > 0
  double min = 0.0;
  double max = 0.0;
};

struct GridPoint {
  std::vector<std::string> values;    ///< one per swept key
  std::size_t runs = 0;               ///< rows found for this point
  std::size_t failed = 0;             ///< of which `error`
  std::vector<MetricSpread> metrics;  ///< one per metric_names() entry
  /// Of the ok runs (runs - failed): how many have converged = 1, how many are contact-free
  /// (robot_contacts == 0 and obstacle_contacts == 0), and how many are both (passed).
  std::size_t converged = 0;
  std::size_t contact_free = 0;
  std::size_t passed = 0;

  std::size_t ok() const { return runs - failed; }
  /// count / ok(), or nullopt for a point without ok runs.
  std::optional<double> fraction(std::size_t count) const;
};

struct SweepSummary {
  std::vector<std::string> keys;          ///< swept keys, in plan order
  std::vector<std::string> metric_names;  ///< metric_names()
  std::vector<GridPoint> points;          ///< plan order: the first key varies slowest
};

SweepSummary summarize_sweep(const SweepPlan& plan, const std::vector<ResultRow>& rows);

/// sweep_summary.csv: `<keys...>,runs,failed,converged_fraction,contact_free_fraction,
/// passed_fraction,<metric>_count,<metric>_mean,<metric>_min,<metric>_max...` (empty cells where
/// no run has the metric, and fractions empty for a point without ok runs).
std::string sweep_summary_csv(const SweepSummary& summary);

/// The pass fractions as a fixed-width text table, one line per grid point (header first):
///   controller.u_d  ok  converged  contact_free  passed
///   0.5             10  1          0.9           0.9
std::string pass_fraction_table(const SweepSummary& summary);

/// Index of `metric` in metric_names(), or nullopt.
std::optional<std::size_t> metric_index(const std::string& metric);

/// The plot a sweep gets: a heatmap for two swept keys whose values are all numbers, a line plot
/// for one numeric key, none otherwise.
enum class SweepPlotKind { none, line, heatmap };
SweepPlotKind sweep_plot_kind(const SweepPlan& plan);

}  // namespace swarmbox
