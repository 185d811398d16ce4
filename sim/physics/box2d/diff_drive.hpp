// DiffDrive: a differential-drive robot's two force-limited wheels acting on its Box2D body.
//
// Each physics substep of h seconds:
//   1. traction (before the world step): at each wheel, at +-b/2 along the body's left normal, a
//      force along the heading that would bring that wheel's forward speed to its target in one
//      substep (solving the body's mass and inertia together), capped at max_wheel_force
//      (model.traction: with brake_first a force against the motion is served first from both
//      wheels' limits and the turn gets the rest; independent clips each wheel on its own);
//   2. grip (after the world step): at each wheel an impulse along the normal that cancels the
//      wheel's sideways speed, capped at lateral_friction * (m/2) * g * h — the nonholonomic
//      constraint; past the cap the wheel skids and a skid event is counted when it starts.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <span>
#include <vector>

#include "sim/base/worker_pool.hpp"
#include "sim/physics/backend.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// Standard gravity for the wheels' normal load, m/s^2.
inline constexpr double kGravity = 9.81;

/// Wheel rim speeds, m/s.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

/// v_L = u - omega b/2, v_R = u + omega b/2 within max_wheel_speed as model.saturation says:
/// curvature: both scaled down together when either exceeds the limit, so the curvature
/// omega/u of the command is kept; turn_first: turn_first_limited (backend.hpp); group: as
/// curvature for this one command (DiffDrive scales the whole team by group_scale; with mixed
/// robots by the smallest of the robots' factors, each from its own limit and wheel base).
WheelSpeeds wheel_speeds(const UnicycleCommand& command, const RobotModel& model);

/// The body velocity (u, omega) the wheel speeds give.
UnicycleCommand body_velocity(const WheelSpeeds& wheels, const RobotModel& model);

class DiffDrive {
 public:
  /// Every robot's wheels are those of its own model (scenario.robot_model).
  explicit DiffDrive(const Scenario& scenario);

  /// Stage 1 of a substep: traction forces toward the commanded wheel speeds. With a `pool`
  /// the bodies are split over its threads (each touches only its own body: the same forces).
  void apply_traction(std::span<b2Body* const> bodies, std::span<const UnicycleCommand> commands,
                      double h, WorkerPool* pool = nullptr);
  /// Stage 2 of a substep, after the world step: lateral grip impulses (and skid counting; per
  /// block, then added up in block order: the same counts for any split).
  void apply_grip(std::span<b2Body* const> bodies, double h, WorkerPool* pool = nullptr);

  std::int64_t skid_events() const { return skid_events_; }
  /// Largest sideways speed left at a body centre after grip, m/s.
  double max_slip() const { return max_slip_; }

 private:
  /// Robot i's traction (the team's factor `scale` under saturation: group).
  void drive_one(std::size_t i, b2Body& body, const UnicycleCommand& command, double scale,
                 double h) const;

  /// One model per group (one without groups) and each robot's index into it.
  std::vector<RobotModel> models_;
  std::vector<int> model_of_;
  /// saturation: group with more than one model: the team's factor is the smallest of each
  /// robot's own (its limit over its fastest wheel).
  bool group_ = false;
  std::vector<std::uint8_t> skidding_;  ///< per wheel (2 per robot): grip saturated last substep
  std::int64_t skid_events_ = 0;
  double max_slip_ = 0.0;
  struct BlockTally {  ///< one block's share of a grip pass
    std::int64_t skid_events = 0;
    double max_slip = 0.0;
  };
  std::vector<BlockTally> tallies_;  ///< per pool block (sized once)
};

}  // namespace swarmbox
