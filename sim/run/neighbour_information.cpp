#include "sim/run/neighbour_information.hpp"

#include <algorithm>
#include <cmath>

#include "sim/base/random.hpp"

namespace swarmbox {

NeighbourInformation::NeighbourInformation(const Scenario& scenario, std::size_t capacity,
                                           bool inertial)
    : seed_(scenario.seed),
      noise_(scenario.noise),
      dropout_(scenario.comm.dropout),
      delay_(scenario.delay_steps()),
      wheel_std_(scenario.noise.wheel_std),
      wheel_base_(scenario.model.wheel_base),
      inertial_(inertial),
      active_(scenario.noise.neighbours() || scenario.noise.heading_std > 0.0 ||
              scenario.comm.any()),
      holds_(scenario.comm.any()),
      n_(scenario.robot_count()),
      capacity_(std::max<std::size_t>(1, capacity)),
      nearest_c_(scenario.controller.c),
      nearest_spacing_(std::sqrt(scenario.controller.c)) {
  if (scenario.mixed())
    for (int i = 0; i < n_; ++i) wheel_bases_.push_back(scenario.robot_model(i).wheel_base);
  if (!holds_) return;
  history_.resize(static_cast<std::size_t>(delay_ + 1) * static_cast<std::size_t>(n_));
  held_.resize(static_cast<std::size_t>(n_) * capacity_);
  count_.assign(static_cast<std::size_t>(n_), 0);
  row_.resize(capacity_);
}

void NeighbourInformation::receive(std::int64_t step, std::span<const RobotState> states,
                                   const CommunicationGraph& graph, std::span<const int> nearest) {
  step_ = step;
  if (!holds_) return;
  const auto slot_of = [&](std::int64_t k) {
    return static_cast<std::size_t>(k % (delay_ + 1)) * static_cast<std::size_t>(n_);
  };
  std::copy(states.begin(), states.end(), history_.begin() + slot_of(step));
  // The state a message sent now carries: delay steps old (the initial state before t = delay).
  const std::int64_t sent = std::max<std::int64_t>(0, step - delay_);
  const RobotState* then = history_.data() + slot_of(sent);
  const bool fresh = delay_ == 0;
  for (int i = 0; i < n_; ++i) {
    const int* ids;
    const double* spacing;
    const double* c;
    std::size_t count;
    double nearest_c = 0.0, nearest_spacing = 0.0;
    if (!nearest.empty()) {
      ids = nearest.data() + i;
      count = nearest[i] >= 0 ? 1 : 0;
      // `sensing: nearest` has one c for every robot: the graph's default (controller.c).
      nearest_spacing = nearest_spacing_;
      nearest_c = nearest_c_;
      spacing = &nearest_spacing;
      c = &nearest_c;
    } else {
      const auto row = graph.neighbours(i);
      ids = row.data();
      count = row.size();
      spacing = graph.edge_spacing(i).data();
      c = graph.edge_c(i).data();
    }
    HeldMessage* old = held_.data() + static_cast<std::size_t>(i) * capacity_;
    const int old_count = count_[i];
    int kept = 0;
    for (std::size_t e = 0; e < count; ++e) {
      const int j = ids[e];
      const bool delivered = dropout_ <= 0.0 || random_uniform(seed_, static_cast<std::uint64_t>(i),
                                                               RandomPurpose::comm_dropout,
                                                               edge_counter(step, j)) >= dropout_;
      HeldMessage m;
      if (delivered) {
        m.step = sent;
        m.fresh = fresh;
        const RobotState& other = then[j];
        if (inertial_) {
          m.value = {other.x, other.y};
        } else {
          const RobotState& me = then[i];
          const double ct = std::cos(me.theta), st = std::sin(me.theta);
          const double dx = other.x - me.x, dy = other.y - me.y;
          m.value = {ct * dx + st * dy, -st * dx + ct * dy};
        }
      } else {
        // Lost: keep the last message from j (the same slot first: static rows do not move).
        const HeldMessage* found = nullptr;
        if (e < static_cast<std::size_t>(old_count) && old[e].id == j) {
          found = &old[e];
        } else {
          for (int k = 0; k < old_count; ++k)
            if (old[k].id == j) {
              found = &old[k];
              break;
            }
        }
        if (!found) continue;  // never heard from j: left out of the observation
        m = *found;
        m.fresh = false;  // from now on the state it carried, no longer the current one
      }
      m.id = j;
      m.spacing = spacing[e];
      m.c = c[e];
      row_[static_cast<std::size_t>(kept++)] = m;
    }
    std::copy(row_.begin(), row_.begin() + kept, old);
    count_[i] = kept;
  }
}

Eigen::Vector2d NeighbourInformation::measurement_noise(int i, int id, std::int64_t step) const {
  const std::uint64_t counter = edge_counter(step, id);
  const auto robot = static_cast<std::uint64_t>(i);
  return {
      noise_.range_std > 0.0
          ? noise_.range_std * random_gaussian(seed_, robot, RandomPurpose::range_noise, counter)
          : 0.0,
      noise_.bearing_std > 0.0
          ? noise_.bearing_std *
                random_gaussian(seed_, robot, RandomPurpose::bearing_noise, counter)
          : 0.0};
}

double NeighbourInformation::heading_noise(int i) const {
  if (noise_.heading_std <= 0.0) return 0.0;
  return noise_.heading_std * random_gaussian(seed_, static_cast<std::uint64_t>(i),
                                              RandomPurpose::heading_noise,
                                              static_cast<std::uint64_t>(step_));
}

UnicycleCommand NeighbourInformation::actuated(int i, const UnicycleCommand& command) const {
  const auto robot = static_cast<std::uint64_t>(i);
  const auto counter = static_cast<std::uint64_t>(step_);
  const double left_factor =
      1.0 + wheel_std_ * random_gaussian(seed_, robot, RandomPurpose::wheel_noise, 2 * counter);
  const double right_factor =
      1.0 + wheel_std_ * random_gaussian(seed_, robot, RandomPurpose::wheel_noise, 2 * counter + 1);
  const double wheel_base =
      wheel_bases_.empty() ? wheel_base_ : wheel_bases_[static_cast<std::size_t>(i)];
  const double half = 0.5 * wheel_base * command.omega;
  const double left = (command.u - half) * left_factor;
  const double right = (command.u + half) * right_factor;
  return {0.5 * (left + right), (right - left) / wheel_base};
}

}  // namespace swarmbox
