// The laws on hand-built observations: no simulator, no Box2D.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "controllers/laws.hpp"

namespace swarmbox {
namespace {

constexpr double pi = std::numbers::pi;

/// A neighbour at world position r_j with squared spacing c (inertial laws).
/// Uniform draws in [lo, hi) from a small LCG: deterministic, no <random> state.
struct UniformDraws {
  std::uint64_t state;
  double operator()(double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

NeighbourView at(Eigen::Vector2d position, double c) {
  NeighbourView view;
  view.position = position;
  view.c = c;
  view.spacing = std::sqrt(c);
  return view;
}

/// A neighbour at `relative` in the robot's own frame (the local law (13)).
NeighbourView sensed(Eigen::Vector2d relative, double c) {
  NeighbourView view;
  view.relative = relative;
  view.c = c;
  view.spacing = std::sqrt(c);
  return view;
}

Observation observe(Eigen::Vector2d position, double theta,
                    const std::vector<NeighbourView>& neighbours) {
  Observation observation;
  observation.position = position;
  observation.theta = theta;
  observation.neighbours = neighbours;
  return observation;
}

/// What the local law (13) sees: neighbours in its own frame, nothing inertial.
Observation local(const std::vector<NeighbourView>& neighbours) {
  Observation observation;
  observation.neighbours = neighbours;
  return observation;
}

TEST(BearingEq4, Atan2PointsAtTheNeighbourAndArctanIsALineDirection) {
  const Eigen::Vector2d origin(0, 0);
  EXPECT_DOUBLE_EQ(bearing_eq4(origin, {-1, 0}, Bearing::atan2), pi);
  EXPECT_DOUBLE_EQ(bearing_eq4(origin, {-1, 0}, Bearing::arctan), 0.0);  // behind = ahead
  EXPECT_DOUBLE_EQ(bearing_eq4(origin, {-1, -1}, Bearing::atan2), -3 * pi / 4);
  EXPECT_DOUBLE_EQ(bearing_eq4(origin, {-1, -1}, Bearing::arctan), pi / 4);
  EXPECT_DOUBLE_EQ(bearing_eq4(origin, {0, 2}, Bearing::arctan), pi / 2);
  EXPECT_DOUBLE_EQ(bearing_eq4(origin, {0, -2}, Bearing::arctan), -pi / 2);
  EXPECT_DOUBLE_EQ(bearing_eq4(origin, origin, Bearing::arctan), 0.0);  // arctan(0/0) := 0
  EXPECT_DOUBLE_EQ(bearing_eq4(origin, origin, Bearing::atan2), 0.0);
}

TEST(KdEq10, ZeroAtTheSquaredSpacingOneFarAwayVeryNegativeClose) {
  EXPECT_DOUBLE_EQ(k_d_eq10(8.0, 8.0), 0.0);
  EXPECT_NEAR(k_d_eq10(100.0, 8.0), 1.0, 1e-30);
  EXPECT_NEAR(k_d_eq10(0.0, 8.0), 1.0 - std::exp(8.0),
              1e-9);  // about -2980 (docs/reproduction.md #7)
  EXPECT_DOUBLE_EQ(k_d_eq10(0.0, 8.0, 50.0), -50.0);
  EXPECT_DOUBLE_EQ(k_d_eq10(100.0, 8.0, 0.5), 0.5);
}

TEST(PotentialsEq5Eq8, BalanceWhereTheSquaredDistanceIsC) {
  const double c = 4.0;
  const Eigen::Vector2d at_spacing(2.0, 0.0);  // ||d||^2 = c
  EXPECT_DOUBLE_EQ(attractive_potential_eq5(at_spacing), 2.0);
  EXPECT_DOUBLE_EQ(repulsive_potential_eq8(at_spacing, c), 0.5);
  EXPECT_GT(repulsive_potential_eq8({0.5, 0.0}, c), repulsive_potential_eq8({1.5, 0.0}, c));
}

TEST(RendezvousEq6, DrivesTowardsANeighbourAheadAndTurnsTowardsItsBearing) {
  const std::vector<NeighbourView> ahead{at({3.0, 0.0}, 0.0)};
  const UnicycleCommand towards = rendezvous_eq6(observe({0, 0}, 0.0, ahead), {});
  EXPECT_DOUBLE_EQ(towards.u, 3.0);  // -d . t = 3
  EXPECT_DOUBLE_EQ(towards.omega, 0.0);
  const std::vector<NeighbourView> left{at({0.0, 2.0}, 0.0)};
  const UnicycleCommand turn = rendezvous_eq6(observe({0, 0}, 0.0, left), {});
  EXPECT_DOUBLE_EQ(turn.u, 0.0);
  EXPECT_DOUBLE_EQ(turn.omega, pi / 2);  // -(0 - pi/2)
  // Two neighbours: the sums of eq. (6).
  const std::vector<NeighbourView> two{at({3.0, 0.0}, 0.0), at({0.0, 2.0}, 0.0)};
  const UnicycleCommand both = rendezvous_eq6(observe({0, 0}, 0.0, two), {});
  EXPECT_DOUBLE_EQ(both.u, 3.0);
  EXPECT_DOUBLE_EQ(both.omega, pi / 2);
}

TEST(RendezvousEq6, PrintedFormUsesTheRawUnwrappedHeading) {
  LawParameters printed;
  printed.form = AngleForm::printed;
  const std::vector<NeighbourView> ahead{at({3.0, 0.0}, 0.0)};
  const UnicycleCommand wound = rendezvous_eq6(observe({0, 0}, 2 * pi, ahead), printed);
  EXPECT_NEAR(wound.omega, -2 * pi, 1e-12);  // not wrapped to 0 (docs/reproduction.md #8)
}

TEST(RendezvousEq6, InvariantFormTurnsTheShortWayWhateverTheFrame) {
  LawParameters printed;
  printed.form = AngleForm::printed;
  const LawParameters invariant;  // the default form
  const std::vector<NeighbourView> ahead{at({3.0, 0.0}, 0.0)};
  // A whole turn of heading is the same pose: no command to unwind it.
  EXPECT_NEAR(rendezvous_eq6(observe({0, 0}, 2 * pi, ahead), invariant).omega, 0.0, 1e-12);
  // Neighbour at bearing -3 rad, robot heading 3 rad: 0.28 rad apart the short way (through pi),
  // which the printed form takes as 6 rad the long way round.
  const std::vector<NeighbourView> behind{at({std::cos(-3.0), std::sin(-3.0)}, 0.0)};
  EXPECT_NEAR(rendezvous_eq6(observe({0, 0}, 3.0, behind), printed).omega, -6.0, 1e-12);
  EXPECT_NEAR(rendezvous_eq6(observe({0, 0}, 3.0, behind), invariant).omega, 2 * pi - 6.0, 1e-12);
  // Turning the scene by any angle gives the same command.
  const std::vector<NeighbourView> two{at({3.0, 1.0}, 0.0), at({-1.0, 2.0}, 0.0)};
  const UnicycleCommand base = rendezvous_eq6(observe({0, 0}, 0.4, two), invariant);
  for (double psi : {0.5, 2.0, 2.9, 4.0, 6.0}) {
    const double c = std::cos(psi), s = std::sin(psi);
    std::vector<NeighbourView> turned;
    for (const NeighbourView& n : two)
      turned.push_back(at(
          {c * n.position.x() - s * n.position.y(), s * n.position.x() + c * n.position.y()}, 0.0));
    const UnicycleCommand t = rendezvous_eq6(observe({0, 0}, 0.4 + psi, turned), invariant);
    EXPECT_NEAR(t.omega, base.omega, 1e-12) << "psi = " << psi;
    EXPECT_NEAR(t.u, base.u, 1e-12) << "psi = " << psi;
  }
}

TEST(FormationEq9, RestsAtTheSpacingAndRepelsWhenTooClose) {
  const double c = 4.0;
  const std::vector<NeighbourView> at_spacing{at({2.0, 0.0}, c)};
  const UnicycleCommand rest = formation_eq9(observe({0, 0}, 0.3, at_spacing), {});
  EXPECT_NEAR(rest.u, 0.0, 1e-12);
  EXPECT_NEAR(rest.omega, -0.3, 1e-12);  // k_d = 0: heading consensus to 0
  const std::vector<NeighbourView> close{at({1.0, 0.0}, c)};
  EXPECT_LT(formation_eq9(observe({0, 0}, 0.0, close), {}).u, 0.0);  // backs away
  const std::vector<NeighbourView> far{at({5.0, 0.0}, c)};
  EXPECT_GT(formation_eq9(observe({0, 0}, 0.0, far), {}).u, 0.0);
}

TEST(FormationTravelEq11, CorrectedSignSteersToThetaDAndPrintedToMinusThetaD) {
  const double c = 8.0;
  const std::vector<NeighbourView> at_spacing{at({std::sqrt(c), 0.0}, c)};
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = pi / 4;
  const UnicycleCommand corrected = formation_travel_eq11(observe({0, 0}, 0.0, at_spacing), params);
  EXPECT_NEAR(corrected.u, 0.5, 1e-12);
  EXPECT_NEAR(corrected.omega, pi / 4, 1e-12);  // -(0) + (1 - 0) pi/4
  params.theta_d_sign = ThetaDSign::printed;
  const UnicycleCommand printed = formation_travel_eq11(observe({0, 0}, 0.0, at_spacing), params);
  EXPECT_NEAR(printed.omega, -pi / 4, 1e-12);  // (k_d - 1) theta_d
  // At theta = theta_d the corrected law is at rest in heading.
  params.theta_d_sign = ThetaDSign::corrected;
  EXPECT_NEAR(formation_travel_eq11(observe({0, 0}, pi / 4, at_spacing), params).omega, 0.0, 1e-12);
}

/// `o` and its neighbours' positions turned by alpha about the origin (theta + alpha).
Observation turned(const Observation& o, std::vector<NeighbourView>& views, double alpha) {
  const Eigen::Rotation2Dd rotation(alpha);
  Observation t = o;
  t.position = rotation * o.position;
  t.theta = o.theta + alpha;
  for (NeighbourView& v : views) v.position = rotation * v.position;
  t.neighbours = views;
  return t;
}

TEST(FormationTravelEq11, GivenHeadingCosineAndSineGiveTheSameCommandAsTheta) {
  // Observation::cos_theta / sin_theta (given by the kinematic backend) stand for theta's own.
  const std::vector<NeighbourView> two = {at({0.4, 0.3}, 0.25), at({-0.2, 0.5}, 0.25)};
  for (const AngleForm form : {AngleForm::printed, AngleForm::invariant, AngleForm::bounded}) {
    LawParameters params;
    params.form = form;
    params.u_d = 0.3;
    params.theta_d = 0.4;
    Observation o = observe({0.1, -0.1}, 2.3, two);
    const UnicycleCommand computed = formation_travel_eq11(o, params);
    o.cos_theta = std::cos(o.theta);
    o.sin_theta = std::sin(o.theta);
    const UnicycleCommand given = formation_travel_eq11(o, params);
    EXPECT_EQ(given.u, computed.u);
    EXPECT_EQ(given.omega, computed.omega);
    // And they are what the law uses: other numbers give another command.
    o.cos_theta = 1.0;
    o.sin_theta = 0.0;
    EXPECT_NE(formation_travel_eq11(o, params).u, computed.u);
  }
}

TEST(FormationTravelEq11, PrintedFormChangesWhenTheSceneTurnsInvariantFormDoesNot) {
  // docs/reproduction.md #9. The neighbour lies just short of the bearing's cut at +-pi; turning
  // the scene by 0.2 rad carries its bearing across the cut: the printed form's phi_ij drops by
  // 2 pi and omega by 2 pi k_d. In the invariant form every angle is taken from theta_d, which
  // turns too, so omega is the same.
  const double c = 4.0;
  std::vector<NeighbourView> views{at({-3.0, 0.1}, c)};
  const Observation o = observe({0, 0}, 2.0, views);
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = 1.0;
  const double k_d = k_d_eq10(9.01, c);
  for (AngleForm form : {AngleForm::printed, AngleForm::invariant}) {
    params.form = form;
    params.theta_d = 1.0;
    const UnicycleCommand before = formation_travel_eq11(o, params);
    std::vector<NeighbourView> turned_views = views;
    const Observation t = turned(o, turned_views, 0.2);
    params.theta_d = 1.2;
    const UnicycleCommand after = formation_travel_eq11(t, params);
    EXPECT_NEAR(after.u, before.u, 1e-12);  // u sees no angle
    if (form == AngleForm::printed)
      EXPECT_NEAR(after.omega - before.omega, -2 * pi * k_d, 1e-9);
    else
      EXPECT_NEAR(after.omega, before.omega, 1e-12);
  }
}

TEST(FormationTravelEq11, InvariantFormIsThePrintedAlgebraOnRelativeAngles) {
  // Away from the cut (bearing within pi of theta_d) both forms give the same command.
  const double c = 8.0;
  const std::vector<NeighbourView> views{at({1.0, 2.0}, c)};
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = pi / 4;
  params.form = AngleForm::printed;
  const UnicycleCommand printed = formation_travel_eq11(observe({0, 0}, 0.3, views), params);
  params.form = AngleForm::invariant;
  const UnicycleCommand invariant = formation_travel_eq11(observe({0, 0}, 0.3, views), params);
  EXPECT_NEAR(invariant.u, printed.u, 1e-12);
  EXPECT_NEAR(invariant.omega, printed.omega, 1e-12);
}

/// A robot standing still 0.48 rad off theta_d = 0 with its one neighbour 3 % inside the
/// spacing: a stationary equilibrium of the invariant form of (11) (docs/reproduction.md #14).
/// With k = k_d(r): u = u_d + k r cos(phi - theta) = 0 and omega = -(theta - k phi) = 0, solved
/// for phi and theta = k phi.
struct StalledRobot {
  double c = 8.0;
  double u_d = 0.5;
  double r = 0.97 * std::sqrt(8.0);
  double k = k_d_eq10(r * r, c);
  double phi = std::acos(-u_d / (k * r)) / (1.0 - k);
  double theta = k * phi;
  std::vector<NeighbourView> views{at({r * std::cos(phi), r* std::sin(phi)}, c)};
};

TEST(FormationTravelBounded, AStalledStateOfTheInvariantFormIsNoEquilibriumOfTheBoundedForm) {
  const StalledRobot s;
  ASSERT_LT(s.k, -0.5);  // a 3 % short edge already gives k_d = -0.6: the steep k_d of #13
  ASSERT_GT(std::abs(s.theta), 0.4);
  LawParameters params;
  params.u_d = s.u_d;
  params.form = AngleForm::invariant;
  const UnicycleCommand invariant =
      formation_travel_eq11(observe({0, 0}, s.theta, s.views), params);
  EXPECT_NEAR(invariant.u, 0.0, 1e-12);      // stopped
  EXPECT_NEAR(invariant.omega, 0.0, 1e-12);  // and not turning: held there
  params.form = AngleForm::bounded;
  const UnicycleCommand bounded = formation_travel_eq11(observe({0, 0}, s.theta, s.views), params);
  EXPECT_GT(bounded.u, 0.1);                 // moving on
  EXPECT_GT(std::abs(bounded.omega), 0.01);  // turning to its correction: not held either
  // Facing its target direction it moves at >= (1 - correction_bound) u_d along theta_d.
  const double target = s.theta + bounded.omega / 2;  // gain 2: one neighbour
  EXPECT_LT(std::abs(target), pi / 2);
  const UnicycleCommand facing = formation_travel_eq11(observe({0, 0}, target, s.views), params);
  EXPECT_NEAR(facing.omega, 0.0, 1e-12);
  EXPECT_GE(facing.u * std::cos(target), (1.0 - params.correction_bound) * s.u_d - 1e-12);
}

TEST(FormationTravelBounded, EveryStateHasATargetAlongThetaDAndNoStop) {
  // Random robots, neighbours and headings (any whole turn): facing its target direction
  // theta + omega / 2N, a robot moves along theta_d at >= (1 - correction_bound) u_d and at most
  // (1 + kCorrectionCap) u_d fast: the bounded form has no stationary state at all.
  const double c = 8.0;
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = 2.0;
  params.form = AngleForm::bounded;
  UniformDraws uniform{12345};
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<NeighbourView> views;
    const int n = 1 + trial % 3;
    for (int j = 0; j < n; ++j) views.push_back(at({uniform(-5, 5), uniform(-5, 5)}, c));
    const Eigen::Vector2d position(uniform(-5, 5), uniform(-5, 5));
    const double theta = uniform(-20, 20);
    const UnicycleCommand command = formation_travel_eq11(observe(position, theta, views), params);
    const double target = theta + command.omega / (2 * n);
    EXPECT_LE(std::abs(command.omega), 2 * n * pi + 1e-9);
    const UnicycleCommand facing = formation_travel_eq11(observe(position, target, views), params);
    EXPECT_NEAR(facing.omega, 0.0, 1e-9) << "trial " << trial;
    EXPECT_GE(facing.u * std::cos(target - params.theta_d),
              (1.0 - params.correction_bound) * params.u_d - 1e-9)
        << "trial " << trial;
    EXPECT_LE(facing.u, (1.0 + kCorrectionCap) * params.u_d + 1e-9) << "trial " << trial;
  }
}

TEST(FormationTravelBounded, AtTheFormationItTurnsTowardsThetaDAndMovesAtUd) {
  // Every edge at sqrt(c): no correction, so u = u_d cos(theta - theta_d) and omega pulls theta
  // to theta_d the short way, whichever whole turn theta is on (0.9 rad left or right, or off by
  // 3 rad).
  const double c = 8.0;
  const std::vector<NeighbourView> views{at({std::sqrt(c), 0.0}, c), at({0.0, std::sqrt(c)}, c)};
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = 0.7;
  params.form = AngleForm::bounded;
  for (double off : {0.9, -0.9, 3.0, -3.0}) {
    for (int turns = -2; turns <= 2; ++turns) {
      const double theta = params.theta_d + off + 2 * pi * turns;
      const UnicycleCommand command = formation_travel_eq11(observe({0, 0}, theta, views), params);
      EXPECT_NEAR(command.omega, -4.0 * off, 1e-9);  // gain 4: two neighbours
      EXPECT_NEAR(command.u, 0.5 * std::cos(off), 1e-12);
    }
  }
  const UnicycleCommand on = formation_travel_eq11(observe({0, 0}, 0.7, views), params);
  EXPECT_NEAR(on.u, 0.5, 1e-12);
  EXPECT_NEAR(on.omega, 0.0, 1e-12);
}

TEST(FormationTravelBounded, TheCommandDoesNotChangeWhenTheSceneTurns) {
  // Turning the scene (positions, heading and theta_d) by any psi, also by whole turns of theta,
  // presents the same command: the bounded form has no branch cut at all.
  const double c = 8.0;
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = 0.3;
  params.form = AngleForm::bounded;
  const Eigen::Vector2d r_i(0.4, -0.2);
  const std::vector<Eigen::Vector2d> r_j{{-2.0, 1.5}, {1.0, 2.6}};
  const double theta = 2.9;
  auto command_turned = [&](double psi) {
    const Eigen::Rotation2Dd turn(psi);
    std::vector<NeighbourView> views;
    for (const Eigen::Vector2d& r : r_j) views.push_back(at(turn * r, c));
    LawParameters p = params;
    p.theta_d += psi;
    return formation_travel_eq11(observe(turn * r_i, theta + psi, views), p);
  };
  const UnicycleCommand reference = command_turned(0.0);
  for (double psi = -7.0; psi < 7.0; psi += 0.25) {
    const UnicycleCommand turned = command_turned(psi);
    EXPECT_NEAR(turned.u, reference.u, 1e-12) << "psi = " << psi;
    EXPECT_NEAR(turned.omega, reference.omega, 1e-12) << "psi = " << psi;
  }
}

/// A 36-beam scan over 360 deg (beam k at k * 10 deg from the heading) that sees, at each of
/// `points` (own frame, m), a disc of radius 0.2 m, and nothing else within 3 m.
struct Scan {
  std::vector<double> angles, ranges;
  explicit Scan(const std::vector<Eigen::Vector2d>& points) {
    for (int k = 0; k < 36; ++k) {
      const double a = k * pi / 18;
      angles.push_back(a > pi ? a - 2 * pi : a);
      const Eigen::Vector2d e(std::cos(a), std::sin(a));
      double range = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& p : points) {  // first hit of the ray on the disc
        const double along = p.dot(e);
        const double miss2 = p.squaredNorm() - along * along;
        if (along > 0 && miss2 < 0.04) range = std::min(range, along - std::sqrt(0.04 - miss2));
      }
      ranges.push_back(range <= 3.0 ? range : std::numeric_limits<double>::infinity());
    }
  }
};

Observation scanned(Observation o, const Scan& scan) {
  o.ranges = scan.ranges;
  o.ray_angles = scan.angles;
  return o;
}

/// The Fig. 3 ring folded flat (docs/reproduction.md #14): robot 0 at the origin facing
/// theta_d = 0, its neighbours 1 and 3 at the spacing ahead-left and behind-left, and robot 2
/// (not its neighbour) 1.0 m to its left, where the folded rhombus puts it: every edge at
/// sqrt(c), so the graph's correction is zero.
struct FoldedRing {
  double c = 8.0;
  double s = std::sqrt(8.0);
  Eigen::Vector2d r1{std::sqrt(8.0 - 0.25), 0.5}, r3{-std::sqrt(8.0 - 0.25), 0.5};
  Eigen::Vector2d r2{0.0, 1.0};
  std::vector<NeighbourView> views{at(r1, c), at(r3, c)};
};

TEST(FormationTravelBounded, ANonNeighbourCloserThanTheSpacingPushesTheRobotAway) {
  const FoldedRing f;
  LawParameters params;
  params.u_d = 0.5;
  params.form = AngleForm::bounded;
  const Observation blind = observe({0, 0}, 0.0, f.views);
  const UnicycleCommand without = formation_travel_eq11(blind, params);
  EXPECT_NEAR(without.u, 0.5, 1e-12);  // every edge at sqrt(c): the graph sees a formation
  EXPECT_NEAR(without.omega, 0.0, 1e-12);
  // The scan sees both neighbours' bodies and robot 2: only robot 2 pushes, to the right.
  const Scan scan({f.r1, f.r3, f.r2});
  const Eigen::Vector2d push = separation_of(scanned(blind, scan), params);
  EXPECT_LT(push.y(), -0.1);         // away from robot 2 (to the left)
  EXPECT_NEAR(push.x(), 0.0, 1e-9);  // symmetric beams about the y axis
  EXPECT_LE(push.norm(), params.separation_gain * params.u_d + 1e-12);
  const UnicycleCommand with = formation_travel_eq11(scanned(blind, scan), params);
  EXPECT_LT(with.omega, -0.1);  // turns right, away from it
  // The neighbours' bodies alone push nothing (they are the graph's business), nor does a
  // non-neighbour at the spacing (robot 2 of the square, 90 deg to the left).
  EXPECT_EQ(separation_of(scanned(blind, Scan({f.r1, f.r3})), params), Eigen::Vector2d::Zero());
  EXPECT_EQ(separation_of(scanned(blind, Scan({f.r1, f.r3, {0.0, f.s}})), params),
            Eigen::Vector2d::Zero());
  // separation_gain 0 is the law without it.
  params.separation_gain = 0.0;
  const UnicycleCommand off = formation_travel_eq11(scanned(blind, scan), params);
  EXPECT_EQ(off.u, without.u);
  EXPECT_EQ(off.omega, without.omega);
}

TEST(FormationTravelBounded, SeparateFromRobotsIgnoresWhatTheSensorMarksAsAnObstacle) {
  // The folded ring's robot 2 to the left, and an obstacle as close to the right (the same
  // disc, mirrored): with `all` the two pushes cancel; with `robots` (the default) and the
  // sensor's marks only robot 2 pushes, to the right.
  const FoldedRing f;
  LawParameters params;
  params.u_d = 0.5;
  params.form = AngleForm::bounded;
  params.separate_from = SeparateFrom::robots;
  const Eigen::Vector2d obstacle(0.0, -1.0);
  const Scan robots_only({f.r1, f.r3, f.r2});
  const Scan scan({f.r1, f.r3, f.r2, obstacle});
  std::vector<std::uint8_t> marks(scan.ranges.size(), 0);
  for (std::size_t k = 0; k < marks.size(); ++k)  // a robot where the scan without it is the same
    marks[k] = std::isfinite(scan.ranges[k]) && scan.ranges[k] == robots_only.ranges[k] ? 1 : 0;
  Observation o = scanned(observe({0, 0}, 0.0, f.views), scan);
  o.robot_hits = marks;
  const Eigen::Vector2d from_robots = separation_of(o, params);
  EXPECT_LT(from_robots.y(), -0.1);  // away from robot 2 only
  EXPECT_NEAR(from_robots.x(), 0.0, 1e-9);
  // The same push as a scan that saw robot 2 alone.
  const Eigen::Vector2d alone =
      separation_of(scanned(observe({0, 0}, 0.0, f.views), robots_only), params);
  EXPECT_NEAR((from_robots - alone).norm(), 0.0, 1e-12);
  // `all`: the obstacle pushes too, and the mirror-image pushes cancel.
  params.separate_from = SeparateFrom::all;
  EXPECT_NEAR(separation_of(o, params).norm(), 0.0, 1e-9);
  // `robots` without marks (a scan from elsewhere): every hit counts, as `all`.
  params.separate_from = SeparateFrom::robots;
  o.robot_hits = {};
  EXPECT_NEAR(separation_of(o, params).norm(), 0.0, 1e-9);
  // Marks that say all are obstacles: nothing pushes.
  std::vector<std::uint8_t> none(marks.size(), 0);
  o.robot_hits = none;
  EXPECT_EQ(separation_of(o, params), Eigen::Vector2d::Zero());
}

/// Per beam of `scan`, the id of the first of `points` (with `ids`) the beam meets, -1 for none:
/// what the sensor's Observation::robot_ids says when every point is a robot.
std::vector<std::int32_t> ids_of(const Scan& scan, const std::vector<Eigen::Vector2d>& points,
                                 const std::vector<std::int32_t>& ids) {
  std::vector<std::int32_t> out(scan.ranges.size(), -1);
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (!std::isfinite(scan.ranges[k])) continue;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < points.size(); ++j) {  // the one whose own scan gives this range
      const double r = Scan({points[j]}).ranges[k];
      if (r < best) best = r, out[k] = ids[j];
    }
  }
  return out;
}

