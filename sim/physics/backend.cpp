#include "sim/physics/backend.hpp"

#include <algorithm>
#include <cmath>

#include "sim/physics/box2d/box2d_backend.hpp"
#include "sim/physics/kinematic/kinematic_backend.hpp"

namespace swarmbox {

UnicycleCommand turn_first_limited(const UnicycleCommand& command, double max_wheel_speed,
                                   double half_wheel_base) {
  const double max_omega = max_wheel_speed / half_wheel_base;
  const double omega = std::clamp(command.omega, -max_omega, max_omega);
  const double room = std::max(0.0, max_wheel_speed - std::abs(omega) * half_wheel_base);
  return {std::clamp(command.u, -room, room), omega};
}

double group_scale(std::span<const UnicycleCommand> commands, double max_wheel_speed,
                   double half_wheel_base) {
  double largest = 0.0;
  for (const UnicycleCommand& c : commands)
    largest = std::max(largest, std::abs(c.u) + std::abs(c.omega) * half_wheel_base);
  return largest > max_wheel_speed ? max_wheel_speed / largest : 1.0;
}

std::unique_ptr<Backend> make_backend(const Scenario& scenario) {
  switch (scenario.physics) {
    case Physics::box2d:
      return make_box2d_backend(scenario);
    case Physics::kinematic:
      return make_kinematic_backend(scenario);
  }
  return nullptr;
}

}  // namespace swarmbox
