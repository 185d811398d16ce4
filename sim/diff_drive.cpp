#include "sim/diff_drive.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sim/box2d_convert.hpp"

namespace swarmbox {

WheelSpeeds wheel_speeds(const Command& command, const RobotModel& model) {
  const double half = 0.5 * model.wheel_base;
  WheelSpeeds wheels{command.u - command.omega * half, command.u + command.omega * half};
  const double fastest = std::max(std::abs(wheels.left), std::abs(wheels.right));
  if (fastest > model.max_wheel_speed) {
    const double scale = model.max_wheel_speed / fastest;
    wheels.left *= scale;
    wheels.right *= scale;
  }
  return wheels;
}

Command body_velocity(const WheelSpeeds& wheels, const RobotModel& model) {
  return {0.5 * (wheels.left + wheels.right), (wheels.right - wheels.left) / model.wheel_base};
}

DiffDrive::DiffDrive(const RobotModel& model, int robot_count)
    : model_(model), skidding_(2 * static_cast<std::size_t>(robot_count), 0) {}

namespace {

struct Frame {
  Eigen::Vector2d heading;  // unit, along the body x axis
  Eigen::Vector2d left;     // unit, the body's left normal
  Eigen::Vector2d origin;   // body origin (the robot centre), m
};

Frame frame_of(const b2Body& body) {
  const double angle = static_cast<double>(body.GetAngle());
  const Eigen::Vector2d heading(std::cos(angle), std::sin(angle));
  return {heading, Eigen::Vector2d(-heading.y(), heading.x()), to_eigen(body.GetPosition())};
}

}  // namespace

void DiffDrive::apply_traction(std::span<b2Body* const> bodies, std::span<const Command> commands,
                               double h) {
  assert(bodies.size() == commands.size());
  const double half = 0.5 * model_.wheel_base;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    b2Body& body = *bodies[i];
    const WheelSpeeds target = wheel_speeds(commands[i], model_);
    // A resting robot told to rest stays asleep (Box2D skips sleeping bodies).
    if (!body.IsAwake() && target.left == 0.0 && target.right == 0.0) continue;
    const Frame f = frame_of(body);
    const Eigen::Vector2d left_wheel = f.origin + half * f.left;
    const Eigen::Vector2d right_wheel = f.origin - half * f.left;
    const double left_speed =
        to_eigen(body.GetLinearVelocityFromWorldPoint(to_b2(left_wheel))).dot(f.heading);
    const double right_speed =
        to_eigen(body.GetLinearVelocityFromWorldPoint(to_b2(right_wheel))).dot(f.heading);
    // Forces (F_L, F_R) with (F_L + F_R) h / m = change of u and (F_R - F_L) (b/2) h / I =
    // change of omega bring both wheels to their targets in one substep.
    const double mass = static_cast<double>(body.GetMass());
    const double inertia = static_cast<double>(body.GetInertia()) -
                           mass * static_cast<double>(body.GetLocalCenter().LengthSquared());
    const double du = 0.5 * ((target.left - left_speed) + (target.right - right_speed));
    const double domega =
        ((target.right - right_speed) - (target.left - left_speed)) / model_.wheel_base;
    const double sum = mass * du / h;
    const double difference = inertia * domega / (half * h);
    const double cap = model_.max_wheel_force;
    const double left_force = std::clamp(0.5 * (sum - difference), -cap, cap);
    const double right_force = std::clamp(0.5 * (sum + difference), -cap, cap);
    body.ApplyForce(to_b2(left_force * f.heading), to_b2(left_wheel), true);
    body.ApplyForce(to_b2(right_force * f.heading), to_b2(right_wheel), true);
  }
}

void DiffDrive::apply_grip(std::span<b2Body* const> bodies, double h) {
  const double half = 0.5 * model_.wheel_base;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    b2Body& body = *bodies[i];
    if (!body.IsAwake()) continue;
    const Frame f = frame_of(body);
    const double share = 0.5 * static_cast<double>(body.GetMass());     // each wheel's mass share
    const double cap = model_.lateral_friction * share * kGravity * h;  // N s
    // Both wheels' sideways speeds before either impulse: each cancels its own share.
    Eigen::Vector2d wheels[2] = {f.origin + half * f.left, f.origin - half * f.left};
    double sideways[2];
    for (int wheel = 0; wheel < 2; ++wheel)
      sideways[wheel] =
          to_eigen(body.GetLinearVelocityFromWorldPoint(to_b2(wheels[wheel]))).dot(f.left);
    for (int wheel = 0; wheel < 2; ++wheel) {
      const double wanted = -share * sideways[wheel];
      const bool saturated = std::abs(wanted) > cap;
      const double impulse = std::clamp(wanted, -cap, cap);
      std::uint8_t& skidding = skidding_[2 * i + static_cast<std::size_t>(wheel)];
      if (saturated && !skidding) ++skid_events_;
      skidding = saturated;
      if (impulse != 0.0)
        body.ApplyLinearImpulse(to_b2(impulse * f.left), to_b2(wheels[wheel]), false);
    }
    const double slip = std::abs(to_eigen(body.GetLinearVelocity()).dot(f.left));
    max_slip_ = std::max(max_slip_, slip);
  }
}

}  // namespace swarmbox
