// Run metrics of summary.json (docs/metrics.md). One list, metric_fields(), names
// them all in order, so summary.json and a sweep's results.csv can never disagree.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swarmbox {

struct Metrics {
  double formation_error = 0.0;         ///< m, at the end of the run
  std::optional<double> heading_error;  ///< rad, at the end; null for the invariant law
  bool converged = false;
  std::optional<double> convergence_time;  ///< s; null if never converged
  double tolerance = 0.0;                  ///< m, the formation_error tolerance used
  /// rad and m/s: the heading_error and centroid speed tolerances of `converged`; null for a
  /// law that does not travel (its `converged` asks formation_error only)
  std::optional<double> heading_tolerance;
  std::optional<double> speed_tolerance;
  std::optional<double>
      min_separation;               ///< m, closest centre distance over the run; null for one robot
  std::int64_t robot_contacts = 0;  ///< robot-robot begin-contact events
  std::int64_t obstacle_contacts = 0;   ///< robot-obstacle begin-contact events
  std::int64_t avoidance_switches = 0;  ///< mode changes, both directions, all robots
  double time_in_avoidance = 0.0;       ///< robot.s
  double centroid_speed = 0.0;          ///< m/s over the last 10 % of the run
  double max_slip = 0.0;                ///< m/s, largest lateral speed (box2d)
  std::int64_t skid_events = 0;         ///< wheel grip saturations entered (box2d)
  /// m, smallest surface gap d_ij - r_i - r_j over the run (< 0: overlap), each pair by its own
  /// radii; only with mixed robots (robots.groups), where summary.json adds it to its metrics.
  /// Not one of metric_fields (a single-model summary.json stays as it was); a sweep's
  /// results.csv has it as its last metric column, empty without mixed robots.
  std::optional<double> min_clearance;
};

/// A metric as a name and a number (null = absent); booleans are 0/1.
struct MetricField {
  std::string name;
  std::optional<double> value;
  bool is_integer = false;
  bool is_boolean = false;
};

std::vector<MetricField> metric_fields(const Metrics& metrics);

}  // namespace swarmbox
