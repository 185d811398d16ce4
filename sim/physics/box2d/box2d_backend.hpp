// Box2dBackend: the `physics: box2d` backend — a Box2dWorld driven by DiffDrive wheels. Commands
// are held for the whole control period (zero-order hold); the period is cut into substeps of
// at most kMaxPhysicsStep, each: traction -> world step -> grip.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "sim/physics/backend.hpp"
#include "sim/physics/box2d/box2d_world.hpp"
#include "sim/physics/box2d/diff_drive.hpp"

namespace swarmbox {

/// Longest Box2D step by default, s. The wheel controller tracks in one substep, so the default
/// control period (0.01 s) needs no further cutting. Halving it halves the transient overlap of
/// robots piling into each other (about 11 mm -> 6 mm in a 30-robot jam) at twice the cost.
inline constexpr double kMaxPhysicsStep = 0.01;

class Box2dBackend final : public Backend {
 public:
  /// For a valid scenario (see Box2dWorld). Control periods are cut into substeps of at most
  /// max_physics_step seconds.
  explicit Box2dBackend(const Scenario& scenario, double max_physics_step = kMaxPhysicsStep);

  std::span<const RobotState> states() const override { return states_; }
  /// `loop` is ignored: Box2D cannot re-evaluate the law inside a step.
  void advance(double dt, std::span<const UnicycleCommand> commands, ClosedLoop& loop) override;
  /// false: commands are held for the whole period (zero-order hold).
  bool evaluates_loop_within_period() const override { return false; }
  BackendCounters counters() const override;

  /// Number of substeps a control period of dt seconds is cut into.
  int substeps(double dt) const;

  /// For tests and the benchmark: the world itself (e.g. to push a body).
  Box2dWorld& world() { return world_; }
  /// Re-reads states() from the bodies (after a test moved one by hand).
  void refresh_states();

 private:
  void refresh_states(std::size_t first, std::size_t last);  ///< robots [first, last)

  double max_physics_step_;  ///< s
  Box2dWorld world_;
  DiffDrive drive_;
  std::vector<RobotState> states_;
  std::vector<double> last_angle_;  ///< Box2D angle at the last refresh, rad
};

/// Box2D world: dynamic robot bodies with force-limited wheels among static obstacles. The
/// scenario must be valid (validate_scenario: e.g. no robots overlapping at the start).
std::unique_ptr<Backend> make_box2d_backend(const Scenario& scenario);

}  // namespace swarmbox
