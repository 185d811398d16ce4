// How far the group is from what its law asks for (summary.json's formation_error and
// heading_error), and the paper's Lyapunov function of Section III-B. Used by the run's record
// stage and by `swarmbox render` when it redraws a finished run.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sim/physics/backend.hpp"
#include "sim/recording/recording.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sensing/graph.hpp"

namespace swarmbox {

/// Largest distance between any two points (convex hull, then all hull pairs), m.
double group_diameter(std::span<const Eigen::Vector2d> points);

/// formation_error [m], as the law's row says (FormationErrorKind): the group diameter, or the
/// max over the edges the law acts on of | ||p_i - p_j|| - spacing_ij |. `nearest` (robot i's
/// nearest robot) is used with `sensing: nearest`, otherwise ignored.
double formation_error(const Scenario& scenario, const CommunicationGraph& graph,
                       std::span<const Eigen::Vector2d> positions, std::span<const int> nearest);

/// heading_error [rad]: max_i |wrap(theta_i - theta_ref)|, theta_ref = the law's heading
/// reference (theta_d for formation_travel, 0 for rendezvous and formation); absent when the law
/// has none (the invariant law).
std::optional<double> heading_error(const Scenario& scenario, std::span<const double> headings);

/// The formation_error tolerance for `converged`: metrics.tolerance, else the law's
/// default_tolerance rule (the paper's laws: 0.05 sqrt(c), or 5 % of the smallest edge spacing
/// when edges carry their own; rendezvous 0.1 m + 4 radius on box2d, where bodies cannot meet at
/// a point, and 0.01 m on kinematic).
double default_tolerance(const Scenario& scenario);

/// Earliest sample time after which errors[k] <= tolerance up to the end; absent if never.
std::optional<double> convergence_time(std::span<const double> times,
                                       std::span<const double> errors, double tolerance);

/// What `converged` asks of a run (docs/metrics.md), at every sample from convergence_time to
/// the end: formation_error <= tolerance; for a law that travels (LawDefinition::
/// travel_speed_parameter) also heading_error <= heading_tolerance and | centroid speed - speed |
/// <= speed_tolerance.
struct ConvergenceCriteria {
  double tolerance = 0.0;                   ///< m (default_tolerance)
  std::optional<double> heading_tolerance;  ///< rad; travelling laws only
  std::optional<double> speed;              ///< m/s, |u_d|; travelling laws only
  std::optional<double> speed_tolerance;    ///< m/s; travelling laws only
};

/// The criteria of this scenario: its law's row and the `metrics` keys.
ConvergenceCriteria convergence_criteria(const Scenario& scenario);

/// heading_error at every sample of a recording (NaN entries for a law without a reference).
std::vector<double> heading_error_series(const Scenario& scenario, const Recording& recording);

/// The centroid's speed at every sample, m/s: its displacement since the previous sample over
/// the time between them; NaN at the first sample (no motion seen yet).
std::vector<double> centroid_speed_series(const Recording& recording);

/// Earliest sample time from which every criterion holds at every sample up to the end; absent
/// if never. Reads recording.formation_error (filled) and the samples' poses.
std::optional<double> convergence_time(const Scenario& scenario, const Recording& recording,
                                       const ConvergenceCriteria& criteria);

/// The same from the series themselves (one entry per sample: formation_error, heading_error,
/// centroid speed), as the record stage keeps them over all robots while it streams a subset.
std::optional<double> convergence_time(std::span<const double> times,
                                       std::span<const double> errors,
                                       std::span<const double> headings,
                                       std::span<const double> speeds,
                                       const ConvergenceCriteria& criteria);

/// formation_error at every sample of a finished run (as the run's record stage computed it),
/// for redrawing a run from its trajectory.csv.
std::vector<double> formation_error_series(const Scenario& scenario, const Recording& recording);

/// Section III-B: V = sum_i sum_{j in N_i} 1/2 ||d_i||^2 (d_i = r_i - r_j).
double lyapunov_V(const CommunicationGraph& graph, std::span<const Eigen::Vector2d> positions);

}  // namespace swarmbox
