#include "controllers/avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace swarmbox {

namespace {
/// rad: a hit more than this off the direction of motion lies to one side of it (the turn rule
/// turns away from it; a pivot turns towards it and ends once it has passed this far the other
/// way); within it the hit is square on.
constexpr double kOffToOneSide = 0.15;
}  // namespace

UnicycleCommand safety_filter(const UnicycleCommand& reference, std::span<const double> ranges,
                              std::span<const double> ray_angles,
                              const SafetyFilterParameters& params, double dt,
                              AvoidanceState& state, bool* active) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double d_s = params.radius + params.clearance;
  const std::size_t beams = std::min(ranges.size(), ray_angles.size());
  // The interval [u_min, u_max] of forward speeds every barrier allows: u cos(a_k) <= decay * h_k
  // for a hit at range r_k, bearing a_k (the barrier h_k = r_k - d_s of the centre; d/dt r_k =
  // -u cos a_k). Held for a period dt, the command turns the heading by up to `sweep` = |omega|
  // dt: each bound takes the worst bearing of that sweep (a turning robot cannot carry u round
  // onto a hit).
  double nearest_h = inf, nearest_a = 0.0;  // the nearest hit (smallest barrier), its bearing
  double limit_a = 0.0, limit_b = 0.0;      // the bearings of the hits that set u_max, u_min
  const auto speed_bounds = [&](double sweep, double& u_min, double& u_max) {
    u_max = inf;
    u_min = -inf;
    for (std::size_t k = 0; k < beams; ++k) {
      const double r = ranges[k];
      if (!std::isfinite(r)) continue;
      const double a = std::abs(std::remainder(ray_angles[k], 2.0 * std::numbers::pi));
      const double h = r - d_s;
      const double ahead = std::cos(std::max(0.0, a - sweep));  // most of u along the hit
      const double behind = -std::cos(std::max(0.0, std::numbers::pi - a - sweep));  // least
      if (h < nearest_h) {
        nearest_h = h;
        nearest_a = ray_angles[k];
      }
      if (ahead > 1e-9 && params.decay * h / ahead < u_max) {
        u_max = params.decay * h / ahead;
        limit_a = ray_angles[k];
      }
      if (behind < -1e-9 && params.decay * h / behind > u_min) {
        u_min = params.decay * h / behind;
        limit_b = ray_angles[k];
      }
    }
  };
  // First with the largest turn the command may end with (the law's, or the filter's own below,
  // at most 1.5 pi / look_ahead), to tell how much of the law's speed is blocked.
  double u_min = -inf, u_max = inf;
  speed_bounds(std::max(std::abs(reference.omega), 1.5 * std::numbers::pi / params.look_ahead) * dt,
               u_min, u_max);
  if (!std::isfinite(nearest_h)) {
    state.side = 0;
    state.pivot = 0;
    state.next_side = 0;
    if (active) *active = false;
    return reference;
  }
  UnicycleCommand out = reference;
  // The speed closest to the law's within [u_min, u_max] (inside the margin the interval may be
  // empty: then stand still, which closes on nothing).
  out.u = u_min <= u_max ? std::clamp(reference.u, u_min, u_max) : 0.0;
  const double blocked = std::abs(reference.u - out.u);
  // The nearest hit's bearing from the direction the law drives in, and how fast the law drives
  // at it (the part of u along it).
  const double motion = reference.u >= 0.0 ? 0.0 : std::numbers::pi;
  // When the law's speed is blocked, the hit that blocks it (at a corner it need not be the
  // nearest: the nearest beam may lie abeam while the next one ahead holds u at 0).
  const double turn_a = blocked > 0.0 ? (reference.u >= 0.0 ? limit_a : limit_b) : nearest_a;
  const double beta = std::remainder(turn_a - motion, 2.0 * std::numbers::pi);
  const double approach = std::max(0.0, std::abs(reference.u) * std::cos(beta));
  const double w = std::clamp(1.0 - nearest_h / params.influence, 0.0, 1.0);
  // Pivot (the law turning on the spot): while the law's speed is small, turning closes on
  // nothing, and a law that turns towards the side of a hit beside its way (to a gap past it)
  // is let turn. Without this the turn rule below turns it away once its u is positive and the
  // law turns it back: a chatter at u ~ 0 every period (ring12-course seed 1011). The pivot is
  // kept while the law turns that way at least pivot_turn, until the hit has passed to the other
  // side of the heading, the law's speed is blocked, nothing is within `influence`, or
  // pivot_max s; the speed stays bounded by the barriers throughout.
  if (state.pivot != 0) {
    state.pivot_time += dt;
    if (w <= 0.0 || reference.omega * state.pivot < params.pivot_turn ||
        beta * state.pivot < -kOffToOneSide || blocked > 0.0 ||
        state.pivot_time >= params.pivot_max)
      state.pivot = 0;
  }
  if (params.pivot_max > 0.0 && state.pivot == 0 && w > 0.0 && approach > 0.0 && blocked <= 0.0 &&
      std::abs(reference.u) < params.follow_stall &&
      std::abs(reference.omega) > params.pivot_turn && std::abs(beta) > kOffToOneSide &&
      beta * reference.omega > 0.0) {
    state.pivot = reference.omega > 0.0 ? 1 : -1;
    state.pivot_time = 0.0;
  }
  // In a pivot the law's turn stands (its speed was clamped above).
  if (state.pivot == 0 && w > 0.0 && (approach > 0.0 || blocked > 0.0)) {
    // Away from the hit when it is off to one side; square on, the side kept from before, else
    // the way the law turns, else right.
    if (std::abs(beta) > kOffToOneSide)
      state.side = beta > 0.0 ? -1 : 1;
    else if (state.side == 0)
      state.side = std::abs(reference.omega) > 0.05 ? (reference.omega > 0.0 ? 1 : -1) : -1;
    // Boundary following: turn until the hit is abeam (beta = -side pi/2), blended with the
    // law's turn by how deep in the band the robot is; the law may always turn away faster.
    const double follow = (beta + state.side * std::numbers::pi / 2.0) / params.look_ahead;
    const double blend = (1.0 - w) * reference.omega + w * follow;
    out.omega =
        state.side < 0 ? std::min(reference.omega, blend) : std::max(reference.omega, blend);
  } else if (nearest_h >= params.influence && !state.following) {
    state.side = 0;  // out of every band: the next surface chooses afresh
    state.next_side = 0;
  }
  double want_u = reference.u;  // the speed the command asks before the barriers
  if (params.follow_after > 0.0) {
    // Boundary following with a leave condition (the Bug algorithms' rule). A CBF filter has
    // equilibria of its own on the barrier, where the law's direction points into what the
    // robot scans (Reis, Aguiar and Tabuada 2021): the law turns the robot at the surface, the
    // filter keeps it off, and the robot sits there, slow, while its group moves on (in a
    // concave pocket between two obstacles, or at one obstacle its neighbours lie behind). A
    // robot that has been so held for follow_after s (in the band, slower than follow_stall,
    // the law's direction blocked) follows the surface on its side at follow_speed, the
    // nearest hit abeam, until the law's direction is clear again. The law's direction is the
    // way it moves the look-ahead point, atan2(look_ahead omega, u) in the robot's own frame;
    // it is blocked while a hit within `influence` of the barrier lies within 45 degrees of it.
    const double law_speed = std::hypot(reference.u, params.look_ahead * reference.omega);
    const double law_dir = std::atan2(params.look_ahead * reference.omega, reference.u);
    bool way_blocked = false;  // a law at rest asks for no way
    for (std::size_t k = 0; k < beams && law_speed >= params.follow_stall && !way_blocked; ++k)
      way_blocked = std::isfinite(ranges[k]) && ranges[k] - d_s < params.influence &&
                    std::abs(std::remainder(ray_angles[k] - law_dir, 2.0 * std::numbers::pi)) <
                        std::numbers::pi / 4.0;
    const bool clear = !way_blocked;
    // The law's own speed held back to less than half by the barriers (it drives at something
    // off its direction's quarter-circle: at the barrier in a corner).
    const bool law_blocked =
        law_speed >= params.follow_stall && blocked > 0.5 * std::abs(reference.u);
    if (!state.following) {
      const bool held = w > 0.0 && (!clear || law_blocked) && std::abs(out.u) < params.follow_stall;
      state.held = held ? state.held + dt : 0.0;
      if (state.held >= params.follow_after) {
        state.following = true;
        state.held = 0.0;
        state.follow_time = 0.0;
        state.follow_side =
            state.next_side != 0 ? state.next_side : (state.side != 0 ? state.side : -1);
        state.next_side = 0;
        state.follow_turn = 0.0;
      }
    } else {
      state.follow_time += dt;
      if (clear && !law_blocked) {
        state.following = false;
      } else if (state.follow_time >= params.follow_max) {
        state.following = false;
        state.next_side = -state.follow_side;  // that way led nowhere: try the other
      }
    }
    if (state.following) {
      // Keep the nearest hit abeam on the side away from the turn, a little behind abeam when
      // nearer than follow_margin (so the robot opens the gap), ahead of it when farther.
      const double margin = params.follow_margin;
      const double offset = std::clamp(0.5 * (margin - nearest_h) / margin, -0.5, 0.5);
      const double bearing = std::remainder(nearest_a, 2.0 * std::numbers::pi);
      const double turn_max = 1.5 * std::numbers::pi / params.look_ahead;
      state.side = state.follow_side;
      out.omega =
          std::clamp((bearing + state.side * (std::numbers::pi / 2.0 + offset)) / params.look_ahead,
                     -turn_max, turn_max);
      want_u = std::max(reference.u, params.follow_speed);
      // A full turn on one side without the way clearing: it is circling in a pocket (or round
      // a small obstacle); follow the other way.
      state.follow_turn += out.omega * dt;
      if (std::abs(state.follow_turn) >= 2.0 * std::numbers::pi) {
        state.follow_side = -state.follow_side;
        state.follow_turn = 0.0;
      }
    }
  }
  // Then the speed again with the turn the held command really makes: a robot sliding along a
  // surface with the hit abeam turns little, and the first, worst-case sweep would count that
  // hit as ahead and leave it no speed at the barrier (a stall at h = 0).
  if (out.omega != reference.omega || out.u != reference.u || want_u != reference.u) {
    speed_bounds(std::abs(out.omega) * dt, u_min, u_max);
    out.u = u_min <= u_max ? std::clamp(want_u, u_min, u_max) : 0.0;
  }
  const bool changed = out.u != reference.u || out.omega != reference.omega;
  // Within `influence` of something the robot is in avoidance: the control stage holds its
  // command for the period (the barrier bound holds for the command at the period's start).
  if (active) *active = changed || nearest_h < params.influence || state.following;
  return changed ? out : reference;
}

