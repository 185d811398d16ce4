#include "sim/physics/box2d/diff_drive.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sim/geometry/geometry.hpp"
#include "sim/physics/box2d/box2d_convert.hpp"

namespace swarmbox {

WheelSpeeds wheel_speeds(const UnicycleCommand& command, const RobotModel& model) {
  const double half = 0.5 * model.wheel_base;
  if (model.saturation == WheelSaturation::group) {  // a team of one
    const double scale = group_scale({&command, 1}, model.max_wheel_speed, half);
    return {scale * (command.u - command.omega * half), scale * (command.u + command.omega * half)};
  }
  if (model.saturation == WheelSaturation::turn_first) {
    const UnicycleCommand c = turn_first_limited(command, model.max_wheel_speed, half);
    return {c.u - c.omega * half, c.u + c.omega * half};
  }
  WheelSpeeds wheels{command.u - command.omega * half, command.u + command.omega * half};
  const double fastest = std::max(std::abs(wheels.left), std::abs(wheels.right));
  if (fastest > model.max_wheel_speed) {
    const double scale = model.max_wheel_speed / fastest;
    wheels.left *= scale;
    wheels.right *= scale;
  }
  return wheels;
}

UnicycleCommand body_velocity(const WheelSpeeds& wheels, const RobotModel& model) {
  return {0.5 * (wheels.left + wheels.right), (wheels.right - wheels.left) / model.wheel_base};
}

DiffDrive::DiffDrive(const Scenario& scenario)
    : model_of_(static_cast<std::size_t>(scenario.robot_count()), 0),
      group_(scenario.model.saturation == WheelSaturation::group),
      skidding_(2 * static_cast<std::size_t>(scenario.robot_count()), 0) {
  if (!scenario.mixed()) {
    models_.push_back(scenario.model);
    return;
  }
  for (const RobotGroup& g : scenario.groups) {
    models_.push_back(g.model);
    for (int i = g.first; i < g.first + g.count; ++i)
      model_of_[static_cast<std::size_t>(i)] = static_cast<int>(models_.size()) - 1;
  }
}

namespace {

/// A body's heading frame and the velocity of its origin (the robot centre, the wheel axle's
/// midpoint), which differs from the centre-of-mass velocity when the footprint's centroid is
/// off the axle.
struct Frame {
  Eigen::Vector2d heading;   // unit, along the body x axis
  Eigen::Vector2d left;      // unit, the body's left normal
  Eigen::Vector2d offset;    // origin - centre of mass, world frame, m
  Eigen::Vector2d velocity;  // of the origin, m/s
  double omega;              // rad/s
};

Frame frame_of(const b2Body& body) {
  const b2Rot& q = body.GetTransform().q;
  Frame f;
  f.heading = {static_cast<double>(q.c), static_cast<double>(q.s)};
  f.left = {-f.heading.y(), f.heading.x()};
  f.offset = to_eigen(body.GetPosition() - body.GetWorldCenter());
  f.omega = static_cast<double>(body.GetAngularVelocity());
  f.velocity =
      to_eigen(body.GetLinearVelocity()) + f.omega * Eigen::Vector2d(-f.offset.y(), f.offset.x());
  return f;
}

/// Wheel forces, N, whose sum and difference (F_L + F_R, F_R - F_L) are `sum` and `difference`,
/// each within +-cap. Clipped wheel by wheel; or, when `braking` (model.traction brake_first and
/// the sum against the motion), the sum first from both wheels' limits together and the
/// difference the rest, so a robot told to slow down while it turns hard does slow down (each
/// |force| stays within cap: (|forward| + room) / 2 = cap).
struct WheelForces {
  double left;
  double right;
};

WheelForces wheel_forces(double sum, double difference, double cap, bool braking) {
  if (!braking)
    return {std::clamp(0.5 * (sum - difference), -cap, cap),
            std::clamp(0.5 * (sum + difference), -cap, cap)};
  const double forward = std::clamp(sum, -2.0 * cap, 2.0 * cap);
  const double room = 2.0 * cap - std::abs(forward);
  const double turn = std::clamp(difference, -room, room);
  return {0.5 * (forward - turn), 0.5 * (forward + turn)};
}

}  // namespace

namespace {
/// Fewer bodies than this per thread are driven on the calling thread alone.
constexpr std::size_t kMinBodiesPerThread = 512;
}  // namespace

void DiffDrive::apply_traction(std::span<b2Body* const> bodies,
                               std::span<const UnicycleCommand> commands, double h,
                               WorkerPool* pool) {
  assert(bodies.size() == commands.size());
  // The team's factor (saturation: group): the smallest robot's own, max_wheel_speed / its
  // fastest wheel (with one model, group_scale of the whole team: the same number).
  double scale = 1.0;
  if (group_ && models_.size() == 1) {
    scale = group_scale(commands, models_[0].max_wheel_speed, 0.5 * models_[0].wheel_base);
  } else if (group_) {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const RobotModel& m = models_[static_cast<std::size_t>(model_of_[i])];
      scale = std::min(scale,
                       group_scale(commands.subspan(i, 1), m.max_wheel_speed, 0.5 * m.wheel_base));
    }
  }
  const auto drive = [&](std::size_t /*block*/, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) drive_one(i, *bodies[i], commands[i], scale, h);
  };
  for_blocks(pool, bodies.size(), kMinBodiesPerThread, drive);
}

