// TEMPORARY placeholders so main links while the YAML loader and the Box2D backend are being
// written on their branches; this file is deleted when they merge.
#include "sim/backend.hpp"
#include "sim/errors.hpp"
#include "sim/ray_sensor.hpp"
#include "sim/scenario_yaml.hpp"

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

Override parse_override(const std::string&) {
  throw InputError("--set: not available yet");
}
Scenario load_scenario_file(const std::string& path, const std::vector<Override>&) {
  throw InputError(path + ": scenario files are not available in this build yet");
}
Scenario load_scenario_text(const std::string&, const std::string& name,
                            const std::vector<Override>&) {
  throw InputError(name + ": scenario files are not available in this build yet");
}
std::string write_scenario_yaml(const Scenario&) {
  return "# pending\n";
}

}  // namespace swarmbox
