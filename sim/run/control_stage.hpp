// Stage 2 of the step, control: Section V's supervisor picks, per robot, the scenario's law or
// avoidance (14); the law's evaluator (a row of the law table, controllers/controller.hpp) gets
// each robot's Observation, built here from the robots' states and this period's neighbour sets.
// The stage is also the closed loop a backend integrates inside a period (ClosedLoop): the same
// commands as functions of the poses, with modes, neighbour sets and held commands fixed.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "controllers/avoidance.hpp"
#include "controllers/controller.hpp"
#include "controllers/supervisor.hpp"
#include "sim/base/worker_pool.hpp"
#include "sim/physics/backend.hpp"
#include "sim/run/neighbour_information.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sensing/graph.hpp"
#include "sim/sensing/ray_sensor.hpp"

namespace swarmbox {

class ControlStage final : public ClosedLoop {
 public:
  /// `within_period`: the backend evaluates the loop inside a control period
  /// (Backend::evaluates_loop_within_period); the stage then holds the branch of the law's
  /// jumping angle (Controller::branch_period) between jumps that the backend locates.
  ControlStage(const Scenario& scenario, const CommunicationGraph& graph, bool within_period);

  /// The stage: modes from the latest obstacle readings (`readings` empty = no sensor, no
  /// avoidance), then every robot's command for the period starting at `time`, s, into
  /// `commands` (kept as the held commands of robots in avoidance for the period). `nearest` is
  /// each robot's nearest robot (for `sensing: nearest`); graph_ is this period's graph. Both
  /// spans must stay valid for the period. `ranges` is the latest scan's beam ranges (robots x
  /// sensor.rays; empty = no sensor) that the law observes (Observation::ranges). `external`, when
  /// not empty, replaces the law for this period: robots not in avoidance get these commands (a
  /// controller outside swarmbox, e.g. in Python).
  void run(std::span<const RobotState> states, std::span<const ObstacleReading> readings,
           std::span<const double> ranges, std::span<const int> nearest, double time,
           std::span<UnicycleCommand> commands, std::span<const UnicycleCommand> external = {});

  /// Robot i's Observation as the law would see it at these states for the period starting at
  /// `time`, with these inputs (as for run); no branch held (NeighbourView::branch NaN). Its
  /// neighbours are written to `neighbours`, which must hold most_neighbours() views.
  Observation observe(std::span<const RobotState> states, std::span<const double> ranges,
                      std::span<const int> nearest, double time, int i,
                      std::span<NeighbourView> neighbours) const;
  /// The most neighbours one robot can observe.
  std::size_t most_neighbours() const { return most_neighbours_; }
  /// Splits the law's evaluation over `pool` (nullptr = the calling thread alone); the
  /// commands are the same either way. The pool must outlive the stage's use.
  void use_pool(WorkerPool* pool);
  /// Beam angles of the sensor, rad from the heading (Observation::ray_angles).
  std::span<const double> ray_angles() const { return ray_angles_; }
  /// The latest scan's robot marks (Observation::robot_hits; robots x beams like `ranges`),
  /// given once: the buffer must stay valid and is read at every run and observe.
  void use_robot_hits(std::span<const std::uint8_t> robot_hits) { robot_hits_ = robot_hits; }
  /// The latest scan's robot ids (Observation::robot_ids; robots x beams like `ranges`).
  void use_robot_ids(std::span<const std::int32_t> robot_ids) { robot_ids_ = robot_ids; }

  /// What the backend is told to hold: `commands` itself, or with noise.wheel_std the commands
  /// as each robot's noisy wheels carry them out this period (in the stage's own buffer).
  std::span<const UnicycleCommand> actuated(std::span<const UnicycleCommand> commands);

  bool avoiding(int robot) const { return avoiding_[robot] != 0; }
  std::int64_t avoidance_switches() const { return avoidance_switches_; }
  double time_in_avoidance() const { return time_in_avoidance_; }  ///< s, summed over robots

  // ClosedLoop
  void commands(std::span<const RobotState> states, std::span<UnicycleCommand> out) const override;
  void commands_at_headings(std::span<const RobotState> states, std::span<const double> cos_theta,
                            std::span<const double> sin_theta,
                            std::span<UnicycleCommand> out) const override;
  bool jump_due(std::span<const RobotState> states) const override;
  void rebranch(std::span<const RobotState> states) override;

