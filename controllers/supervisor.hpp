// The switching logic of Section V: a robot follows its formation law until an obstacle comes
// into detection, then law (14) takes over until the obstacle is passed.
#pragma once

#include <Eigen/Core>

namespace swarmbox {

/// Section V detection predicate: ||d_o|| <= r_detection AND u_i cos(alpha_o) > 0
/// (the obstacle is in range and the robot is moving towards it).
bool detection_sec5(double obstacle_distance, double u, double alpha_o, double r_detection);

struct SupervisorParameters {
  double r_detection = 2.0;  ///< m
  /// Exit distance, m (>= r_detection). Leaving avoidance needs ||d_o|| > r_exit or the heading
  /// part of the predicate to fail; r_exit == r_detection is the paper's pure switch.
  double r_exit = 2.0;
  double min_dwell = 0.0;  ///< s a robot stays in a mode before it may switch again
};

/// Per-robot switching state (part of the run's mutable state).
struct SupervisorState {
  bool avoiding = false;
  double time_in_mode = 0.0;  ///< s since the last switch
};

/// Decides this step's mode. `has_obstacle` is false when the sensor saw nothing. `u` is the
/// robot's current (pre-step) forward speed, as in the paper's predicate. Returns true when the
/// mode changed (a switch to count). Advances time_in_mode by dt.
bool update_supervisor(SupervisorState& state, bool has_obstacle, double obstacle_distance,
                       double u, double alpha_o, const SupervisorParameters& params, double dt);

}  // namespace swarmbox
