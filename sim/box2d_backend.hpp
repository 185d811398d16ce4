// Box2dBackend: the `physics: box2d` backend — a Box2dWorld driven by DiffDrive wheels. Commands
// are held for the whole control period (zero-order hold); the period is cut into substeps of
// at most kMaxPhysicsStep, each: traction -> world step -> grip.
#pragma once

#include <span>
#include <vector>

#include "sim/backend.hpp"
#include "sim/box2d_world.hpp"
#include "sim/diff_drive.hpp"

namespace swarmbox {

/// Longest Box2D step, s. The wheel controller tracks in one substep, so the control period
/// (0.01 s by default) needs no further cutting.
inline constexpr double kMaxPhysicsStep = 0.01;

class Box2dBackend final : public Backend {
 public:
  /// Throws InputError (see Box2dWorld).
  explicit Box2dBackend(const Scenario& scenario);

  std::span<const RobotState> states() const override { return states_; }
  /// `loop` is ignored: Box2D cannot re-evaluate the law inside a step.
  void advance(double dt, std::span<const Command> commands, const ClosedLoop& loop) override;
  BackendCounters counters() const override;

  /// Number of substeps a control period of dt seconds is cut into.
  static int substeps(double dt);

  /// For tests and the benchmark: the world itself (e.g. to push a body).
  Box2dWorld& world() { return world_; }
  /// Re-reads states() from the bodies (after a test moved one by hand).
  void refresh_states();

 private:
  Box2dWorld world_;
  DiffDrive drive_;
  std::vector<RobotState> states_;
  std::vector<double> last_angle_;  ///< Box2D angle at the last refresh, rad
};

}  // namespace swarmbox