/// Per beam, 1 where `ids` names a robot: the sensor's Observation::robot_hits beside those ids.
std::vector<std::uint8_t> hits_of(const std::vector<std::int32_t>& ids) {
  std::vector<std::uint8_t> out(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) out[k] = ids[k] >= 0 ? 1 : 0;
  return out;
}

TEST(FormationTravelBounded, NonAdjacentSkipsTheFollowerByItsIdAndReachesFarther) {
  // Robot 0 of a directed 12-ring (spacing 2 m) hears robot 1 ahead; robot 11, which hears it,
  // sits at the spacing behind; robot 5 (adjacent to neither) is 2.5 m to its left, a pinch:
  // beyond the 0.75 s reach of `robots`, within the default 1.6 s of `non_adjacent`.
  const double c = 4.0;
  LawParameters params;
  params.u_d = 0.5;
  params.form = AngleForm::bounded;
  EXPECT_EQ(params.separate_from, SeparateFrom::non_adjacent);  // the default
  const Eigen::Vector2d r1(2.0, 0.0), r11(-2.0, 0.0), r5(0.0, 2.5);
  std::vector<NeighbourView> views{at(r1, c)};
  views[0].id = 1;
  const std::vector<Eigen::Vector2d> points{r1, r11, r5};
  const Scan scan(points);
  const std::vector<std::int32_t> ids = ids_of(scan, points, {1, 11, 5});
  const std::vector<std::uint8_t> hits = hits_of(ids);
  const std::vector<int> heard_by{11};
  Observation o = scanned(observe({0, 0}, 0.0, views), scan);
  o.robot_hits = hits;
  o.robot_ids = ids;
  o.heard_by = heard_by;
  const Eigen::Vector2d push = separation_of(o, params);
  EXPECT_LT(push.y(), -0.05);        // away from robot 5, to the right
  EXPECT_NEAR(push.x(), 0.0, 1e-9);  // nothing from the follower behind nor the leader ahead
  EXPECT_LE(push.norm(), params.separation_gain * params.u_d + 1e-12);
  // The same push as a scan that saw robot 5 alone.
  const Scan alone({r5});
  const std::vector<std::int32_t> alone_ids = ids_of(alone, {r5}, {5});
  const std::vector<std::uint8_t> alone_hits = hits_of(alone_ids);
  Observation a = scanned(observe({0, 0}, 0.0, views), alone);
  a.robot_hits = alone_hits;
  a.robot_ids = alone_ids;
  a.heard_by = heard_by;
  EXPECT_NEAR((separation_of(a, params) - push).norm(), 0.0, 1e-12);
  // Who hears it not known (heard_by empty, a changing graph): as `robots`, the short reach
  // (robot 5 out of it) and the neighbours told by position, the follower by the reach.
  o.heard_by = {};
  EXPECT_EQ(separation_of(o, params), Eigen::Vector2d::Zero());
  // A wrong hearer (robot 10, not there): the follower at the spacing is then a non-adjacent
  // robot within the long reach and pushes forward.
  const std::vector<int> wrong{10};
  o.heard_by = wrong;
  EXPECT_GT(separation_of(o, params).x(), 0.05);
  o.heard_by = heard_by;
  // `robots` (marks, no ids): robot 5 is beyond its reach, and the follower is too.
  params.separate_from = SeparateFrom::robots;
  EXPECT_EQ(separation_of(o, params), Eigen::Vector2d::Zero());
  params.separate_from = SeparateFrom::non_adjacent;
  // A scan without ids: non_adjacent is `robots`.
  Observation no_ids = o;
  no_ids.robot_ids = {};
  EXPECT_EQ(separation_of(no_ids, params), Eigen::Vector2d::Zero());
  // The reach is separation_reach spacings: at 1 spacing robot 5 (2.3 m to its surface) is out.
  params.separation_reach = 1.0;
  EXPECT_EQ(separation_of(o, params), Eigen::Vector2d::Zero());
  params.separation_reach = LawParameters{}.separation_reach;
  // An obstacle within kSeparationObstacleGate spacings (0.8 m to the right): the short reach,
  // so robot 5 does not push (in a field the group squeezes between obstacles).
  const std::vector<Eigen::Vector2d> with_obstacle{r1, r11, r5, {0.0, -1.0}};
  const Scan field(with_obstacle);
  std::vector<std::int32_t> field_ids = ids_of(field, with_obstacle, {1, 11, 5, -1});
  const std::vector<std::uint8_t> field_hits = hits_of(field_ids);
  Observation f = scanned(observe({0, 0}, 0.0, views), field);
  f.robot_hits = field_hits;
  f.robot_ids = field_ids;
  f.heard_by = heard_by;
  EXPECT_EQ(separation_of(f, params), Eigen::Vector2d::Zero());
  // Nor does the obstacle itself (robots only).
  // Turned by theta: the push turns with the robot (its scan is in its own frame).
  Observation t = o;
  t.theta = 0.7;
  const Eigen::Vector2d turned = separation_of(t, params);
  EXPECT_NEAR((turned - Eigen::Rotation2Dd(0.7) * push).norm(), 0.0, 1e-12);
}

