// write_scenario_yaml: the fully resolved scenario as YAML, every key written, doubles in their
// shortest round-trip form, so that loading the text gives back the same Scenario.
#include <cmath>
#include <cstdint>
#include <span>
#include <sstream>

#include "sim/base/json.hpp"
#include "sim/base/number_text.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {

namespace {

std::string vec2_text(const Eigen::Vector2d& v) {
  // Appends, not "[" + ...: GCC 12 warns falsely (-Wrestrict, bug 105329) on that form here.
  std::string text = "[";
  text += number_text(v.x());
  text += ", ";
  text += number_text(v.y());
  text += "]";
  return text;
}

/// A double-quoted YAML string: a JSON string literal is one (YAML 1.2 reads \uXXXX escapes).
std::string yaml_string(const std::string& text) {
  return json::quote(text);
}

std::string optional_text(const std::optional<double>& value) {
  return value ? number_text(*value) : std::string("null");
}

std::string bool_text(bool value) {
  return value ? "true" : "false";
}

std::string vertices_text(const std::vector<Eigen::Vector2d>& vertices) {
  std::string text = "[";
  for (std::size_t k = 0; k < vertices.size(); ++k)
    text += (k ? ", " : "") + vec2_text(vertices[k]);
  return text + "]";
}

/// "  name: value  # unit" for one parameter of the law, its value fully resolved.
std::string parameter_text(const ParameterSpec& p, const ParameterValues& values) {
  using Kind = ParameterSpec::Kind;
  std::string text = "  " + p.name + ": ";
  switch (p.kind) {
    case Kind::number:
    case Kind::angle:
      text += number_text(values.number(p.name));
      break;
    case Kind::optional_number:
      text += optional_text(values.optional_number(p.name));
      break;
    case Kind::integer:
      text += std::to_string(std::llround(values.number(p.name)));
      break;
    case Kind::boolean:
      text += bool_text(values.flag(p.name));
      break;
    case Kind::choice:
      text += values.choice_name(p.name);
      break;
  }
  if (!p.unit.empty()) text += "  # " + p.unit;
  return text;
}

void write_model(std::ostringstream& out, const RobotModel& m, const std::string& indent,
                 bool saturation) {
  out << indent << "radius: " << number_text(m.radius) << "  # m\n";
  out << indent << "wheel_base: " << number_text(m.wheel_base) << "  # m\n";
  out << indent << "mass: " << number_text(m.mass) << "  # kg\n";
  out << indent << "max_wheel_speed: " << number_text(m.max_wheel_speed) << "  # m/s\n";
  out << indent << "max_wheel_force: " << number_text(m.max_wheel_force) << "  # N\n";
  out << indent << "lateral_friction: " << number_text(m.lateral_friction) << "\n";
  if (saturation) out << indent << "saturation: " << to_string(m.saturation) << "\n";
  out << indent << "traction: " << to_string(m.traction) << "\n";
  out << indent << "footprint: " << vertices_text(m.footprint) << "  # m, [] = circle\n";
}

void write_generated_note(std::ostringstream& out, const GenerateSpec& g, std::uint64_t seed,
                          const std::string& indent) {
  out << indent << "# These poses came from robots.generate: {count: " << g.count
      << ", layout: " << to_string(g.layout) << ", radius: " << number_text(g.radius)
      << ", min_spacing: " << number_text(g.min_spacing) << ", center: " << vec2_text(g.center)
      << ", heading: " << optional_text(g.heading) << "} with seed " << seed << ";\n"
      << indent << "# they are written out so this file does not depend on the layout code.\n";
}

void write_poses(std::ostringstream& out, std::span<const Pose> poses, const std::string& indent) {
  out << indent << "poses:  # [x m, y m, theta rad]\n";
  if (poses.empty()) out << indent << "  []\n";
  for (const Pose& p : poses)
    out << indent << "  - [" << number_text(p.x) << ", " << number_text(p.y) << ", "
        << number_text(p.theta) << "]\n";
}

}  // namespace

