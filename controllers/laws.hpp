// The paper's control laws, one function per equation, named after it. Each takes the
// Observation of controller.hpp (built by the control stage, or by a test) and returns the
// unicycle command (u, omega). paper_laws.cpp makes them rows of the law table.
// Eigen only: no Box2D, no GL, no I/O, so the same functions could drive a real robot.
//
// Notation follows the paper: robot i at r_i = (x_i, y_i) with heading theta_i (UNWRAPPED, as
// integrated: the laws use theta_i - phi_ij on the raw angle, docs/reproduction.md #8), unit
// heading t_i = (cos theta_i, sin theta_i), normal n_i = (-sin theta_i, cos theta_i), and for each
// heard neighbour j the difference d_i = r_i - r_j.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Core>

#include "controllers/controller.hpp"

namespace swarmbox {

/// Bearing phi_ij of eq. (4). docs/reproduction.md #1.
enum class Bearing {
  atan2,   ///< two-argument bearing atan2(y_j - y_i, x_j - x_i): points at the neighbour
  arctan,  ///< eq. (4) as printed: arctan((y_j - y_i)/(x_j - x_i)), a line direction
};

/// Sign of the theta_d term of eq. (11). docs/reproduction.md #3.
enum class ThetaDSign {
  corrected,  ///< +(1 - k_d) theta_d: headings converge to +theta_d (default)
  printed,    ///< +(k_d - 1) theta_d as printed: pulls headings towards -theta_d
};

/// How the inertial laws (6), (9), (11) put their angles together. docs/reproduction.md #9.
enum class AngleForm {
  /// As printed: the unwrapped theta_i as integrated from the scenario's pose, the bearing
  /// phi_ij on atan2's branch (-pi, pi] (or arctan's [-pi/2, pi/2]). The equilibria move with the
  /// branch cut, i.e. with the world frame.
  printed,
  /// Every angle relative to the law's reference heading (theta_d for (11), 0 for (6) and (9)):
  /// phi_ij on the branch within half a bearing period of the reference, theta_i started within
  /// pi of it (Controller::start_heading). Turning the scene and the reference together turns
  /// the run: nothing depends on where the world's x axis points.
  invariant,
  /// Law (11) only, with u_d != 0 (docs/reproduction.md #14): no angle differences at all. Each
  /// robot tracks the velocity v_i = u_d t_d + sat(-correction_gain sum_j k_d d_i), the
  /// formation correction at most kCorrectionCap |u_d| long and its part against the direction
  /// of travel at most correction_bound |u_d|, so v_i . t_d >= (1 - correction_bound) u_d: v_i
  /// is never zero and always leads along theta_d. u_i = v_i . t_i, omega_i = 2 N_i
  /// atan2(v_i . n_i, v_i . t_i) (N_i heard neighbours, at least 1). No robot stops outside the
  /// formation. Rotation-invariant (dot products only). With u_d = 0 it is the invariant form.
  bounded,
};

/// What AngleForm::bounded's separation (separation_of) pushes away from.
enum class SeparateFrom {
  /// Only beams the sensor marks as meeting a robot (Observation::robot_hits): robots keep apart
  /// without being pushed off obstacles (the safety filter keeps them clear of those). A scan
  /// without marks counts every hit, as `all`.
  robots,
  /// Every beam hit, robot or obstacle (the scan cannot tell them apart).
  all,
  /// Only beams the sensor marks with a robot's id (Observation::robot_ids) that is not
  /// adjacent in the graph either way: neither a heard neighbour nor a robot that hears this one
  /// (Observation::heard_by). Reaches separation_reach times the spacing, farther than the
  /// spacing itself: the follower the robot does not hear sits at the spacing and is skipped by
  /// its id. A scan without ids, or a robot that does not know who hears it (heard_by empty:
  /// a changing graph such as k_nearest): as `robots`.
  non_adjacent,
};

/// The parameters of the paper's laws; each law's row lists those it reads (paper_laws.cpp).
struct LawParameters {
  AngleForm form = AngleForm::invariant;
  Bearing bearing = Bearing::atan2;
  ThetaDSign theta_d_sign = ThetaDSign::corrected;
  double u_d = 0.0;      ///< eq. (11) offset speed, m/s
  double theta_d = 0.0;  ///< eq. (11) desired heading, rad
  /// Clamp |k_d| to this (docs/reproduction.md #7); absent = the law as printed.
  std::optional<double> gain_limit;
  /// AngleForm::bounded: the largest part of the formation correction against the direction of
  /// travel, as a fraction of |u_d|, in (0, 1): no robot slows below (1 - it) |u_d| along t_d.
  double correction_bound = 0.8;
  /// AngleForm::bounded: the factor on -sum_j k_d d_i (1/s): the formation loop's stiffness,
  /// kept below the heading loop's (2 N_i / s) so the pair does not oscillate.
  double correction_gain = 0.15;
  /// AngleForm::bounded: the separation from what the robot's ray scan sees closer than its
  /// smallest edge spacing that is not one of its heard neighbours (a non-neighbour robot, or an
  /// obstacle), as a fraction of |u_d|: the largest push away it adds to the correction, reached
  /// at zero range. 0 = off. The ring graph cannot tell the square from a folded rhombus (every
  /// edge at its spacing); two non-neighbours side by side are only in the folded one
  /// (docs/reproduction.md #14).
  double separation_gain = 1.5;
  /// AngleForm::bounded: what the separation pushes away from.
  SeparateFrom separate_from = SeparateFrom::non_adjacent;
  /// SeparateFrom::non_adjacent: how far the separation reaches, to the surface the scan
  /// measures, as a multiple of the robot's smallest edge spacing s_min.
  double separation_reach = 1.6;
};

/// AngleForm::bounded: the formation correction's largest length, in units of |u_d|.
inline constexpr double kCorrectionCap = 4.0;

/// True when law (11) runs the bounded form (AngleForm::bounded and u_d != 0): it has no bearing
/// and so no branch to hold.
inline bool bounded_travel(const LawParameters& params) {
  return params.form == AngleForm::bounded && params.u_d != 0.0;
}

/// Eq. (4): bearing of neighbour j seen from robot i. arctan(0/0) := 0 as in the paper's [3];
/// for Bearing::arctan a vertical line (x_j = x_i, y_j != y_i) gives +-pi/2.
double bearing_eq4(const Eigen::Vector2d& r_i, const Eigen::Vector2d& r_j, Bearing bearing);

/// The period of eq. (4)'s jump: 2 pi for atan2, pi for arctan.
inline double bearing_period(Bearing bearing) {
  return bearing == Bearing::atan2 ? 2.0 * std::numbers::pi : std::numbers::pi;
}

/// phi (from bearing_eq4) moved by whole periods of the bearing (2 pi for atan2, pi for arctan)
/// to lie within half a period of `branch`; phi itself when branch is NaN (tested first: box2d's
/// laws never hold a branch). Inline: the laws call it for every edge at every evaluation.
inline double bearing_on_branch(double phi, double branch, Bearing bearing) {
  return angle_on_branch(phi, branch, bearing_period(bearing));
}

/// The reference heading of AngleForm::invariant is params.theta_d: the desired heading of
/// law (11), and 0 for (6) and (9), whose rows have no theta_d (their headings converge to the
/// world's x axis, so for them "turning the scene" means law (11) with u_d = 0, theta_d turned).

/// phi_ij as the law uses it before any held branch: eq. (4)'s bearing, moved (invariant form)
/// by whole bearing periods to lie within half a period of theta_d. What the laws'
/// Controller::branch_angle returns.
double law_bearing(const Eigen::Vector2d& r_i, const Eigen::Vector2d& r_j,
                   const LawParameters& params);

/// The representative of an initial heading the law integrates from: theta itself (printed),
/// or theta moved by whole turns to lie in (theta_d - pi, theta_d + pi] (invariant).
double start_heading(double theta, const LawParameters& params);

/// Eq. (5): attractive potential g_a = 1/2 ||d||^2.
double attractive_potential_eq5(const Eigen::Vector2d& d);

/// Eq. (8): repulsive potential g_r = 1/2 exp(c - ||d||^2).
double repulsive_potential_eq8(const Eigen::Vector2d& d, double c);

/// Eq. (10): k_d = 1 - exp(c - ||d||^2); zero at ||d||^2 = c, -> 1 far away, very negative when
/// two robots are close. Clamped to [-gain_limit, gain_limit] when a limit is given.
/// Inline: the laws call it for every edge at every evaluation.
inline double k_d_eq10(double squared_distance, double c, std::optional<double> gain_limit = {}) {
  const double k_d = 1.0 - std::exp(c - squared_distance);
  if (!gain_limit) return k_d;
  return std::clamp(k_d, -*gain_limit, *gain_limit);
}

/// Eq. (6), rendezvous: u_i = -sum_j d_i . t_i,  omega_i = -sum_j (theta_i - phi_ij).
/// In AngleForm::invariant (6), (9) and (11) compute omega from theta_i - theta_d and
/// phi_ij - theta_d (phi_ij from law_bearing): the same algebra, on relative angles.
/// The inertial laws (6), (9), (11) read robot.position, robot.theta and each neighbour's position,
/// c and branch (phi_ij is taken on NeighbourView::branch when it is not NaN).
UnicycleCommand rendezvous_eq6(const Observation& robot, const LawParameters& params);

/// Eq. (9), formation: u_i = -sum_j (d_i . t_i) k_d,  omega_i = -sum_j (theta_i - k_d phi_ij).
UnicycleCommand formation_eq9(const Observation& robot, const LawParameters& params);

/// Eq. (11), formation travel: eq. (9) + u_d on u and, per heard neighbour, the theta_d term
/// (1 - k_d) theta_d (corrected) or (k_d - 1) theta_d (printed). The paper writes (11) for the
/// ring, where each robot hears one neighbour; with several neighbours the term is summed with the
/// rest of omega's sum so that theta_i -> theta_d at the formation.
UnicycleCommand formation_travel_eq11(const Observation& robot, const LawParameters& params);

/// Law (11) in AngleForm::bounded (what formation_travel_eq11 computes for it): track
/// v_i = u_d t_d + sat(-correction_gain sum_j k_d (r_i - r_j)) (|sat(.)| <= kCorrectionCap |u_d|,
/// s sat(.) . t_d >= -correction_bound |u_d|), with u_i = v_i . t_i and omega_i = 2 max(1, N_i)
/// atan2(s v_i . n_i, s v_i . t_i), s = sign(u_d). The correction inside sat(.) also holds
/// separation_of(robot, params) (zero without a scan).
UnicycleCommand formation_travel_bounded(const Observation& robot, const LawParameters& params);

/// AngleForm::bounded's separation term, m/s, world frame: -separation_gain |u_d| times the mean,
/// over the beams of the robot's scan that hit something at range r_k below
/// h = (1 - kNeighbourMargin) s_min (s_min the robot's smallest edge spacing; the scan measures to
/// a body's surface, so a robot at the spacing is seen up to a body radius closer) and not within
/// kNeighbourMargin s_min of a heard neighbour's centre, of (1 - r_k / h) e_k (e_k the beam's unit
/// direction). At most separation_gain |u_d| long; zero with no scan, no neighbour, or nothing
/// that close. At a regular polygon of N >= 4 every non-neighbour is at least as far as an edge,
/// so the formation does not feel it (robots smaller than kNeighbourMargin s_min).
Eigen::Vector2d separation_of(const Observation& robot, const LawParameters& params);

/// separation_of: a beam hit within this fraction of the spacing from a heard neighbour's
/// centre is that neighbour's body, and one farther than (1 - it) spacing is not close (robots
/// are much smaller than their spacing).
inline constexpr double kNeighbourMargin = 0.25;

/// separation_of with SeparateFrom::non_adjacent: the long reach (separation_reach) holds only
/// while no obstacle is within this fraction of the spacing; nearer one, the reach is
/// (1 - kNeighbourMargin) spacing, as for SeparateFrom::robots.
inline constexpr double kSeparationObstacleGate = 0.5;

/// Eq. (13), invariant local law, with phi_i made concrete (docs/reproduction.md #5): for each
/// sensed neighbour e = unit vector from i to j in i's frame, u_i += k_d (e . t_i), omega_i += e .
/// n_i. Drives towards the neighbour when farther than sqrt(c), away when closer, turning towards
/// it. Reads only each neighbour's `relative` position and c: no inertial information.
UnicycleCommand invariant_eq13(const Observation& robot, const LawParameters& params);

/// Eq. (14), obstacle avoidance: u_i = k_u sin alpha_o, omega_i = cos alpha_o, where alpha_o is
/// the signed angle from the heading t_i to d_o (robot -> nearest obstacle point), rad.
UnicycleCommand avoidance_eq14(double alpha_o, double k_u);

/// Signed angle from heading theta to the vector d_o, wrapped to (-pi, pi].
double alpha_o_of(const Eigen::Vector2d& d_o, double theta);

/// Wraps an angle to (-pi, pi]. Used only for reporting errors; the laws see raw angles.
double wrap_angle(double angle);

}  // namespace swarmbox