TEST(FormationTravelBounded, AtTheSquareAndTheRingTheScanChangesNothing) {
  // In a regular polygon of N >= 4 every non-neighbour is at least an edge away: robot 0 of
  // the Fig. 3 square (diagonal 4 m) and of a 12-robot ring of spacing 2 m (second neighbours
  // 3.86 m, beyond a 3 m scan anyway) command exactly what they command blind.
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = 0.0;
  params.form = AngleForm::bounded;
  for (int n : {4, 12}) {
    const double spacing = n == 4 ? std::sqrt(8.0) : 2.0;
    const double radius = spacing / (2 * std::sin(pi / n));
    std::vector<Eigen::Vector2d> others;
    for (int j = 1; j < n; ++j) {
      const double a = 2 * pi * j / n;
      others.push_back(radius * Eigen::Vector2d(std::cos(a) - 1, std::sin(a)));
    }
    // The ring: robot 0 hears robot 1 only; robot n - 1, which hears it, is a non-neighbour at
    // the spacing (seen 0.2 m closer, at its surface). Undirected: it hears both.
    for (int heard : {1, 2}) {
      std::vector<NeighbourView> views{at(others.front(), spacing * spacing)};
      if (heard == 2) views.push_back(at(others.back(), spacing * spacing));
      const Observation blind = observe({0, 0}, 0.0, views);
      const UnicycleCommand a = formation_travel_eq11(blind, params);
      const UnicycleCommand b = formation_travel_eq11(scanned(blind, Scan(others)), params);
      EXPECT_EQ(a.u, b.u) << n << " " << heard;
      EXPECT_EQ(a.omega, b.omega) << n << " " << heard;
    }
  }
}

