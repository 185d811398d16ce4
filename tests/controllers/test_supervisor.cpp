// The switching logic of Section V and its hysteresis (docs/reproduction.md #6).
#include <numbers>

#include <gtest/gtest.h>

#include "controllers/supervisor.hpp"

namespace swarmbox {
namespace {

constexpr double pi = std::numbers::pi;

TEST(DetectionSec5, NeedsRangeAndMotionTowardsTheObstacle) {
  EXPECT_TRUE(detection_sec5(1.0, 0.5, 0.0, 2.0));
  EXPECT_FALSE(detection_sec5(2.5, 0.5, 0.0, 2.0));            // out of range
  EXPECT_FALSE(detection_sec5(1.0, 0.5, pi, 2.0));             // moving away
  EXPECT_TRUE(detection_sec5(1.0, -0.5, pi, 2.0));             // reversing into it
  EXPECT_FALSE(detection_sec5(1.0, 0.5, pi / 2 + 1e-6, 2.0));  // just past abeam
}

TEST(Supervisor, PureSwitchChattersAtTheAbeamPoint) {
  SupervisorParameters pure{2.0, 2.0, 0.0};
  SupervisorState state;
  int switches = 0;
  // The heading oscillates around abeam, as law (14) makes it: every step flips the mode.
  for (int k = 0; k < 10; ++k) {
    const double alpha = pi / 2 + (k % 2 == 0 ? -0.01 : 0.01);
    switches += update_supervisor(state, true, 1.0, 0.5, alpha, pure, 0.01);
  }
  EXPECT_EQ(switches, 10);
}

TEST(Supervisor, MinimumDwellBoundsTheSwitchRate) {
  SupervisorParameters dwell{2.0, 2.0, 0.05};
  SupervisorState state;
  int switches = 0;
  for (int k = 0; k < 10; ++k) {
    const double alpha = pi / 2 + (k % 2 == 0 ? -0.01 : 0.01);
    switches += update_supervisor(state, true, 1.0, 0.5, alpha, dwell, 0.01);
  }
  EXPECT_LE(switches, 4);  // at most one leave per 0.05 s
  EXPECT_GE(switches, 2);
}

TEST(Supervisor, ExitDistanceKeepsAvoidingBeyondTheDetectionRadius) {
  SupervisorParameters hysteresis{2.0, 3.0, 0.0};
  SupervisorState state;
  EXPECT_TRUE(update_supervisor(state, true, 1.9, 0.5, 0.0, hysteresis, 0.01));
  EXPECT_TRUE(state.avoiding);
  EXPECT_FALSE(update_supervisor(state, true, 2.5, 0.5, 0.0, hysteresis, 0.01));
  EXPECT_TRUE(state.avoiding);  // 2.5 m > r_detection, but < r_exit
  EXPECT_TRUE(update_supervisor(state, true, 3.1, 0.5, 0.0, hysteresis, 0.01));
  EXPECT_FALSE(state.avoiding);
}

TEST(Supervisor, NoObstacleMeansFormation) {
  SupervisorParameters params;
  SupervisorState state;
  EXPECT_FALSE(update_supervisor(state, false, 0.1, 0.5, 0.0, params, 0.01));
  EXPECT_FALSE(state.avoiding);
}

}  // namespace
}  // namespace swarmbox