std::string write_scenario_yaml(const Scenario& s) {
  std::ostringstream out;
  out << "# swarmbox scenario, fully resolved: every key, defaults and --set applied, angles in\n"
         "# radians. Running this file repeats the run exactly.\n";
  if (!s.source.empty()) {
    std::string source = s.source;
    for (char& c : source)
      if (static_cast<unsigned char>(c) < 0x20) c = '?';
    out << "# Resolved from " << source << "\n";
  }
  out << "name: " << yaml_string(s.name) << "\n";
  out << "duration: " << number_text(s.duration) << "  # s\n";
  out << "dt: " << number_text(s.dt) << "  # s\n";
  out << "seed: " << s.seed << "\n";
  out << "physics: " << to_string(s.physics) << "\n";
  out << "robots:\n";
  out << "  model:" << (s.mixed() ? "  # the default each group's model starts from" : "") << "\n";
  write_model(out, s.model, "    ", true);
  if (s.mixed()) {
    out << "  groups:  # robot ids run in group order\n";
    for (std::size_t k = 0; k < s.groups.size(); ++k) {
      const RobotGroup& g = s.groups[k];
      out << "    - model:  # robots " << g.first << " to " << g.first + g.count - 1
          << "; saturation is robots.model's\n";
      write_model(out, g.model, "        ", false);
      if (g.generate) write_generated_note(out, *g.generate, s.seed, "      ");
      write_poses(out,
                  std::span(s.poses).subspan(static_cast<std::size_t>(g.first),
                                             static_cast<std::size_t>(g.count)),
                  "      ");
    }
  } else {
    if (s.generate) write_generated_note(out, *s.generate, s.seed, "  ");
    write_poses(out, s.poses, "  ");
  }
  switch (s.graph.kind) {
    case GraphKind::complete:
      out << "graph: complete\n";
      break;
    case GraphKind::ring:
      out << "graph: ring\n";
      break;
    case GraphKind::k_nearest:
      out << "graph: {k_nearest: " << s.graph.k << "}\n";
      break;
    case GraphKind::disk:
      out << "graph: {disk: " << number_text(s.graph.radius) << "}  # m\n";
      break;
    case GraphKind::edges: {
      out << "graph:  # edge [i, j] = robot i hears robot j; [i, j, spacing m]\n";
      out << "  undirected: " << bool_text(s.graph.undirected) << "\n";
      out << "  edges: [";
      for (std::size_t k = 0; k < s.graph.edges.size(); ++k) {
        const Edge& e = s.graph.edges[k];
        out << (k ? ", " : "") << "[" << e.i << ", " << e.j;
        if (!std::isnan(e.spacing)) out << ", " << number_text(e.spacing);
        out << "]";
      }
      out << "]\n";
      break;
    }
  }
  const ControllerSpec& c = s.controller;
  const LawDefinition& law = c.law();
  out << "controller:\n";
  out << "  law: " << law.name;
  if (!law.equation.empty()) out << "  # eq. " << law.equation;
  out << "\n";
  if (law.uses_spacing) out << "  c: " << number_text(c.c) << "  # m^2, squared spacing\n";
  if (law.nearest_sensing) out << "  sensing: " << to_string(c.sensing) << "\n";
  for (const ParameterSpec& p : law.parameters) out << parameter_text(p, c.parameters) << "\n";
  const AvoidanceSpec& a = s.avoidance;
  out << "avoidance:\n";
  out << "  enabled: " << bool_text(a.enabled) << "\n";
  out << "  strategy: " << to_string(a.strategy) << "\n";
  if (a.strategy == AvoidanceStrategy::cbf) {
    out << "  clearance: " << number_text(a.clearance) << "  # m\n";
    out << "  look_ahead: " << number_text(a.look_ahead) << "  # m\n";
    out << "  decay: " << number_text(a.decay) << "  # 1/s\n";
    out << "  influence: " << number_text(a.influence) << "  # m\n";
    out << "  occlusion: " << bool_text(a.occlusion) << "\n";
    out << "  escape_after: " << number_text(a.escape_after) << "  # s, 0 = never\n";
    out << "  follow_after: " << number_text(a.follow_after) << "  # s, 0 = never\n";
    out << "  follow_speed: " << number_text(a.follow_speed) << "  # m/s\n";
    out << "  follow_max: " << number_text(a.follow_max) << "  # s\n";
  } else {
    out << "  r_detection: " << number_text(a.r_detection) << "  # m\n";
    out << "  k_u: " << number_text(a.k_u) << "  # m/s\n";
    out << "  r_exit: " << optional_text(a.r_exit) << "  # m, null = r_detection\n";
    out << "  min_dwell: " << number_text(a.min_dwell) << "  # s\n";
    out << "  alpha: " << to_string(a.alpha) << "\n";
  }
  const SensorSpec& r = s.sensor;
  out << "sensor:\n";
  out << "  rays: " << r.rays << "\n";
  out << "  range: " << number_text(r.range) << "  # m\n";
  out << "  fov: " << number_text(r.fov) << "  # rad\n";
  out << "  noise_std: " << number_text(r.noise_std) << "  # m\n";
  // What the scan does: strategy cbf always sees robots, so its file must not say false.
  out << "  detect_robots: " << bool_text(scan_detects_robots(s)) << "\n";
  out << "  period: " << number_text(r.period) << "  # s, 0 = every step\n";
  out << "noise:\n";
  out << "  range_std: " << number_text(s.noise.range_std) << "  # m\n";
  out << "  bearing_std: " << number_text(s.noise.bearing_std) << "  # rad\n";
  out << "  heading_std: " << number_text(s.noise.heading_std) << "  # rad\n";
  out << "  wheel_std: " << number_text(s.noise.wheel_std) << "  # fraction of each wheel speed\n";
  out << "comm:\n";
  out << "  dropout: " << number_text(s.comm.dropout) << "  # per message per control period\n";
  out << "  delay: " << number_text(s.comm.delay) << "  # s\n";
  out << "obstacles:" << (s.obstacles.empty() ? " []" : "") << "\n";
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
    for (const ObstacleFieldSpec& f : s.obstacle_fields) {
      if (f.first != static_cast<int>(k)) continue;
      out << "  # The next " << f.count << " came from obstacles." << f.entry
          << ".generate: {count: " << f.count << ", kinds: [";
      for (std::size_t j = 0; j < f.kinds.size(); ++j)
        out << (j == 0 ? "" : ", ") << to_string(f.kinds[j]);
      out << "], size: [" << number_text(f.size_min) << ", " << number_text(f.size_max)
          << "], region: [" << number_text(f.region_min.x()) << ", "
          << number_text(f.region_min.y()) << ", " << number_text(f.region_max.x()) << ", "
          << number_text(f.region_max.y()) << "], clearance: " << number_text(f.clearance)
          << ", spacing: " << number_text(f.spacing) << "} with seed " << s.seed
          << ";\n  # they are written out so this file does not depend on the generator.\n";
    }
    const Obstacle& o = s.obstacles[k];
    switch (o.shape) {
      case ObstacleShape::circle:
        out << "  - {circle: {center: " << vec2_text(o.center)
            << ", radius: " << number_text(o.radius) << "}}\n";
        break;
      case ObstacleShape::box:
        out << "  - {box: {center: " << vec2_text(o.center) << ", size: " << vec2_text(o.size)
            << ", angle: " << number_text(o.angle) << "}}\n";
        break;
      case ObstacleShape::polygon:
        out << "  - {polygon: " << vertices_text(o.vertices) << "}\n";
        break;
    }
  }
  out << "arena:\n";
  out << "  enabled: " << bool_text(s.arena.enabled) << "\n";
  out << "  min: " << vec2_text(s.arena.min) << "  # m\n";
  out << "  max: " << vec2_text(s.arena.max) << "  # m\n";
  out << "  wall_thickness: " << number_text(s.arena.wall_thickness) << "  # m\n";
  out << "record:\n";
  out << "  every: " << number_text(s.record.every) << "  # s\n";
  // Written only when not the default, so that a csv run's scenario.yaml keeps its bytes.
  if (s.record.format != RecordFormat::csv)
    out << "  format: " << to_string(s.record.format) << "\n";
  if (!s.record.robots.empty()) {
    out << "  robots: [";
    for (std::size_t i = 0; i < s.record.robots.size(); ++i)
      out << (i == 0 ? "" : ", ") << s.record.robots[i];
    out << "]\n";
  }
  out << "metrics:\n";
  out << "  tolerance: " << optional_text(s.metrics.tolerance) << "  # m, null = default\n";
  out << "  heading_tolerance: " << number_text(s.metrics.heading_tolerance) << "  # rad\n";
  out << "  speed_tolerance: " << optional_text(s.metrics.speed_tolerance)
      << "  # m/s, null = 5 % of |u_d|\n";
  out << "kinematic:\n";
  out << "  tolerance: " << number_text(s.kinematic.tolerance) << "\n";
  out << "  min_step: " << number_text(s.kinematic.min_step) << "\n";
  out << "  locate_jumps_up_to: " << s.kinematic.locate_jumps_up_to << "\n";
  out << "  integrator: " << to_string(s.kinematic.integrator) << "\n";
  out << "  adaptive_up_to: " << s.kinematic.adaptive_up_to << "\n";
  out << "  saturate: " << bool_text(s.kinematic.saturate) << "\n";
  return out.str();
}

}  // namespace swarmbox
