// The cbf safety filter (controllers/avoidance.hpp) on unicycles integrated here, with a ray
// scan cast here against circles, a wall and a box: a robot driven at a wall never enters it and
// does not stall; a robot at a box corner goes round it, one held in a concave pocket follows
// its wall out; two robots driven head-on keep apart and get past each other; a robot past an
// obstacle gets its law's command back unchanged.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/avoidance.hpp"

namespace swarmbox {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int kRays = 36;
constexpr double kRange = 3.0;

struct Pose {
  double x, y, theta;
};
struct Circle {
  double x, y, r;
};

/// 36 beams over the full circle, as the default sensor.
std::vector<double> beam_angles() {
  std::vector<double> a;
  for (int k = 0; k < kRays; ++k) a.push_back(2.0 * pi * k / kRays);
  return a;
}

/// Range along a world direction from (x, y) to the circle, or inf.
double hit_circle(double x, double y, double dx, double dy, const Circle& c) {
  const double fx = x - c.x, fy = y - c.y;
  const double b = fx * dx + fy * dy, cc = fx * fx + fy * fy - c.r * c.r;
  const double disc = b * b - cc;
  if (disc < 0.0) return inf;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : inf;
}

/// The scan of robot `me` among circles and, if wall_x is finite, the wall x >= wall_x.
std::vector<double> scan(const Pose& me, const std::vector<Circle>& circles, double wall_x) {
  std::vector<double> ranges;
  for (const double a : beam_angles()) {
    const double dx = std::cos(me.theta + a), dy = std::sin(me.theta + a);
    double best = inf;
    for (const Circle& c : circles) best = std::min(best, hit_circle(me.x, me.y, dx, dy, c));
    if (std::isfinite(wall_x) && dx > 1e-12) best = std::min(best, (wall_x - me.x) / dx);
    ranges.push_back(best <= kRange ? best : inf);
  }
  return ranges;
}

/// Range along a world direction from (x, y) to the axis-aligned box [x0, x1] x [y0, y1], or inf.
double hit_box(double x, double y, double dx, double dy, double x0, double y0, double x1,
               double y1) {
  double t0 = -inf, t1 = inf;
  const double o[2] = {x, y}, d[2] = {dx, dy}, lo[2] = {x0, y0}, hi[2] = {x1, y1};
  for (int a = 0; a < 2; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return inf;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 && t0 >= 0.0 ? t0 : inf;
}

/// The scan of robot `me` near the box [0, 2] x [0, 2].
std::vector<double> scan_box(const Pose& me) {
  std::vector<double> ranges;
  for (const double a : beam_angles()) {
    const double r =
        hit_box(me.x, me.y, std::cos(me.theta + a), std::sin(me.theta + a), 0.0, 0.0, 2.0, 2.0);
    ranges.push_back(r <= kRange ? r : inf);
  }
  return ranges;
}

/// How far (x, y) is from the box [0, 2] x [0, 2] (0 inside).
double box_distance(double x, double y) {
  return std::hypot(std::max({0.0, -x, x - 2.0}), std::max({0.0, -y, y - 2.0}));
}

void step(Pose& p, const UnicycleCommand& c, double dt) {
  p.x += c.u * std::cos(p.theta) * dt;
  p.y += c.u * std::sin(p.theta) * dt;
  p.theta += c.omega * dt;
}

SafetyFilterParameters params() {
  SafetyFilterParameters p;
  p.radius = 0.2;
  p.clearance = 0.1;
  return p;
}

TEST(SafetyFilter, NothingScannedLeavesTheCommandAlone) {
  const std::vector<double> ranges(kRays, inf);
  AvoidanceState state;
  bool active = true;
  const UnicycleCommand c =
      safety_filter({0.7, -0.3}, ranges, beam_angles(), params(), 0.01, state, &active);
  EXPECT_FALSE(active);
  EXPECT_EQ(c.u, 0.7);
  EXPECT_EQ(c.omega, -0.3);
}

TEST(SafetyFilter, RobotDrivenAtAWallNeverEntersItAndSlidesAlong) {
  // The law asks 0.5 m/s straight at the wall x = 3, nearly square on.
  const double wall = 3.0;
  Pose p{0.0, 0.0, 0.02};
  AvoidanceState state;
  double closest = inf;
  for (int k = 0; k < 4000; ++k) {                                  // 40 s
    const UnicycleCommand reference{0.5, -0.5 * (p.theta - 0.02)};  // keep heading 0.02
    const auto ranges = scan(p, {}, wall);
    step(p, safety_filter(reference, ranges, beam_angles(), params(), 0.01, state), 0.01);
    closest = std::min(closest, wall - p.x);
  }
  const SafetyFilterParameters q = params();
  EXPECT_GE(closest, q.radius + 0.5 * q.clearance) << "the body came within the clearance";
  EXPECT_GT(std::abs(p.y), 5.0) << "the robot stalled in front of the wall";
}

TEST(SafetyFilter, RobotHeldAtTheBarrierBesideAWallStillSlidesAlongIt) {
  // The robot starts at the barrier (h = 0) beside the wall x = 3 on its right, heading along it
  // with the law turning it gently into the wall: the hit is abeam. The speed bound must take
  // the turn the held command really makes, not the filter's largest, or it counts the abeam hit
  // as ahead and leaves no speed at h = 0 (the stall seen on fig3-course, docs/avoidance.md).
  const SafetyFilterParameters q = params();
  const double wall = 3.0;
  Pose p{wall - q.radius - q.clearance, 0.0, pi / 2.0};
  AvoidanceState state;
  double closest = inf;
  for (int k = 0; k < 1000; ++k) {                                             // 10 s
    const UnicycleCommand reference{0.5, -0.4 * (p.theta - pi / 2.0) - 0.05};  // into the wall
    step(p, safety_filter(reference, scan(p, {}, wall), beam_angles(), q, 0.01, state), 0.01);
    closest = std::min(closest, wall - p.x);
  }
  EXPECT_GE(closest, q.radius + 0.5 * q.clearance) << "the body came within the clearance";
  // It slides, slowly: each beam's hit is a still point, and the beam 10 degrees ahead of abeam
  // bounds u to about decay * 0.005 m / cos(80 deg) = 0.05 m/s this close to the wall (measured
  // 0.53 m in the 10 s; with the worst-case sweep it did not move at all, 2e-14 m).
  EXPECT_GT(p.y, 0.3) << "the robot stalled at the barrier beside the wall";
}

TEST(SafetyFilter, RobotAtTheBarrierByAConvexCornerGoesRoundIt) {
  // The robot is at the barrier beside the left face of the box [0, 2]^2, 0.1 m below its
  // lower-left corner, heading 45 deg; its law drives it along heading 0, past the box's bottom
  // face 0.1 m away, i.e. into the box. The nearest beam hits the left face abeam, but the one
  // that holds u at 0 looks at the corner ahead: the filter must turn away from that one. Turned
  // along the nearest (abeam) hit, it crept up the left face at a fraction of the law's speed
  // (1.46 m in 10 s, x stuck at -0.3); turned along the blocking one, it goes round the box
  // (3.6 m, over its top face).
  const SafetyFilterParameters q = params();
  Pose p{-(q.radius + q.clearance), -0.1, pi / 4.0};
  const Pose start = p;
  AvoidanceState state;
  double closest = inf, path = 0.0;
  for (int k = 0; k < 1000; ++k) {  // 10 s
    const UnicycleCommand reference{0.5, std::remainder(0.0 - p.theta, 2.0 * pi)};
    const UnicycleCommand c = safety_filter(reference, scan_box(p), beam_angles(), q, 0.01, state);
    step(p, c, 0.01);
    path += std::abs(c.u) * 0.01;
    closest = std::min(closest, box_distance(p.x, p.y));
  }
  EXPECT_GE(closest, q.radius + 0.5 * q.clearance) << "the body came within the clearance";
  EXPECT_GT(std::hypot(p.x - start.x, p.y - start.y), 2.5) << "held at the corner";
  EXPECT_GT(path, 2.5) << "held at the corner";
  EXPECT_GT(p.x, 1.0) << "did not get round the corner";
}

/// A cup open towards -x: a back wall at x = 2 and side walls at y = +-1 from x = 1, each a row
/// of circles of radius 0.2 a quarter metre apart (they overlap: no gap to pass).
std::vector<Circle> cup() {
  std::vector<Circle> c;
  for (int i = 0; i <= 8; ++i) c.push_back({2.0, -1.0 + 0.25 * i, 0.2});
  for (int i = 0; i < 5; ++i) {
    c.push_back({1.0 + 0.25 * i, 1.0, 0.2});
    c.push_back({1.0 + 0.25 * i, -1.0, 0.2});
  }
  return c;
}

/// Drives a robot from `start` among `walls` for `seconds` with a law steering it at the goal
/// (gx, gy) through the filter; returns the end pose and the closest approach to a wall, and in
/// `turned`, when given, the most the heading got from its start, rad.
Pose drive_at_goal(const SafetyFilterParameters& q, const std::vector<Circle>& walls, Pose start,
                   double gx, double gy, double seconds, double& closest,
                   double* turned = nullptr) {
  Pose p = start;
  AvoidanceState state;
  closest = inf;
  for (int k = 0; k < static_cast<int>(seconds / 0.01); ++k) {
    const double e = std::remainder(std::atan2(gy - p.y, gx - p.x) - p.theta, 2.0 * pi);
    const UnicycleCommand reference{0.5 * std::max(0.0, std::cos(e)), 3.0 * e};
    step(p, safety_filter(reference, scan(p, walls, inf), beam_angles(), q, 0.01, state), 0.01);
    for (const Circle& c : walls)
      closest = std::min(closest, std::hypot(p.x - c.x, p.y - c.y) - c.r);
    if (turned) *turned = std::max(*turned, std::abs(p.theta - start.theta));
  }
  return p;
}

/// Drives a robot from (0, y0) heading theta0 for 60 s with a law steering it at the goal
/// (5, 0) behind the cup's back wall; returns the end pose and the closest approach.
Pose drive_at_goal_behind_cup(const SafetyFilterParameters& q, double y0, double theta0,
                              double& closest) {
  return drive_at_goal(q, cup(), {0.0, y0, theta0}, 5.0, 0.0, 60.0, closest);
}

TEST(SafetyFilter, RobotHeldInAConcavePocketFollowsItsWallOutAndGoesRound) {
  // The law drives the robot into a cup at the goal behind its back wall: the filter alone
  // holds it in a corner of the cup for good (an equilibrium of the filter on the barrier, where
  // the law's direction points into the surface), with the boundary following it follows the
  // cup's wall out, round the outside, and leaves once the way to the goal is clear.
  SafetyFilterParameters alone = params();
  alone.follow_after = 0.0;
  const SafetyFilterParameters q = params();
  for (const auto& [y0, theta0] : {std::pair{0.0, 0.0}, {0.05, 0.0}, {0.0, 0.1}, {0.3, 0.3}}) {
    double closest = inf;
    const Pose held = drive_at_goal_behind_cup(alone, y0, theta0, closest);
    EXPECT_LT(held.x, 2.0) << "the filter alone got out of the cup from y0 " << y0;
    const Pose out = drive_at_goal_behind_cup(q, y0, theta0, closest);
    EXPECT_GE(closest, q.radius + 0.5 * q.clearance) << "the body came within the clearance";
    EXPECT_LT(std::hypot(out.x - 5.0, out.y), 0.1) << "held in the cup from y0 " << y0;
  }
}

/// fig3-course seed 3031's pocket (docs/reproduction.md #13): two circles and, between them on
/// the law's side, a small obstacle (the course's 0.53 x 0.44 m box, as a circle); the law
/// steers the robot at a goal 28 m away along 45 deg, past the small one. Drives the robot from
/// inside the pocket for `seconds`.
Pose drive_out_of_pocket(const SafetyFilterParameters& q, double seconds, double& closest,
                         double* turned = nullptr) {
  const std::vector<Circle> walls = {{7.45, 6.15, 1.16}, {6.10, 9.32, 1.22}, {7.95, 8.11, 0.3}};
  return drive_at_goal(q, walls, {7.2, 7.7, 0.0}, 27.0, 27.5, seconds, closest, turned);
}

TEST(SafetyFilter, RobotCirclingInAPocketFollowsTheOtherWayOut) {
  // Following the pocket's walls on one side takes the robot round and round inside it (the
  // small obstacle's surface and the circles' take turns as the nearest hit): before the rule,
  // 5.9 turns in the following's 20 s, still inside. After a full turn on one side it follows
  // the other way, and leaves the pocket round the lower circle.
  const SafetyFilterParameters q = params();
  double closest = inf, turned = 0.0;
  const Pose at20 = drive_out_of_pocket(q, 20.0, closest, &turned);
  EXPECT_GE(closest, q.radius + 0.5 * q.clearance) << "the body came within the clearance";
  EXPECT_LT(turned, 2.0 * 2.0 * pi) << "circled in the pocket";
  EXPECT_GT(std::hypot(at20.x - 7.2, at20.y - 7.7), 1.5) << "still in the pocket at 20 s";
  const Pose end = drive_out_of_pocket(q, 90.0, closest);
  EXPECT_LT(std::hypot(end.x - 27.0, end.y - 27.5), 0.1) << "did not reach the goal";
}

/// A robot of the bounded law (11) whose velocity target points to its left, (0, 0.3) m/s in
/// the world, with a circle front-left of it at bearing 0.35 rad (ring12-course seed 1011, robot
/// 11): u = v.t, omega = 2 atan2(v.n, v.t), through the filter for 20 s. Returns the final pose.
Pose pivot_towards_gap(const SafetyFilterParameters& q, double& closest) {
  const double margin = 0.32, r = 0.5;
  const double d = q.radius + q.clearance + margin + r;
  const Circle c{d * std::cos(0.35), d * std::sin(0.35), r};
  Pose p{0.0, 0.0, 0.0};
  AvoidanceState state;
  for (int k = 0; k < 2000; ++k) {
    const double vt = 0.3 * std::sin(p.theta), vn = 0.3 * std::cos(p.theta);
    const UnicycleCommand reference{vt, 2.0 * std::atan2(vn, vt)};
    const auto ranges = scan(p, {c}, inf);
    step(p, safety_filter(reference, ranges, beam_angles(), q, 0.01, state), 0.01);
    closest = std::min(closest, std::hypot(p.x - c.x, p.y - c.y) - c.r);
  }
  return p;
}

TEST(SafetyFilter, LawTurningOnTheSpotTowardsAHitBesideItsWayPivotsAndGoes) {
  // The law turns the robot left on the spot, towards the side of the hit (its way lies past
  // it). Without the pivot the turn rule turns it right whenever its u is positive and the law
  // turns it back: it chatters on the spot for good. With it, it turns and drives off along
  // its way, clear of the circle.
  SafetyFilterParameters no_pivot = params();
  no_pivot.pivot_max = 0.0;
  double closest = inf;
  const Pose held = pivot_towards_gap(no_pivot, closest);
  EXPECT_LT(std::hypot(held.x, held.y), 0.5) << "the old filter let the robot go";
  const SafetyFilterParameters q = params();
  closest = inf;
  const Pose gone = pivot_towards_gap(q, closest);
  EXPECT_GT(gone.y, 4.0) << "held at the circle";
  EXPECT_GE(closest, q.radius + 0.5 * q.clearance) << "the body came within the clearance";
}

TEST(SafetyFilter, TwoRobotsHeadOnKeepApartAndPass) {
  // Each one's law drives it at the other's start; each scans the other as a circle.
  Pose a{-4.0, 0.0, 0.0}, b{4.0, 0.0, pi};
  const SafetyFilterParameters q = params();
  AvoidanceState sa, sb;
  const auto towards = [](const Pose& p, double gx, double gy) {
    const double bearing = std::atan2(gy - p.y, gx - p.x);
    return UnicycleCommand{0.5, 2.0 * std::remainder(bearing - p.theta, 2.0 * pi)};
  };
  double closest = inf;
  for (int k = 0; k < 4000; ++k) {
    const auto ra = scan(a, {{b.x, b.y, q.radius}}, inf);
    const auto rb = scan(b, {{a.x, a.y, q.radius}}, inf);
    const UnicycleCommand ca = safety_filter(towards(a, 4.0, 0.0), ra, beam_angles(), q, 0.01, sa);
    const UnicycleCommand cb = safety_filter(towards(b, -4.0, 0.0), rb, beam_angles(), q, 0.01, sb);
    step(a, ca, 0.01);
    step(b, cb, 0.01);
    closest = std::min(closest, std::hypot(a.x - b.x, a.y - b.y));
  }
  EXPECT_GE(closest, 2.0 * q.radius + q.clearance) << "the robots came within the clearance";
  EXPECT_GT(a.x, 3.0) << "robot a did not get past";
  EXPECT_LT(b.x, -3.0) << "robot b did not get past";
}

TEST(SafetyFilter, RobotPastAnObstacleGetsItsLawBack) {
  // A circle on the line to the goal: the filter acts near it, then hands back the law.
  const Circle obstacle{4.0, 0.0, 0.8};
  Pose p{0.0, 0.0, 0.0};
  AvoidanceState state;
  bool was_active = false, active = false;
  double closest = inf;
  UnicycleCommand reference, command;
  for (int k = 0; k < 4000; ++k) {
    reference = {0.5, 2.0 * std::remainder(0.0 - p.theta, 2.0 * pi)};  // heading 0, along y = 0
    command = safety_filter(reference, scan(p, {obstacle}, inf), beam_angles(), params(), 0.01,
                            state, &active);
    was_active = was_active || active;
    step(p, command, 0.01);
    closest = std::min(closest, std::hypot(p.x - obstacle.x, p.y - obstacle.y) - obstacle.r);
  }
  EXPECT_TRUE(was_active);
  EXPECT_GE(closest, params().radius + 0.5 * params().clearance);
  EXPECT_GT(p.x, 15.0);
  EXPECT_FALSE(active) << "still avoiding after the obstacle";
  EXPECT_EQ(command.u, reference.u);
  EXPECT_EQ(command.omega, reference.omega);
  EXPECT_EQ(state.side, 0);
}

TEST(Occlusion, AnObstacleOnTheLineOfSightOccludesTheNeighbour) {
  // The robot at the origin heading +y; its neighbour 2.8 m away along world +x (own-frame
  // bearing -pi/2), a circle of radius 0.5 halfway between.
  const Pose me{0.0, 0.0, pi / 2.0};
  const double bearing = -pi / 2.0, distance = 2.8, body = 0.2;
  const std::vector<double> blocked = scan(me, {{1.4, 0.0, 0.5}}, inf);
  EXPECT_TRUE(occluded(blocked, beam_angles(), bearing, distance, body));
  // Moved off the line of sight by 1.2 m, the circle no longer hides the neighbour.
  const std::vector<double> aside = scan(me, {{1.4, 1.2, 0.5}}, inf);
  EXPECT_FALSE(occluded(aside, beam_angles(), bearing, distance, body));
  // The neighbour's own body in the beam (a circle of its radius at its place) is no occlusion.
  const std::vector<double> itself = scan(me, {{2.8, 0.0, body}}, inf);
  EXPECT_FALSE(occluded(itself, beam_angles(), bearing, distance, body));
  // An obstacle behind the neighbour is none either, nor an empty scan.
  const std::vector<double> behind = scan(me, {{3.5, 0.0, 0.3}}, inf);
  EXPECT_FALSE(occluded(behind, beam_angles(), bearing, distance, body));
  EXPECT_FALSE(occluded(std::vector<double>(kRays, inf), beam_angles(), bearing, distance, body));
  // The bearing is compared on the circle: -pi/2 and 3 pi/2 are the same beam.
  EXPECT_TRUE(occluded(blocked, beam_angles(), 1.5 * pi, distance, body));
}

TEST(Escape, SlowInAvoidanceForTheDelayEscapesUntilClear) {
  EscapeParameters params;
  params.after = 2.0;
  params.stall_speed = 0.1;
  params.leave_after = 1.0;
  const double dt = 0.01;
  EscapeState state;
  // Slow but not in avoidance (held by its formation): no escape however long.
  for (int k = 0; k < 1000; ++k) ASSERT_FALSE(update_escape(state, false, 0.0, params, dt));
  // In avoidance but moving: no escape.
  for (int k = 0; k < 1000; ++k) ASSERT_FALSE(update_escape(state, true, 0.3, params, dt));
  // Stalled in avoidance: escapes after 2 s, not before; a burst of speed restarts the count.
  int steps = 0;
  while (!update_escape(state, true, 0.02, params, dt)) {
    if (++steps == 150) update_escape(state, true, 0.5, params, dt);  // restarts the count
    ASSERT_LT(steps, 1000);
  }
  EXPECT_NEAR(steps * dt, 1.5 + 2.0, 0.05);
  // Escaping while the filter is active, whatever the speed.
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(update_escape(state, true, 0.5, params, dt));
  // Leaves once the filter has been inactive for 1 s in a row.
  steps = 0;
  while (update_escape(state, false, 0.5, params, dt)) ASSERT_LT(++steps, 1000);
  EXPECT_NEAR(steps * dt, 1.0, 0.02);
  // after = 0: never.
  params.after = 0.0;
  EscapeState off;
  for (int k = 0; k < 1000; ++k) ASSERT_FALSE(update_escape(off, true, 0.0, params, dt));
}

}  // namespace
}  // namespace swarmbox
