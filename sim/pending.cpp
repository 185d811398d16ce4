// TEMPORARY placeholders so main links while the YAML loader and the Box2D backend are being
// written on their branches; this file is deleted when they merge.
#include "sim/backend.hpp"
#include "sim/errors.hpp"
#include "sim/ray_sensor.hpp"

namespace swarmbox {

std::unique_ptr<Backend> make_box2d_backend(const Scenario&) {
  throw InputError("physics: box2d is not available in this build yet; use --physics kinematic");
}

struct RaySensor::Impl {};
RaySensor::RaySensor(const Scenario&) : impl_(nullptr) {
  throw InputError("avoidance: the ray sensor is not available in this build yet");
}
RaySensor::~RaySensor() = default;
void RaySensor::scan(std::span<const RobotState>, std::int64_t, std::span<ObstacleReading>) {}

}  // namespace swarmbox