TEST(FormationTravelBounded, WithAScanEveryStateStillMovesAlongThetaD) {
  // Random robots, neighbours, headings and things in the scan: the separation is inside the
  // bound, so facing its target a robot still moves along theta_d at >= (1 - correction_bound)
  // u_d, whatever crowds it, and the separation is never longer than separation_gain |u_d|.
  const double c = 8.0;
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = -1.0;
  params.form = AngleForm::bounded;
  params.separation_gain = 4.0;  // the largest allowed
  UniformDraws uniform{777};
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<NeighbourView> views;
    const int n = 1 + trial % 3;
    for (int j = 0; j < n; ++j) views.push_back(at({uniform(-4, 4), uniform(-4, 4)}, c));
    std::vector<Eigen::Vector2d> things;
    for (int j = 0; j < 1 + trial % 5; ++j) things.push_back({uniform(-3, 3), uniform(-3, 3)});
    const Scan scan(things);
    const Eigen::Vector2d position(uniform(-5, 5), uniform(-5, 5));
    const double theta = uniform(-10, 10);
    const Observation o = scanned(observe(position, theta, views), scan);
    EXPECT_LE(separation_of(o, params).norm(), 4.0 * params.u_d + 1e-12);
    const UnicycleCommand command = formation_travel_eq11(o, params);
    const double target = theta + command.omega / (2 * n);
    // The scan is the robot's own: facing elsewhere, it sees the same things at other angles.
    Scan turned = scan;
    for (double& a : turned.angles) a -= target - theta;
    const Observation f = scanned(observe(position, target, views), turned);
    const UnicycleCommand facing = formation_travel_eq11(f, params);
    EXPECT_NEAR(facing.omega, 0.0, 1e-9) << "trial " << trial;
    EXPECT_GE(facing.u * std::cos(target - params.theta_d),
              (1.0 - params.correction_bound) * params.u_d - 1e-9)
        << "trial " << trial;
  }
}