 private:
  /// visit(i, observe) for every robot i while it returns true; observe(i) is robot i's
  /// Observation at these states (its neighbours live in views_ until the next call).
  /// Robots [first, last) only, with neighbour scratch number `scratch` (one per pool thread).
  /// The cosine and sine of every state's heading, when the caller has them (both empty = not).
  struct Headings {
    std::span<const double> cos_theta, sin_theta;
  };
  template <class Visit>
  void for_each_robot(std::span<const RobotState> states, Visit&& visit, std::size_t first = 0,
                      std::size_t last = static_cast<std::size_t>(-1), std::size_t scratch = 0,
                      Headings headings = {}) const;
  /// Strategy cbf: every robot's command through the safety filter (controllers/avoidance.hpp).
  void filter(std::span<const RobotState> states, std::span<UnicycleCommand> commands);
  /// Strategy cbf: which of each robot's edges its law sees at rest this period (relaxed_): the
  /// occluded ones (avoidance.occlusion), and all of an escaping robot's (avoidance.escape_after).
  void relax_edges(std::span<const RobotState> states);
  /// Every robot's command at these states: the law's, or the held one in avoidance.
  void law_commands(std::span<const RobotState> states, std::span<UnicycleCommand> out,
                    Headings headings = {}) const;
  /// law_commands() for robots [first, last) only, with neighbour scratch number `scratch`.
  void law_block(std::span<const RobotState> states, std::span<UnicycleCommand> out,
                 Headings headings, std::size_t scratch, std::size_t first, std::size_t last) const;
  /// Section V's supervisor for robots [first, last): their modes from the readings, law (14)'s
  /// command into `commands` for those in avoidance, and the block's counts into
  /// block_counts_[b].
  void supervise_block(std::span<const RobotState> states,
                       std::span<const ObstacleReading> readings,
                       std::span<UnicycleCommand> commands, std::size_t b, std::size_t first,
                       std::size_t last);
  /// rebranch() for robots [first, last) only (branch_ already sized), with scratch `scratch`;
  /// the angles of edges [0, known) may be taken from remembered_ (remembered_edges()).
  void rebranch_block(std::span<const RobotState> states, std::size_t first, std::size_t last,
                      std::size_t scratch, std::size_t known);
  /// How many of the last jump_due()'s angles (edges [0, n)) hold at these states: all it
  /// computed when it was asked at the same poses, else 0. Forgets them (they are used once).
  /// Controller::branch_angle of the paper's laws (the only ones that hold a branch) reads the
  /// two robots' positions only, so the angle at the same poses is the same whatever else the
  /// observation carries (its time: the next period starts at the poses the last one ended at).
  std::size_t remembered_edges(std::span<const RobotState> states) const;

  const Scenario& scenario_;
  const CommunicationGraph& graph_;
  const LawDefinition& law_;
  const std::unique_ptr<const Controller> controller_;
  const bool nearest_sensing_;  // sense the nearest robot rather than the graph row
  const double branch_period_;  // rad; 0 = the law has no jumping angle
  const bool hold_branches_;    // the backend integrates inside a period and the law jumps
  const double c_, spacing_;    // of `sensing: nearest` (controller.c and its square root)
  const SupervisorParameters supervisor_params_;
  const bool cbf_;  // avoidance.strategy cbf: the safety filter on every robot's command
  const SafetyFilterParameters filter_params_;
  std::vector<double> body_radii_;  // each robot's body radius with robots.groups; else empty

  // This period's inputs.
  double time_ = 0.0;
  std::span<const int> nearest_;
  std::span<const UnicycleCommand> held_;
  std::span<const double> ranges_;
  std::vector<double> branch_;  // per sensed edge (graph edge, or robot for nearest), rad
  // The raw angles (and neighbour) of the edges [0, remembered_edges_) that the last
  // jump_due() computed, at remembered_poses_ (one per robot); rebranch() reuses them
  // at the same poses. Not with `noise` / `comm` (info_.active(): noisy, step-keyed views).
  struct RememberedAngle {
    double angle;
    int robot, id;  // the edge robot <- id
  };
  mutable std::vector<RememberedAngle> remembered_;
  mutable std::vector<Pose> remembered_poses_;
  mutable std::size_t remembered_edges_ = 0;

  // Per-robot state of the supervisor.
  std::vector<SupervisorState> supervisors_;
  std::vector<char> avoiding_;
  std::vector<AvoidanceState> filters_;   // strategy cbf: per robot
  const bool occlusion_;                  // strategy cbf: occluded edges at rest
  const EscapeParameters escape_params_;  // strategy cbf: deadlock escape
  std::vector<EscapeState> escapes_;      // strategy cbf: per robot
  // Strategy cbf: per robot, most_neighbours() flags, 1 = that neighbour (in observation order)
  // is seen at its spacing this period; empty when nothing is ever relaxed.
  std::vector<char> relaxed_;
  std::int64_t avoidance_switches_ = 0;
  double time_in_avoidance_ = 0.0;

  // Scratch for one robot's neighbours, sized once for the most a robot can have, one per pool
  // thread (use_pool). The fields the law's frame does not observe are NaN from the start and
  // never written.
  const std::size_t most_neighbours_;
  mutable std::vector<NeighbourView> views_;
  WorkerPool* pool_ = nullptr;
  // Per block of the supervisor's pass: its avoidance switches and avoiding robots.
  std::vector<std::pair<std::int64_t, std::int64_t>> block_counts_ =
      std::vector<std::pair<std::int64_t, std::int64_t>>(1);
  std::vector<double> ray_angles_;            // of the sensor's beams; empty without a sensor
  std::span<const std::uint8_t> robot_hits_;  // robots x beams, or empty (use_robot_hits)
  std::span<const std::int32_t> robot_ids_;   // robots x beams, or empty (use_robot_ids)
  // Observation::heard_by: the fixed graph's rows transposed (robot j's hearers are
  // hearers_[hearer_offsets_[j] ...]); empty without a sensor or with a changing graph.
  std::vector<int> hearer_offsets_, hearers_;

  // `noise` and `comm`: held messages, delay line and draws (inactive when all are zero).
  NeighbourInformation info_;
  std::vector<UnicycleCommand> actuated_;  // noise.wheel_std: the commands the wheels carry out
};

}  // namespace swarmbox
