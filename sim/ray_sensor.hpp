// RaySensor: every robot's 360-degree raycast scan of the obstacles (Section V's sensing),
// giving the nearest-obstacle vector d_o. Works on the scenario's geometry, so both backends use
// the same sensor.
#pragma once

#include <cstdint>
#include <limits>
#include <span>

#include <Eigen/Core>

#include "sim/backend.hpp"
#include "sim/scenario.hpp"

namespace swarmbox {

struct ObstacleReading {
  bool detected = false;                                      ///< some ray hit within range
  double distance = std::numeric_limits<double>::infinity();  ///< ||d_o||, m
  Eigen::Vector2d d_o{0.0, 0.0};  ///< robot centre -> nearest hit point, world frame, m
};

class RaySensor {
 public:
  explicit RaySensor(const Scenario& scenario);
  ~RaySensor();
  RaySensor(const RaySensor&) = delete;
  RaySensor& operator=(const RaySensor&) = delete;

  /// Scans from every robot's pose, all from the same pre-step states. `step` selects the noise
  /// draw, so results depend only on (seed, robot, step), never on thread count or order.
  void scan(std::span<const RobotState> robots, std::int64_t step, std::span<ObstacleReading> out);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace swarmbox
