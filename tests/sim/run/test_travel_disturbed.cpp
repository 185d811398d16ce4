// docs/reproduction.md #14: law (11) from disturbed starts, no obstacles. The invariant form
// has stationary equilibria off the formation (every u = 0, headings off theta_d); the bounded
// form (`controller.form: bounded`) has none, so from the same start it returns to the
// formation on heading at u_d. A ring folded flat (two non-neighbours side by side, every edge
// at sqrt(c)) is unfolded by the bounded form's separation from what its scan sees.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim/run/simulation.hpp"
#include "tests/sim/paper_scenarios.hpp"

namespace swarmbox {
namespace {

/// The Fig. 3 group in `form` on `physics`, from `poses`, travelling along theta_d for 60 s.
Scenario disturbed(const char* form, std::vector<Pose> poses, double theta_d, Physics physics) {
  Scenario s = testing::fig3();
  s.duration = 60.0;
  s.physics = physics;
  s.poses = std::move(poses);
  s.controller.parameters.set_choice("form", form);
  s.controller.parameters.set("theta_d", theta_d);
  return s;
}

/// scripts/disturbed-starts.py start 30 ("reversed"): the formation's square (every ring edge at
/// sqrt(c) = 2.83 m), every heading about pi off theta_d.
const std::vector<Pose> kReversed = {
    {0.17183323294429276, -1.992604662258902, 3.7203804358417716},
    {1.992604662258902, 0.17183323294429276, 3.780452804051128},
    {-0.17183323294429276, 1.992604662258902, 3.948715904333432},
    {-1.992604662258902, -0.17183323294429276, 4.1233320514749465},
};
constexpr double kReversedThetaD = 0.8714208338131934;

TEST(TravelFromDisturbedStart, InvariantFormEndsOffHeadingFromAReversedSquare) {
  const Metrics m =
      run_scenario(disturbed("invariant", kReversed, kReversedThetaD, Physics::kinematic)).metrics;
  EXPECT_FALSE(m.converged);
  ASSERT_TRUE(m.heading_error);
  EXPECT_GT(*m.heading_error, 1.0);  // travelling, but nowhere near theta_d
}

TEST(TravelFromDisturbedStart, BoundedFormReturnsToTheFormationOnHeadingAtUd) {
  for (Physics physics : {Physics::kinematic, Physics::box2d}) {
    const Metrics m =
        run_scenario(disturbed("bounded", kReversed, kReversedThetaD, physics)).metrics;
    EXPECT_TRUE(m.converged) << static_cast<int>(physics);
    EXPECT_LE(m.formation_error, m.tolerance);
    ASSERT_TRUE(m.heading_error);
    EXPECT_LT(*m.heading_error, 0.05);
    EXPECT_NEAR(m.centroid_speed, 0.5, 0.025);
    EXPECT_EQ(m.robot_contacts, 0);
  }
}

TEST(TravelFromDisturbedStart, BoundedFormIsTheDefaultOfLaw11) {
  Scenario s = disturbed("bounded", kReversed, kReversedThetaD, Physics::kinematic);
  s.controller.set_law("formation_travel");  // every parameter back at its default
  s.controller.parameters.set("u_d", 0.5);
  s.controller.parameters.set("theta_d", kReversedThetaD);
  EXPECT_TRUE(run_scenario(s).metrics.converged);
}

/// scripts/disturbed-starts.py start 33 ("folded"): the ring folded flat, robots 0 and 2 (not
/// neighbours) 1.17 m apart, every ring edge at sqrt(c).
const std::vector<Pose> kFolded = {
    {-0.5741901695129221, -0.1267842826399688, 7.678371336381371},
    {0.5965178341807411, -2.701554713200254, 7.954963516536458},
    {0.5741901695129221, 0.1267842826399688, 7.872672947556877},
    {-0.5965178341807411, 2.701554713200254, 5.285219320176031},
};
constexpr double kFoldedThetaD = 5.961740310213493;

TEST(TravelFromDisturbedStart, WithAScanTheBoundedFormUnfoldsAFoldedRing) {
  // box2d, `avoidance: {}` (strategy cbf: the scan sees robots). With the separation (the
  // default) the ring opens into the square. Without it the robot barrier held the two
  // non-neighbours side by side and the group travelled on folded, at u_d on heading (formation
  // error > 0.5 m), until the filter let a law turning on the spot turn (its pivot,
  // controllers/avoidance.hpp): the folded robots now turn out of it and the ring opens without
  // the separation too.
  for (double gain : {0.0, 1.0}) {
    Scenario s = disturbed("bounded", kFolded, kFoldedThetaD, Physics::box2d);
    s.avoidance.enabled = true;
    if (gain == 0.0) s.controller.parameters.set("separation_gain", gain);
    const Metrics m = run_scenario(s).metrics;
    EXPECT_EQ(m.robot_contacts, 0) << gain;
    ASSERT_TRUE(m.heading_error);
    EXPECT_TRUE(m.converged) << gain;
    EXPECT_LE(m.formation_error, m.tolerance) << gain;
    if (gain != 0.0) {
      EXPECT_GT(*m.min_separation, 1.0);
    }
  }
}

}  // namespace
}  // namespace swarmbox
