// Avoidance strategy `cbf`: a control-barrier-function safety filter on a unicycle's forward
// speed, with the blocked part of the command turned into a turn away from what blocks it.
//
// Every beam k of the robot's scan that hits something (an obstacle, a wall, another robot) at
// range r_k and bearing a_k (from the heading, in the robot's own frame) gives a barrier
//     h_k = r_k - (radius + clearance),
// which is >= 0 while the body keeps `clearance` from the hit point. For a still point,
// dh_k/dt = -u cos a_k: the turn rate omega does not enter (a round body turning in place touches
// nothing), so the barrier condition dh_k/dt >= -gamma h_k of a control barrier function (Ames,
// Xu, Grizzle and Tabuada, "Control barrier function based quadratic programs for safety critical
// systems", IEEE TAC 2017) is the bound u cos a_k <= gamma h_k, and the quadratic programme
// "closest u to the law's under every bound" is a clamp of u to an interval that always holds 0
// while every h_k >= 0. A robot treats another as a still point; both filter, so the pair's
// barrier decays at most at 2 gamma.
//
// A pure filter stalls where the law drives straight at a surface (the known deadlock of CBF
// quadratic programmes). Here the speed the law drives at the nearest hit with, from nothing
// `influence` beyond the barrier to all of it at the barrier (and at least the speed the clamp
// took away), is turned into a turn rate speed / look_ahead away from the hit, on top of the law's
// own: the robot steers along the surface and slides round it (the modulation idea of
// Khansari-Zadeh and Billard, "A dynamical system approach to realtime obstacle avoidance",
// Autonomous Robots 2012, applied to the heading). The side is away from the hit when it is off
// to one side, else the way the law turns, else right, and is kept while anything is within
// `influence` (AvoidanceState): two robots meeting head-on both turn right and pass. A law that
// turns on the spot (slower than follow_stall) towards the side of a hit beside its way is let
// turn (a pivot: turning closes on nothing), so the two do not chatter against each other. A
// robot held at a surface follows it until the law's way is clear (boundary following); a
// following that has turned it a full turn on one side (circling in a pocket) goes on the other
// way, and after one that lasted follow_max the next one goes the other way (docs/avoidance.md).
//
// Allocation-free and a function of the robot's own-frame scan only, so it is the same in every
// world frame and works for local-frame laws.
#pragma once

#include <span>

#include "controllers/controller.hpp"

namespace swarmbox {

struct SafetyFilterParameters {
  double radius = 0.2;      ///< robot body radius (circumradius of a polygon footprint), m
  double clearance = 0.1;   ///< m kept between the body and any scanned point
  double look_ahead = 0.2;  ///< steering arm, m (> 0): a blocked speed v turns at v / look_ahead
  double decay = 2.0;       ///< gamma, 1/s
  double influence = 1.0;   ///< m of barrier margin within which the robot starts to turn away
  /// s a robot may be held at a surface (within `influence`, slower than follow_stall, its law's
  /// direction blocked) before it follows the surface; 0 = never.
  double follow_after = 1.0;
  double follow_stall = 0.1;   ///< m/s
  double follow_speed = 0.25;  ///< m/s, the least speed asked while following
  double follow_margin = 0.3;  ///< m of barrier margin kept while following
  double follow_max = 20.0;    ///< s at most in one following
  /// rad/s: a law slower than follow_stall turning at least this fast towards the side of the
  /// hit beside its way turns unhindered (a pivot on the spot; turning closes on nothing)
  double pivot_turn = 0.5;
  double pivot_max = 5.0;  ///< s at most in one pivot; 0 = never pivot
};

/// Per-robot memory of the filter: the side it turns to (+1 left, -1 right, 0 none yet), the
/// boundary following and the pivot.
struct AvoidanceState {
  int side = 0;
  bool following = false;    ///< following a surface (SafetyFilterParameters::follow_after)
  double held = 0.0;         ///< s held by the barriers so far
  double follow_time = 0.0;  ///< s in this following
  int follow_side = 0;       ///< the side it follows on
  double follow_turn = 0.0;  ///< rad turned in this following on this side
  int next_side = 0;         ///< the side for the next following (after one that went nowhere)
  int pivot = 0;             ///< turning on the spot the law's way (+1 left, -1 right, 0 not)
  double pivot_time = 0.0;   ///< s in this pivot
};

/// The filtered command, to be held for `dt`, s. `ranges` / `ray_angles` are the robot's scan in
/// its own frame (Observation::ranges, ray_angles; +infinity = no hit). `active`, when given, is
/// set to whether the robot is in avoidance: the command was changed, or something is within
/// `influence` of the barrier (a sampled robot then holds the filtered command for the period).
UnicycleCommand safety_filter(const UnicycleCommand& reference, std::span<const double> ranges,
                              std::span<const double> ray_angles,
                              const SafetyFilterParameters& params, double dt,
                              AvoidanceState& state, bool* active = nullptr);

/// Whether the robot's scan says its line of sight to a neighbour at own-frame `bearing`, rad,
/// and `distance`, m, is blocked: the beam nearest that bearing hits something more than
/// `body` (the neighbour's radius) + `margin` nearer than the neighbour. A neighbour beyond the
/// last hit of that beam, or beyond the scan's reach (an infinite range), is not occluded: the
/// scan cannot tell. `ray_angles` must be sorted (the sensor's beams are).
bool occluded(std::span<const double> ranges, std::span<const double> ray_angles, double bearing,
              double distance, double body, double margin = 0.1);

/// Deadlock escape of strategy cbf (per robot): a robot in avoidance that stays slower than
/// `stall_speed` for `after` s escapes; it leaves once nothing has been within the filter's
/// `influence` for `leave_after` s (the way along its travel is clear).
struct EscapeParameters {
  double after = 2.0;        ///< s slow in avoidance before escaping; 0 = never
  double stall_speed = 0.1;  ///< m/s
  double leave_after = 1.0;  ///< s out of avoidance before leaving the escape
};

struct EscapeState {
  double slow = 0.0;   ///< s in avoidance below stall_speed
  double clear = 0.0;  ///< s out of avoidance while escaping
  bool escaping = false;
};

/// Advances one control period of `dt`, s: `avoiding` is whether the filter was active last
/// period, `speed` the robot's forward speed, m/s. Returns whether the robot escapes this period.
bool update_escape(EscapeState& state, bool avoiding, double speed, const EscapeParameters& params,
                   double dt);

}  // namespace swarmbox