TEST(FormationTravelBounded, WithAScanTheCommandDoesNotChangeWhenTheSceneTurns) {
  // The scan is in the robot's own frame: turning the scene (positions, heading, theta_d)
  // leaves it as it is, and the command with it.
  const FoldedRing f;
  LawParameters params;
  params.u_d = 0.5;
  params.theta_d = 0.3;
  params.form = AngleForm::bounded;
  const Scan scan({f.r1, f.r3, f.r2});
  auto command_turned = [&](double psi) {
    const Eigen::Rotation2Dd turn(psi);
    std::vector<NeighbourView> views{at(turn * f.r1, f.c), at(turn * f.r3, f.c)};
    LawParameters p = params;
    p.theta_d += psi;
    return formation_travel_eq11(scanned(observe({0, 0}, psi, views), scan), p);
  };
  const UnicycleCommand reference = command_turned(0.0);
  EXPECT_LT(reference.omega, -0.1);
  for (double psi = -7.0; psi < 7.0; psi += 0.25) {
    const UnicycleCommand turned = command_turned(psi);
    EXPECT_NEAR(turned.u, reference.u, 1e-12) << "psi = " << psi;
    EXPECT_NEAR(turned.omega, reference.omega, 1e-12) << "psi = " << psi;
  }
}

TEST(FormationTravelBounded, WithoutTravelSpeedItIsTheInvariantForm) {
  const double c = 8.0;
  const std::vector<NeighbourView> views{at({1.0, 2.0}, c)};
  LawParameters params;
  params.theta_d = 0.4;
  params.form = AngleForm::invariant;
  const UnicycleCommand invariant = formation_travel_eq11(observe({0, 0}, 0.3, views), params);
  params.form = AngleForm::bounded;
  EXPECT_FALSE(bounded_travel(params));
  const UnicycleCommand bounded = formation_travel_eq11(observe({0, 0}, 0.3, views), params);
  EXPECT_DOUBLE_EQ(bounded.u, invariant.u);
  EXPECT_DOUBLE_EQ(bounded.omega, invariant.omega);
}

