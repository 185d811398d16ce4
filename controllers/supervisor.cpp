#include "controllers/supervisor.hpp"

#include <cmath>

namespace swarmbox {

bool detection_sec5(double obstacle_distance, double u, double alpha_o, double r_detection) {
  return obstacle_distance <= r_detection && u * std::cos(alpha_o) > 0.0;
}

bool update_supervisor(SupervisorState& state, bool has_obstacle, double obstacle_distance,
                       double u, double alpha_o, const SupervisorParameters& params, double dt) {
  bool switched = false;
  if (!state.avoiding) {
    // Entering is never delayed: safety first.
    if (has_obstacle && detection_sec5(obstacle_distance, u, alpha_o, params.r_detection)) {
      state.avoiding = true;
      switched = true;
    }
  } else if (state.time_in_mode >= params.min_dwell) {
    const bool still_detected =
        has_obstacle && detection_sec5(obstacle_distance, u, alpha_o, params.r_exit);
    if (!still_detected) {
      state.avoiding = false;
      switched = true;
    }
  }
  state.time_in_mode = switched ? dt : state.time_in_mode + dt;
  return switched;
}

}  // namespace swarmbox
