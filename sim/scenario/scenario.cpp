#include "sim/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmbox {

namespace {

const LawDefinition& registered(std::string_view name) {
  const LawDefinition* law = find_law(name);
  if (!law) throw std::invalid_argument("no registered law `" + std::string(name) + "`");
  return *law;
}

}  // namespace

ControllerSpec::ControllerSpec() : parameters(registered(kDefaultLaw)) {}

void ControllerSpec::set_law(std::string_view name) {
  parameters = ParameterValues(registered(name));
}

std::int64_t Scenario::step_count() const {
  return static_cast<std::int64_t>(std::llround(duration / dt));
}

std::int64_t Scenario::delay_steps() const {
  return static_cast<std::int64_t>(std::llround(comm.delay / dt));
}

std::int64_t Scenario::record_stride() const {
  return std::max<std::int64_t>(1, std::llround(record.every / dt));
}

int Scenario::group_of(int robot) const {
  const auto after = std::upper_bound(groups.begin(), groups.end(), robot,
                                      [](int id, const RobotGroup& g) { return id < g.first; });
  return after == groups.begin() ? 0 : static_cast<int>(after - groups.begin()) - 1;
}

const RobotModel& Scenario::robot_model(int robot) const {
  return groups.empty() ? model : groups[static_cast<std::size_t>(group_of(robot))].model;
}

bool depends_on_seed(const Scenario& s) {
  const bool random_group = std::any_of(s.groups.begin(), s.groups.end(), [](const RobotGroup& g) {
    return g.generate && g.generate->layout == Layout::random_disk;
  });
  return random_group || (s.generate && s.generate->layout == Layout::random_disk) ||
         !s.obstacle_fields.empty() || (s.avoidance.enabled && s.sensor.noise_std > 0.0) ||
         s.noise.any() || s.comm.dropout > 0.0;
}

const char* to_string(Physics value) {
  switch (value) {
    case Physics::box2d:
      return "box2d";
    case Physics::kinematic:
      return "kinematic";
  }
  return "?";
}

const char* to_string(Sensing value) {
  return value == Sensing::graph ? "graph" : "nearest";
}

const char* to_string(GraphKind value) {
  switch (value) {
    case GraphKind::complete:
      return "complete";
    case GraphKind::ring:
      return "ring";
    case GraphKind::edges:
      return "edges";
    case GraphKind::k_nearest:
      return "k_nearest";
    case GraphKind::disk:
      return "disk";
  }
  return "?";
}

const char* to_string(Layout value) {
  switch (value) {
    case Layout::random_disk:
      return "random_disk";
    case Layout::grid:
      return "grid";
    case Layout::circle:
      return "circle";
  }
  return "?";
}

const char* to_string(ObstacleShape value) {
  switch (value) {
    case ObstacleShape::circle:
      return "circle";
    case ObstacleShape::box:
      return "box";
    case ObstacleShape::polygon:
      return "polygon";
  }
  return "?";
}

const char* to_string(KinematicIntegrator value) {
  switch (value) {
    case KinematicIntegrator::automatic:
      return "auto";
    case KinematicIntegrator::adaptive:
      return "adaptive";
    case KinematicIntegrator::rk4:
      return "rk4";
    case KinematicIntegrator::hold:
      return "hold";
  }
  return "?";
}

const char* to_string(WheelSaturation value) {
  switch (value) {
    case WheelSaturation::curvature:
      return "curvature";
    case WheelSaturation::turn_first:
      return "turn_first";
    case WheelSaturation::group:
      return "group";
  }
  return "?";
}

const char* to_string(Traction value) {
  return value == Traction::independent ? "independent" : "brake_first";
}

const char* to_string(AlphaConvention value) {
  return value == AlphaConvention::heading_to_obstacle ? "heading_to_obstacle"
                                                       : "obstacle_to_heading";
}

const char* to_string(AvoidanceStrategy value) {
  return value == AvoidanceStrategy::paper ? "paper" : "cbf";
}

bool scan_detects_robots(const Scenario& scenario) {
  return scenario.sensor.detect_robots ||
         (scenario.avoidance.enabled && scenario.avoidance.strategy != AvoidanceStrategy::paper);
}

}  // namespace swarmbox