TEST(LawBearing, InvariantFormTakesTheBearingWithinHalfAPeriodOfThetaD) {
  LawParameters params;
  params.theta_d = 3.0;
  const Eigen::Vector2d behind_left(-1.0, -0.1);  // atan2 = -pi + 0.0997
  params.form = AngleForm::printed;
  EXPECT_NEAR(law_bearing({0, 0}, behind_left, params), -pi + std::atan(0.1), 1e-12);
  params.form = AngleForm::invariant;
  EXPECT_NEAR(law_bearing({0, 0}, behind_left, params), pi + std::atan(0.1), 1e-12);
  params.bearing = Bearing::arctan;  // period pi: within pi/2 of theta_d
  EXPECT_NEAR(law_bearing({0, 0}, behind_left, params), pi + std::atan(0.1), 1e-12);
}

// law_bearing's invariant form is eq. (4)'s bearing put on theta_d's branch by angle_on_branch,
// bit for bit, -0 and +-pi included (law_bearing once had a shortcut of its own here for atan2 at
// theta_d = +0; angle_on_branch's own now covers it, and the runs' outputs stayed byte-identical).
TEST(LawBearing, InvariantShortcutIsAngleOnBranch) {
  const double zero = 0.0, negative_zero = -0.0;
  std::vector<Eigen::Vector2d> deltas = {{1.0, zero},    {1.0, negative_zero},
                                         {-1.0, zero},   {-1.0, negative_zero},
                                         {zero, zero},   {negative_zero, negative_zero},
                                         {zero, 1.0},    {zero, -1.0},
                                         {-1.0, 1e-300}, {-1.0, -1e-300},
                                         {1.0, 1e-320},  {1.0, -1e-320},
                                         {-1e300, 1.0},  {-1.0, std::nextafter(0.0, 1.0)}};
  UniformDraws draw{13};
  for (int k = 0; k < 2000; ++k) deltas.emplace_back(draw(-3.0, 3.0), draw(-3.0, 3.0));
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (const double theta_d : {zero, negative_zero, 1e-300, 3.0, -2.0}) {
    LawParameters params;
    params.theta_d = theta_d;
    for (const Eigen::Vector2d& delta : deltas) {
      // r_i = (0, 0) or (0, -0): r_j - r_i keeps delta's signed zeros, or makes them +0.
      for (const Eigen::Vector2d& r_i :
           {Eigen::Vector2d(zero, zero), Eigen::Vector2d(negative_zero, negative_zero)}) {
        const Eigen::Vector2d r_j = r_i + delta;
        const double raw = std::atan2(r_j.y() - r_i.y(), r_j.x() - r_i.x());
        const double expected = angle_on_branch(raw, theta_d, 2 * pi);
        EXPECT_EQ(bits(law_bearing(r_i, r_j, params)), bits(expected))
            << "theta_d " << theta_d << " delta " << delta.transpose() << " raw " << raw;
      }
    }
  }
  // The cases that decide it: -0 becomes +0 at theta_d = +0, stays -0 at theta_d = -0, and pi
  // (behind) turns to -pi: the shortcut covers only the open interval.
  LawParameters params;
  EXPECT_TRUE(std::signbit(angle_on_branch(-0.0, -0.0, 2 * pi)));
  EXPECT_EQ(bits(law_bearing({0, 0}, {1.0, negative_zero}, params)), bits(0.0));
  EXPECT_EQ(law_bearing({0, 0}, {-1.0, zero}, params), -pi);
}

