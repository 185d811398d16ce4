// What a robot knows of its neighbours when `noise` and `comm` are set (docs/noise.md): the
// messages it last received (comm.dropout), how old they are (comm.delay, a ring buffer of past
// states), and the noise of each measurement (noise.range_std, bearing_std, heading_std) and of
// each wheel (noise.wheel_std). Every draw is a pure function of (seed, robot, purpose, counter)
// (sim/base/random.hpp), so adding a robot never changes another's noise and nothing depends on
// the order robots are evaluated in. All storage is sized once: the step loop does not allocate.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "controllers/controller.hpp"
#include "sim/physics/backend.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sensing/graph.hpp"

namespace swarmbox {

/// One neighbour's information as robot i holds it.
struct HeldMessage {
  /// The state it came from was the one at the start of this control step (step - delay when it
  /// arrived); it also keys the message's measurement noise, so a kept message keeps its noise.
  std::int64_t step = 0;
  /// Inertial laws: the neighbour's world position then, m. Local laws: its position in robot
  /// i's frame then, m. When `fresh`, the law sees the current state instead.
  Eigen::Vector2d value{0.0, 0.0};
  double spacing = 0.0;  ///< this edge's desired distance, m (of the current graph row)
  double c = 0.0;        ///< spacing^2, m^2
  int id = -1;           ///< the neighbour j
  /// Received this period without delay: the law sees the neighbour's current state (also at
  /// the poses a backend evaluates inside the period).
  bool fresh = false;
};

/// Range and bearing noise of one measurement, applied to a relative position `d` (either frame):
/// the measured vector has length max(0, |d| + range) and direction angle(d) + bearing.
inline Eigen::Vector2d noisy_relative(const Eigen::Vector2d& d, double range, double bearing) {
  const double rho = std::max(0.0, d.norm() + range);
  const double b = std::atan2(d.y(), d.x()) + bearing;
  return {rho * std::cos(b), rho * std::sin(b)};
}

/// Counter of a per-(period, neighbour) draw.
constexpr std::uint64_t edge_counter(std::int64_t step, int neighbour) {
  return (static_cast<std::uint64_t>(step) << 32) | static_cast<std::uint32_t>(neighbour);
}

class NeighbourInformation {
 public:
  /// `capacity`: the most neighbours a robot can sense at once (graph row or nearest robot).
  /// `inertial`: the law's ObservationFrame.
  NeighbourInformation(const Scenario& scenario, std::size_t capacity, bool inertial);

  /// Whether neighbour observations differ from the exact current ones at all.
  bool active() const { return active_; }
  /// Whether messages are held (comm set): observations then come from messages(i).
  bool holds_messages() const { return holds_; }

  /// Start of control step `step`: records the states for the delay line and lets every robot
  /// receive this period's messages from the robots it senses (`graph` rows, or `nearest` when
  /// non-empty).
  void receive(std::int64_t step, std::span<const RobotState> states,
               const CommunicationGraph& graph, std::span<const int> nearest);

  /// Robot i's held messages, in the order of its current row (neighbours never heard left out).
  std::span<const HeldMessage> messages(int i) const {
    return {held_.data() + static_cast<std::size_t>(i) * capacity_,
            static_cast<std::size_t>(count_[i])};
  }

  /// Noise of robot i's measurement of neighbour `id` from the state of step `step`: (range m,
  /// bearing rad); zero when noise.range_std and bearing_std are.
  Eigen::Vector2d measurement_noise(int i, int id, std::int64_t step) const;
  /// Noise of robot i's heading measurement in the current period, rad.
  double heading_noise(int i) const;
  /// The current control step (of the last receive(), or of set_step()).
  std::int64_t step() const { return step_; }
  void set_step(std::int64_t step) { step_ = step; }

  /// Whether noise.wheel_std is set.
  bool wheel_noise() const { return wheel_std_ > 0.0; }
  /// `command` as the wheels of robot i carry it out this period: each wheel speed u -+ omega b/2
  /// times (1 + wheel_std * N(0, 1)), one draw per wheel per period.
  UnicycleCommand actuated(int i, const UnicycleCommand& command) const;

 private:
  const std::uint64_t seed_;
  const NoiseSpec noise_;
  const double dropout_;
  const std::int64_t delay_;  // control steps
  const double wheel_std_, wheel_base_;
  std::vector<double> wheel_bases_;  // each robot's (robots.groups); empty = wheel_base_
  const bool inertial_, active_, holds_;
  const int n_;
  const std::size_t capacity_;
  const double nearest_c_, nearest_spacing_;  // of `sensing: nearest` (controller.c)
  std::int64_t step_ = 0;
  std::vector<RobotState> history_;  // (delay + 1) x n states, slot = step % (delay + 1)
  std::vector<HeldMessage> held_;    // n x capacity
  std::vector<int> count_;           // per robot
  std::vector<HeldMessage> row_;     // one robot's new messages
};

}  // namespace swarmbox
