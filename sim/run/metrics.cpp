#include "sim/run/metrics.hpp"

namespace swarmbox {

std::vector<MetricField> metric_fields(const Metrics& m) {
  auto count = [](std::int64_t v) { return static_cast<double>(v); };
  return {
      {"formation_error", m.formation_error},
      {"heading_error", m.heading_error},
      {"converged", m.converged ? 1.0 : 0.0, false, true},
      {"convergence_time", m.convergence_time},
      {"tolerance", m.tolerance},
      {"heading_tolerance", m.heading_tolerance},
      {"speed_tolerance", m.speed_tolerance},
      {"min_separation", m.min_separation},
      {"robot_contacts", count(m.robot_contacts), true},
      {"obstacle_contacts", count(m.obstacle_contacts), true},
      {"avoidance_switches", count(m.avoidance_switches), true},
      {"time_in_avoidance", m.time_in_avoidance},
      {"centroid_speed", m.centroid_speed},
      {"max_slip", m.max_slip},
      {"skid_events", count(m.skid_events), true},
  };
}

}  // namespace swarmbox