bool occluded(std::span<const double> ranges, std::span<const double> ray_angles, double bearing,
              double distance, double body, double margin) {
  const std::size_t beams = std::min(ranges.size(), ray_angles.size());
  if (beams == 0) return false;
  // The beam whose direction is nearest the bearing (angles compared on the circle).
  std::size_t best = 0;
  double best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < beams; ++k) {
    const double gap = std::abs(std::remainder(ray_angles[k] - bearing, 2.0 * std::numbers::pi));
    if (gap < best_gap) {
      best_gap = gap;
      best = k;
    }
  }
  const double r = ranges[best];
  return std::isfinite(r) && r < distance - body - margin;
}

bool update_escape(EscapeState& state, bool avoiding, double speed, const EscapeParameters& params,
                   double dt) {
  if (params.after <= 0.0) return false;
  if (!state.escaping) {
    state.slow = avoiding && std::abs(speed) < params.stall_speed ? state.slow + dt : 0.0;
    if (state.slow >= params.after) {
      state.escaping = true;
      state.slow = 0.0;
      state.clear = 0.0;
    }
  } else {
    state.clear = avoiding ? 0.0 : state.clear + dt;
    if (state.clear >= params.leave_after) state.escaping = false;
  }
  return state.escaping;
}

}  // namespace swarmbox
