// RaySensor: every robot's 360-degree raycast scan of the obstacles (Section V's sensing),
// giving the nearest-obstacle vector d_o. Works on the scenario's geometry, so both backends use
// the same sensor.
#pragma once

#include <cstdint>
#include <limits>
#include <span>

#include <Eigen/Core>

#include "sim/physics/backend.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

class WorkerPool;

struct ObstacleReading {
  bool detected = false;                                      ///< some ray hit within range
  double distance = std::numeric_limits<double>::infinity();  ///< ||d_o||, m
  Eigen::Vector2d d_o{0.0, 0.0};  ///< robot centre -> nearest hit point, world frame, m
};

/// Angle of beam `ray` from the heading, rad: 2 pi k / rays over a full circle, otherwise evenly
/// from -fov/2 to +fov/2 (both edges included; a single beam looks straight ahead).
double ray_angle(const SensorSpec& sensor, int ray);

class RaySensor {
 public:
  explicit RaySensor(const Scenario& scenario);
  ~RaySensor();
  RaySensor(const RaySensor&) = delete;
  RaySensor& operator=(const RaySensor&) = delete;

  /// Scans from every robot's pose, all from the same pre-step states. `step` selects the noise
  /// draw, so results depend only on (seed, robot, step), never on thread count or order.
  /// `ranges`, when not empty (robots x sensor.rays, robot-major), gets every beam's measured
  /// range, m, +infinity for a beam that hits nothing (Observation::ranges). `robot_hits`, when
  /// not empty (the same layout), gets 1 for every beam whose first hit is another robot's body
  /// and 0 for one that hits an obstacle or nothing (Observation::robot_hits: the proximity sense
  /// of robots apart from obstacles, as a range-and-bearing board gives a real robot).
  /// `robot_ids`, when not empty (the same layout), gets the id of the robot each beam first
  /// meets and -1 for a beam that meets an obstacle or nothing (Observation::robot_ids: a
  /// range-and-bearing board's message ids, as the e-puck's or foot-bot's in ARGoS).
  void scan(std::span<const RobotState> robots, std::int64_t step, std::span<ObstacleReading> out,
            std::span<double> ranges = {}, std::span<std::uint8_t> robot_hits = {},
            std::span<std::int32_t> robot_ids = {});

  /// Worker threads for scan, in a pool of the sensor's own (default: none, the calling thread
  /// alone; results never depend on it).
  void set_thread_count(int threads);
  /// Splits scans over `pool` (shared with the rest of the step; nullptr = the calling thread
  /// alone). The pool must outlive the sensor's scans.
  void use_pool(WorkerPool* pool);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace swarmbox