// angle_on_branch skips its division when the angle is already within 0.4999 periods of the
// branch: every result must have the bits of the division's (the formula it had before), signed
// zeros, the margin's edges, exact half periods, huge, infinite and NaN angles included.
double angle_on_branch_by_division(double angle, double branch, double period) {
  if (std::isnan(branch)) return angle;
  const double turns = (angle - branch) / period;
  if (!(std::abs(turns) < 0x1p52)) return angle - period * std::round(turns);
  double whole = static_cast<double>(static_cast<std::int64_t>(turns));
  const double fraction = turns - whole;
  if (fraction >= 0.5) whole += 1.0;
  if (fraction <= -0.5) whole -= 1.0;
  return angle - period * std::copysign(whole, turns);
}

TEST(AngleOnBranch, TheShortcutGivesTheDivisionsBits) {
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  UniformDraws draw{29};
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t shortcut = 0, checked = 0;
  for (const double period : {2 * pi, pi, 1.0, 1e-3}) {
    std::vector<double> offsets = {
        0.0,          -0.0,          1e-320, -1e-320, 0.4999 * period, -0.4999 * period,
        0.5 * period, -0.5 * period, period, -period, 1e300,           -1e300,
        inf,          -inf,          nan};
    for (const double edge : {0.4999 * period, 0.5 * period})
      for (double x = edge, k = 0; k < 8; ++k) {
        offsets.push_back(x);
        offsets.push_back(-x);
        x = std::nextafter(x, 0.0);
      }
    for (int k = 0; k < 4000; ++k) offsets.push_back(draw(-3.0, 3.0) * period);
    for (const double branch : {0.0, -0.0, 1.0, -2.5, 40.0, 1e-300, nan}) {
      for (const double offset : offsets) {
        for (const double angle : {branch + offset, offset}) {
          const double expected = angle_on_branch_by_division(angle, branch, period);
          const double got = angle_on_branch(angle, branch, period);
          ++checked;
          if (std::abs(angle - branch) < 0.4999 * period) ++shortcut;
          if (std::isnan(expected)) {
            EXPECT_TRUE(std::isnan(got)) << angle << " " << branch << " " << period;
          } else {
            EXPECT_EQ(bits(got), bits(expected))
                << "angle " << angle << " branch " << branch << " period " << period;
          }
        }
      }
    }
  }
  EXPECT_GT(shortcut, checked / 10);  // the shortcut was exercised, and the long way too
  EXPECT_LT(shortcut, checked);
}