void DiffDrive::drive_one(std::size_t i, b2Body& body, const UnicycleCommand& command, double scale,
                          double h) const {
  const RobotModel& model = models_[static_cast<std::size_t>(model_of_[i])];
  const double half = 0.5 * model.wheel_base;
  const double cap = model.max_wheel_force;
  const WheelSpeeds target = group_ ? WheelSpeeds{scale * (command.u - command.omega * half),
                                                  scale * (command.u + command.omega * half)}
                                    : wheel_speeds(command, model);
  // A resting robot told to rest stays asleep (Box2D skips sleeping bodies).
  if (!body.IsAwake() && target.left == 0.0 && target.right == 0.0) return;
  const Frame f = frame_of(body);
  // The wheels sit at +-b/2 along the left normal, so their forward speeds are u -+ omega b/2.
  const double u = f.velocity.dot(f.heading);
  const double left_speed = u - f.omega * half;
  const double right_speed = u + f.omega * half;
  // Forces (F_L, F_R) with (F_L + F_R) h / m = change of u and (F_R - F_L) (b/2) h / I =
  // change of omega bring both wheels to their targets in one substep.
  const double mass = static_cast<double>(body.GetMass());
  const double inertia = static_cast<double>(body.GetInertia()) -
                         mass * static_cast<double>(body.GetLocalCenter().LengthSquared());
  const double du = 0.5 * ((target.left - left_speed) + (target.right - right_speed));
  const double domega =
      ((target.right - right_speed) - (target.left - left_speed)) / model.wheel_base;
  const double sum = mass * du / h;
  const double difference = inertia * domega / (half * h);
  const WheelForces force =
      wheel_forces(sum, difference, cap, model.traction == Traction::brake_first && sum * u < 0.0);
  // Both wheel forces as one force at the centre of mass plus their torque about it.
  const Eigen::Vector2d total = (force.left + force.right) * f.heading;
  const double torque = (force.right - force.left) * half + cross(f.offset, total);
  body.ApplyForceToCenter(to_b2(total), true);
  body.ApplyTorque(static_cast<float>(torque), true);
}

void DiffDrive::apply_grip(std::span<b2Body* const> bodies, double h, WorkerPool* pool) {
  const std::size_t blocks = pool ? pool->blocks(bodies.size(), kMinBodiesPerThread) : 1;
  if (tallies_.size() < blocks) tallies_.resize(blocks);  // (once: at most its max_blocks())
  const auto grip = [&](std::size_t block, std::size_t first, std::size_t last) {
    BlockTally& tally = tallies_[block];
    tally = {};
    for (std::size_t i = first; i < last; ++i) {
      b2Body& body = *bodies[i];
      if (!body.IsAwake()) continue;
      const Frame f = frame_of(body);
      const RobotModel& model = models_[static_cast<std::size_t>(model_of_[i])];
      const double share = 0.5 * static_cast<double>(body.GetMass());    // each wheel's load
      const double cap = model.lateral_friction * share * kGravity * h;  // N s per wheel
      // The wheels are offset along the normal, so rotation moves them only forward: both see
      // the origin's sideways speed, and each cancels its share of it.
      const double sideways = f.velocity.dot(f.left);
      const double wanted = -share * sideways;
      const bool saturated = std::abs(wanted) > cap;
      const double impulse = 2.0 * std::clamp(wanted, -cap, cap);
      for (int wheel = 0; wheel < 2; ++wheel) {
        std::uint8_t& skidding = skidding_[2 * i + static_cast<std::size_t>(wheel)];
        if (saturated && !skidding) ++tally.skid_events;
        skidding = saturated;
      }
      if (impulse != 0.0) {
        body.ApplyLinearImpulseToCenter(to_b2(impulse * f.left), false);
        if (f.offset.squaredNorm() > 0.0)
          body.ApplyAngularImpulse(static_cast<float>(cross(f.offset, impulse * f.left)), false);
      }
      const double slip = std::abs(sideways + impulse / (2.0 * share));
      tally.max_slip = std::max(tally.max_slip, slip);
    }
  };
  if (blocks > 1)
    pool->for_blocks(bodies.size(), kMinBodiesPerThread, grip);
  else
    grip(0, 0, bodies.size());
  for (std::size_t b = 0; b < blocks; ++b) {
    skid_events_ += tallies_[b].skid_events;
    max_slip_ = std::max(max_slip_, tallies_[b].max_slip);
  }
}

}  // namespace swarmbox
