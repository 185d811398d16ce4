// The seam between the step loop and the physics. Two backends plug in here: `kinematic` (the
// paper's model (1), integrated exactly) and `box2d` (bodies, wheels, contacts). The step loop
// (simulation.cpp) owns sense and control; a backend does act + physics and reports state and
// its own event counts. Nothing in the step loop asks which backend it has.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "controllers/controller.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

class WorkerPool;

/// A robot's state as the step loop and controllers see it (doubles, world frame).
struct RobotState {
  double x = 0.0;      ///< m
  double y = 0.0;      ///< m
  double theta = 0.0;  ///< rad, unwrapped (continuous through +-pi)
  double u = 0.0;      ///< achieved forward speed, m/s
  double omega = 0.0;  ///< achieved turn rate, rad/s
  double slip = 0.0;   ///< achieved lateral speed at the body centre, m/s (0 for kinematic)
};

/// The closed loop as a function of the robots' poses, for backends that integrate the law
/// continuously inside a control period (kinematic). Neighbour sets and avoidance modes are
/// those chosen in the step's sense stage; only the poses vary.
class ClosedLoop {
 public:
  virtual ~ClosedLoop() = default;
  /// Writes the command of every robot for poses (x, y, theta) given in `states`.
  virtual void commands(std::span<const RobotState> states,
                        std::span<UnicycleCommand> out) const = 0;
  /// The same, given each pose's heading cosine and sine (cos_theta[i] = cos(states[i].theta),
  /// sin_theta[i] likewise), which the caller computes anyway: a loop may use them rather than
  /// compute them again (the same numbers, so the same commands). Default: commands().
  virtual void commands_at_headings(std::span<const RobotState> states,
                                    std::span<const double> /*cos_theta*/,
                                    std::span<const double> /*sin_theta*/,
                                    std::span<UnicycleCommand> out) const {
    commands(states, out);
  }
  /// The loop holds the branch of its discontinuous terms (the jump of eq. (4)'s bearing when a
  /// neighbour crosses a ray) so that it is smooth between rebranch() calls. An integrator asks
  /// whether a jump is due at these poses, locates it in time, then takes it with rebranch().
  /// Loops without discontinuous terms keep these defaults.
  virtual bool jump_due(std::span<const RobotState> /*states*/) const { return false; }
  virtual void rebranch(std::span<const RobotState> /*states*/) {}
};

/// Event counters a backend accumulates over the run.
struct BackendCounters {
  /// robot-robot begin-contacts (kinematic: footprint overlaps that begin, as it has no contacts)
  std::int64_t robot_contacts = 0;
  std::int64_t obstacle_contacts = 0;  ///< robot-obstacle (and wall) begin-contacts
  std::int64_t skid_events = 0;        ///< wheels entering lateral-grip saturation
  double max_slip = 0.0;               ///< m/s, largest lateral speed seen
};

class Backend {
 public:
  virtual ~Backend() = default;
  /// State of every robot now (index = robot id).
  virtual std::span<const RobotState> states() const = 0;
  /// Act + physics: hold `commands` (computed from states() at the start of the step) for dt.
  /// A backend may re-evaluate `loop` at intermediate poses (the kinematic one does).
  virtual void advance(double dt, std::span<const UnicycleCommand> commands, ClosedLoop& loop) = 0;
  /// Whether advance() evaluates `loop` at poses inside the control period (the kinematic
  /// backend integrates the closed loop). If not, the law is evaluated once per period, at its
  /// start, and has no discontinuity inside a period to hold a branch of.
  virtual bool evaluates_loop_within_period() const = 0;
  /// The events counted since the start (including at the initial state).
  virtual BackendCounters counters() const = 0;

  /// With profiling on, advance() adds the (wall and process CPU) seconds it spends in act (box2d:
  /// the wheels' traction and grip) to act_seconds(); the rest of advance() is physics. A backend
  /// whose act is not a separate pass (kinematic: the command is the derivative it integrates)
  /// leaves it at 0.
  void set_profiling(bool on) { profiling_ = on; }
  /// Splits advance()'s per-robot passes over `pool` (box2d: traction, grip, reading the states
  /// back; nullptr = the calling thread alone). Each robot's result is its own, so the states
  /// never depend on the pool. The pool must outlive the backend's advances.
  void use_pool(WorkerPool* pool) { pool_ = pool; }
  double act_seconds() const { return act_seconds_; }
  double act_cpu_seconds() const { return act_cpu_seconds_; }  ///< of the whole process
  /// The next advance() calls start(context) once, when its act pass is done and its
  /// single-threaded physics begins (box2d: right before the first b2World::Step; kinematic: at
  /// the start of its advance), so that work the caller hands to a worker runs beside that step.
  /// A backend without such a point would never call it: the caller clears the hook after
  /// advance() (nullptr) and does the work itself.
  void start_beside_physics(void (*start)(void*), void* context) {
    beside_start_ = start;
    beside_context_ = context;
  }

 protected:
  /// advance(): call the hook start_beside_physics() set, if any (once).
  void physics_begins() {
    if (!beside_start_) return;
    void (*start)(void*) = beside_start_;
    beside_start_ = nullptr;
    start(beside_context_);
  }
  void (*beside_start_)(void*) = nullptr;
  void* beside_context_ = nullptr;

  bool profiling_ = false;
  WorkerPool* pool_ = nullptr;
  double act_seconds_ = 0.0;
  double act_cpu_seconds_ = 0.0;
};

/// WheelSaturation::turn_first: omega clipped to +-max_wheel_speed / half_wheel_base, then u
/// clipped to the wheel speed left, max_wheel_speed - |omega| half_wheel_base (its sign kept).
/// Within the limit the command is returned unchanged.
UnicycleCommand turn_first_limited(const UnicycleCommand& command, double max_wheel_speed,
                                   double half_wheel_base);

/// WheelSaturation::group: the largest factor s <= 1 with |s u_i| + |s omega_i| half_wheel_base
/// <= max_wheel_speed for every command i (1 when all are within the limit).
double group_scale(std::span<const UnicycleCommand> commands, double max_wheel_speed,
                   double half_wheel_base);

/// The backend the scenario asks for (`physics`): kinematic/kinematic_backend.hpp or
/// box2d/box2d_backend.hpp. The scenario must be valid (the loader's validate_scenario: e.g. no
/// robots overlapping at the start for box2d).
std::unique_ptr<Backend> make_backend(const Scenario& scenario);

}  // namespace swarmbox
