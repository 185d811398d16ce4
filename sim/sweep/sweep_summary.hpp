// Aggregation of a sweep's rows over seeds: per grid point (one combination of swept values) and
// metric, the mean, min and max over the `ok` runs that have the metric. These tables feed the
// sweep plots (heatmap for two numeric keys, mean + spread line for one) and sweep_summary.csv.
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
};

struct SweepSummary {
  std::vector<std::string> keys;          ///< swept keys, in plan order
  std::vector<std::string> metric_names;  ///< metric_names()
  std::vector<GridPoint> points;          ///< plan order: the first key varies slowest
};

SweepSummary summarize_sweep(const SweepPlan& plan, const std::vector<ResultRow>& rows);

/// sweep_summary.csv: `<keys...>,runs,failed,<metric>_count,<metric>_mean,<metric>_min,
/// <metric>_max...` (empty cells where no run has the metric).
std::string sweep_summary_csv(const SweepSummary& summary);

/// Index of `metric` in metric_names(), or nullopt.
std::optional<std::size_t> metric_index(const std::string& metric);

/// The plot a sweep gets: a heatmap for two swept keys whose values are all numbers, a line plot
/// for one numeric key, none otherwise.
enum class SweepPlotKind { none, line, heatmap };
SweepPlotKind sweep_plot_kind(const SweepPlan& plan);

}  // namespace swarmbox
