#include "sim/physics/box2d/box2d_backend.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>

#include "sim/base/worker_pool.hpp"
#include "sim/physics/box2d/box2d_convert.hpp"

namespace swarmbox {

Box2dBackend::Box2dBackend(const Scenario& scenario, double max_physics_step)
    : max_physics_step_(max_physics_step),
      world_(scenario),
      drive_(scenario),
      states_(static_cast<std::size_t>(scenario.robot_count())),
      last_angle_(static_cast<std::size_t>(scenario.robot_count())) {
  assert(max_physics_step > 0.0);
  for (std::size_t i = 0; i < states_.size(); ++i) {
    states_[i].theta = scenario.poses[i].theta;
    last_angle_[i] = static_cast<double>(world_.robot(static_cast<int>(i))->GetAngle());
  }
  refresh_states();
}

int Box2dBackend::substeps(double dt) const {
  return std::max(1, static_cast<int>(std::ceil(dt / max_physics_step_ - 1e-9)));
}

void Box2dBackend::advance(double dt, std::span<const UnicycleCommand> commands, ClosedLoop&) {
  assert(commands.size() == states_.size());
  assert(dt > 0.0);
  const int n = substeps(dt);
  const double h = dt / n;
  const auto& bodies = world_.robots();
  if (profiling_) {  // the same passes, act timed apart from physics
    using Clock = std::chrono::steady_clock;
    const auto cpu = [] {
      timespec now{};
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
      return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
    };
    for (int s = 0; s < n; ++s) {
      const Clock::time_point start = Clock::now();
      const double cpu_start = cpu();
      drive_.apply_traction(bodies, commands, h, pool_);
      const Clock::time_point traction = Clock::now();
      const double cpu_traction = cpu();
      physics_begins();  // (outside act's times: what starts is not act)
      world_.step(h);
      const Clock::time_point stepped = Clock::now();
      const double cpu_stepped = cpu();
      drive_.apply_grip(bodies, h, pool_);
      act_seconds_ += std::chrono::duration<double>(traction - start).count() +
                      std::chrono::duration<double>(Clock::now() - stepped).count();
      act_cpu_seconds_ += (cpu_traction - cpu_start) + (cpu() - cpu_stepped);
    }
    refresh_states();
    beside_start_ = nullptr;
    return;
  }
  for (int s = 0; s < n; ++s) {
    drive_.apply_traction(bodies, commands, h, pool_);  // act
    physics_begins();                                   // work beside the physics starts
    world_.step(h);                                     // physics
    drive_.apply_grip(bodies, h, pool_);                // the wheels' sideways grip
  }
  refresh_states();
  beside_start_ = nullptr;
}

void Box2dBackend::refresh_states() {
  if (pool_) {  // (each robot's state is its own)
    pool_->for_blocks(states_.size(), 512, [&](std::size_t, std::size_t first, std::size_t last) {
      refresh_states(first, last);
    });
    return;
  }
  refresh_states(0, states_.size());
}

void Box2dBackend::refresh_states(std::size_t first, std::size_t last) {
  for (std::size_t i = first; i < last; ++i) {
    const b2Body& body = *world_.robot(static_cast<int>(i));
    RobotState& state = states_[i];
    const Eigen::Vector2d position = to_eigen(body.GetPosition());
    const double angle = static_cast<double>(body.GetAngle());
    // Box2D's angle is continuous already; theta accumulates its changes in doubles, so it
    // stays unwrapped even if the float angle were ever renormalised by a whole turn.
    double turned = angle - last_angle_[i];
    if (std::abs(turned) > std::numbers::pi)
      turned = std::remainder(turned, 2.0 * std::numbers::pi);
    state.theta += turned;
    last_angle_[i] = angle;
    const b2Rot& q = body.GetTransform().q;
    const Eigen::Vector2d heading(static_cast<double>(q.c), static_cast<double>(q.s));
    const Eigen::Vector2d velocity = to_eigen(body.GetLinearVelocity());
    state.x = position.x();
    state.y = position.y();
    state.u = velocity.dot(heading);
    state.omega = static_cast<double>(body.GetAngularVelocity());
    state.slip = velocity.dot(Eigen::Vector2d(-heading.y(), heading.x()));
  }
}

BackendCounters Box2dBackend::counters() const {
  BackendCounters counters;
  counters.robot_contacts = world_.contacts().robot_contacts;
  counters.obstacle_contacts = world_.contacts().obstacle_contacts;
  counters.skid_events = drive_.skid_events();
  counters.max_slip = drive_.max_slip();
  return counters;
}

std::unique_ptr<Backend> make_box2d_backend(const Scenario& scenario) {
  return std::make_unique<Box2dBackend>(scenario);
}

}  // namespace swarmbox