TEST(StartHeading, InvariantFormStartsWithinPiOfThetaDPrintedAsGiven) {
  LawParameters params;
  params.theta_d = pi / 4;
  params.form = AngleForm::printed;
  EXPECT_DOUBLE_EQ(start_heading(pi / 4 + 2 * pi, params), pi / 4 + 2 * pi);
  params.form = AngleForm::invariant;
  EXPECT_NEAR(start_heading(pi / 4 + 2 * pi, params), pi / 4, 1e-12);
  EXPECT_NEAR(start_heading(-pi, params), pi, 1e-12);  // -pi - pi/4 is beyond -pi: one turn up
  for (double theta = -10.0; theta < 10.0; theta += 0.37) {
    const double start = start_heading(theta, params);
    EXPECT_GT(start - params.theta_d, -pi - 1e-12);
    EXPECT_LE(start - params.theta_d, pi + 1e-12);
    EXPECT_NEAR(std::remainder(start - theta, 2 * pi), 0.0, 1e-12);  // the same direction
  }
}

TEST(InvariantEq13, ApproachesWhenFarRetreatsWhenCloseTurnsTowardsTheNeighbour) {
  const double c = 1.0;
  const std::vector<NeighbourView> far{sensed({3.0, 0.0}, c)};
  const UnicycleCommand approach = invariant_eq13(local(far), {});
  EXPECT_GT(approach.u, 0.9);
  EXPECT_DOUBLE_EQ(approach.omega, 0.0);
  const std::vector<NeighbourView> close{sensed({0.5, 0.0}, c)};
  EXPECT_LT(invariant_eq13(local(close), {}).u, 0.0);
  const std::vector<NeighbourView> left{sensed({0.0, 2.0}, c)};
  const UnicycleCommand turn = invariant_eq13(local(left), {});
  EXPECT_NEAR(turn.u, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(turn.omega, 1.0);
  const std::vector<NeighbourView> at_spacing{sensed({0.6, 0.8}, c)};
  EXPECT_NEAR(invariant_eq13(local(at_spacing), {}).u, 0.0, 1e-12);
}

TEST(AvoidanceEq14, DrivesAlongTheObstacleWhenItIsAbeam) {
  const UnicycleCommand abeam = avoidance_eq14(pi / 2, 0.5);
  EXPECT_NEAR(abeam.u, 0.5, 1e-12);
  EXPECT_NEAR(abeam.omega, 0.0, 1e-12);
  const UnicycleCommand ahead = avoidance_eq14(0.0, 0.5);
  EXPECT_NEAR(ahead.u, 0.0, 1e-12);
  EXPECT_NEAR(ahead.omega, 1.0, 1e-12);
}

TEST(AlphaO, IsTheSignedAngleFromHeadingToObstacle) {
  EXPECT_NEAR(alpha_o_of({0.0, 1.0}, 0.0), pi / 2, 1e-12);
  EXPECT_NEAR(alpha_o_of({1.0, 0.0}, pi / 2), -pi / 2, 1e-12);
  EXPECT_NEAR(alpha_o_of({-1.0, 0.0}, 4 * pi + 0.1), pi - 0.1, 1e-12);  // wrapped
}

TEST(WrapAngle, MapsIntoMinusPiToPi) {
  EXPECT_NEAR(wrap_angle(3 * pi), pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-pi), pi, 1e-12);
  EXPECT_NEAR(wrap_angle(2 * pi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrap_angle(-2 * pi - 0.25), -0.25, 1e-12);
}

}  // namespace
}  // namespace swarmbox
