// Scenario files: the schema (which keys, which types, which limits), overrides and loading.
// The generic checked reading lives in yaml_reader.hpp, robots.generate is expanded by
// layout.hpp, and write_scenario_yaml is in scenario_yaml_writer.cpp.
//
// Loading is four stages: check the bytes are text -> parse YAML -> apply `--set` overrides onto
// the node tree -> read and validate every section, collecting all problems -> check what a
// backend would build (scenario_geometry.hpp's validate_scenario: the robot model, the obstacle
// pieces, the arena walls; robots.generate expanded; for box2d the start overlaps), each problem
// at the key it is about. The sanity limits below are documented in scenarios/README.md.
#include "sim/scenario/scenario_yaml.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "sim/base/errors.hpp"
#include "sim/base/folder_name.hpp"
#include "sim/base/number_text.hpp"
#include "sim/scenario/layout.hpp"
#include "sim/scenario/obstacle_field.hpp"
#include "sim/scenario/scenario_geometry.hpp"
#include "sim/scenario/yaml_reader.hpp"

namespace swarmbox {

namespace {

using yaml::Field;
using yaml::Limits;
using yaml::MapReader;
using yaml::Problems;

// Sanity limits: far beyond any sensible scenario, tight enough to catch a slipped exponent.
constexpr double kMaxCoordinate = 1e6;  ///< any position, m
constexpr double kMaxLength = 1e6;      ///< any length or distance, m
constexpr double kMaxAngle = 1000.0;    ///< |angle|, rad (about 159 turns)
constexpr double kMaxDuration = 1e7;    ///< s
constexpr double kMaxDt = 1.0;          ///< s
constexpr double kMaxSteps = 1e8;       ///< duration / dt
constexpr int kMaxRobots = 100000;
constexpr int kMaxRays = 1024;
constexpr std::size_t kMaxObstacles = 100000;
constexpr std::size_t kMaxPolygonVertices = 1024;
constexpr std::size_t kMaxFootprintVertices = 8;  ///< Box2D's b2_maxPolygonVertices
constexpr double kMaxRobotSize = 100.0;           ///< robot radius, wheel base, footprint, m
constexpr double kMaxSpeed = 1000.0;              ///< m/s
constexpr std::size_t kMaxFileBytes = 256u * 1024 * 1024;

constexpr Physics kPhysics[] = {Physics::box2d, Physics::kinematic};
constexpr RecordFormat kRecordFormats[] = {RecordFormat::csv, RecordFormat::hdf5};
constexpr Sensing kSensings[] = {Sensing::graph, Sensing::nearest};
constexpr Layout kLayouts[] = {Layout::random_disk, Layout::grid, Layout::circle};
constexpr WheelSaturation kSaturations[] = {WheelSaturation::curvature, WheelSaturation::turn_first,
                                            WheelSaturation::group};
constexpr Traction kTractions[] = {Traction::brake_first, Traction::independent};
constexpr AlphaConvention kAlphas[] = {AlphaConvention::heading_to_obstacle,
                                       AlphaConvention::obstacle_to_heading};
constexpr AvoidanceStrategy kStrategies[] = {AvoidanceStrategy::cbf, AvoidanceStrategy::paper};

// The keys of each map of the schema (scenarios/README.md has the table).
constexpr std::string_view kTopKeys[] = {
    "name",   "duration",   "dt",        "seed",   "physics",   "robots",
    "graph",  "controller", "avoidance", "sensor", "obstacles", "arena",
    "record", "metrics",    "kinematic", "noise",  "comm"};
constexpr std::string_view kRobotsKeys[] = {"model", "poses", "generate", "groups"};
constexpr std::string_view kGroupKeys[] = {"model", "poses", "generate"};
constexpr std::string_view kModelKeys[] = {"radius",          "wheel_base",      "mass",
                                           "max_wheel_speed", "max_wheel_force", "lateral_friction",
                                           "footprint",       "saturation",      "traction"};
constexpr std::string_view kGenerateKeys[] = {"count",       "layout", "radius",
                                              "min_spacing", "center", "heading"};
constexpr std::string_view kGraphKeys[] = {"edges", "undirected", "k_nearest", "disk"};
// The controller's keys depend on its law (controller_keys below): the law table says them.
constexpr std::string_view kAvoidanceKeys[] = {
    "enabled",   "strategy",     "clearance",    "look_ahead",   "decay",      "influence",
    "occlusion", "escape_after", "follow_after", "follow_speed", "follow_max", "r_detection",
    "k_u",       "r_exit",       "min_dwell",    "alpha"};
/// The keys only one strategy reads: given with the other, they are an error (not ignored).
constexpr std::string_view kCbfKeys[] = {"clearance",    "look_ahead",   "decay",
                                         "influence",    "occlusion",    "escape_after",
                                         "follow_after", "follow_speed", "follow_max"};
constexpr std::string_view kPaperKeys[] = {"r_detection", "k_u", "r_exit", "min_dwell", "alpha"};
constexpr std::string_view kSensorKeys[] = {"rays",      "range",         "fov",
                                            "noise_std", "detect_robots", "period"};
constexpr std::string_view kNoiseKeys[] = {"range_std", "bearing_std", "heading_std", "wheel_std"};
constexpr std::string_view kCommKeys[] = {"dropout", "delay"};
constexpr std::string_view kObstacleKeys[] = {"circle", "box", "polygon", "generate"};
constexpr std::string_view kObstacleFieldKeys[] = {"count",  "kinds",     "size",
                                                   "region", "clearance", "spacing"};
constexpr ObstacleShape kShapes[] = {ObstacleShape::circle, ObstacleShape::box,
                                     ObstacleShape::polygon};
constexpr double kMinFieldSize = 0.05;  ///< obstacles.N.generate.size lower limit, m
constexpr std::string_view kCircleKeys[] = {"center", "radius"};
constexpr std::string_view kBoxKeys[] = {"center", "size", "angle"};
constexpr std::string_view kArenaKeys[] = {"enabled", "min", "max", "wall_thickness"};
constexpr std::string_view kRecordKeys[] = {"every", "format", "robots"};
constexpr std::string_view kMetricsKeys[] = {"tolerance", "heading_tolerance", "speed_tolerance"};
constexpr std::string_view kKinematicKeys[] = {"tolerance",  "min_step",       "locate_jumps_up_to",
                                               "integrator", "adaptive_up_to", "saturate"};
constexpr KinematicIntegrator kIntegrators[] = {
    KinematicIntegrator::automatic, KinematicIntegrator::adaptive, KinematicIntegrator::rk4,
    KinematicIntegrator::hold};
/// Where a misplaced top-level key belongs (`--set c=4` -> `controller.c`); `controller_keys`
/// are the keys of every registered law.
std::vector<yaml::Section> sections(std::span<const std::string_view> controller_keys) {
  return {{"robots.model", kModelKeys},  {"robots.generate", kGenerateKeys},
          {"graph", kGraphKeys},         {"controller", controller_keys},
          {"avoidance", kAvoidanceKeys}, {"sensor", kSensorKeys},
          {"arena", kArenaKeys},         {"record", kRecordKeys},
          {"metrics", kMetricsKeys},     {"kinematic", kKinematicKeys},
          {"noise", kNoiseKeys},         {"comm", kCommKeys}};
}

template <class E, std::size_t N>
std::span<const E> all(const E (&values)[N]) {
  return std::span<const E>(values, N);
}

std::string vec2_text(const Eigen::Vector2d& v) {
  return "[" + number_text(v.x()) + ", " + number_text(v.y()) + "]";
}

/// parent.key if parent is a map holding key. A read-only lookup: yaml-cpp's non-const
/// operator[] would add the key to the tree.
std::optional<Field> lookup(const std::optional<Field>& parent, std::string_view key) {
  if (!parent || !parent->node.IsMap()) return std::nullopt;
  const YAML::Node& map = parent->node;
  const YAML::Node child = map[std::string(key)];
  if (!child.IsDefined()) return std::nullopt;
  return Field{child,
               parent->path.empty() ? std::string(key) : parent->path + "." + std::string(key),
               child.IsNull() || child.Mark().is_null() ? parent->mark : child.Mark()};
}

/// Item `index` of a sequence, marked as yaml::items marks it.
std::optional<Field> item_at(const Field& sequence, std::size_t index) {
  if (!sequence.node.IsSequence() || index >= sequence.node.size()) return std::nullopt;
  const YAML::Node& list = sequence.node;
  const YAML::Node item = list[index];
  return Field{item, sequence.path + "." + std::to_string(index),
               item.IsNull() || item.Mark().is_null() ? sequence.mark : item.Mark()};
}

/// The value at a key path ("obstacles.2.polygon"), or, when the file leaves it out, its
/// nearest ancestor's place with the whole path (a default that is wrong, e.g.
/// arena.wall_thickness).
Field field_at(const Field& top, const std::string& path);

/// The scenario name becomes the output folder out/<name>/, so it must be a plain folder name.
bool is_usable_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::none_of(name.begin(), name.end(), [](char c) {
    return c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
}

// ---------------------------------------------------------------------------------------------
// Sections

/// A list of [x, y] vertices within the sanity limits; whether they make a polygon a backend can
/// build (simple, not flat, ...) is validate_scenario's question: the split_polygon the world
/// uses.
void read_polygon_vertices(Problems& problems, const Field& field,
                           std::vector<Eigen::Vector2d>& out, std::size_t max_vertices,
                           double max_coordinate, std::string_view what) {
  if (!field.node.IsSequence()) {
    problems.report(field, "expected a list of [x, y] vertices, got " + yaml::describe(field.node));
    return;
  }
  std::vector<Eigen::Vector2d> vertices;
  bool all_read = true;
  for (const Field& item : yaml::items(field)) {
    if (const auto v = yaml::read_vec2(problems, item, Limits::symmetric(max_coordinate)))
      vertices.push_back(*v);
    else
      all_read = false;
  }
  if (!all_read) return;
  if (vertices.size() < 3 || vertices.size() > max_vertices) {
    problems.report(field, "expected a " + std::string(what) + " with 3 to " +
                               std::to_string(max_vertices) + " vertices, got " +
                               std::to_string(vertices.size()));
    return;
  }
  out = std::move(vertices);
}

void read_model(const MapReader& m, RobotModel& model) {
  m.number("radius", model.radius, Limits::positive(kMaxRobotSize));
  m.number("wheel_base", model.wheel_base, Limits::positive(kMaxRobotSize));
  m.number("mass", model.mass, Limits::positive(1e6));
  m.number("max_wheel_speed", model.max_wheel_speed, Limits::positive(kMaxSpeed));
  m.number("max_wheel_force", model.max_wheel_force, Limits::positive(1e7));
  m.number("lateral_friction", model.lateral_friction, Limits::non_negative(100.0));
  m.choice("saturation", model.saturation, all(kSaturations));
  m.choice("traction", model.traction, all(kTractions));
  if (const auto footprint = m.get("footprint")) {
    model.footprint.clear();
    const bool empty =
        footprint->node.IsNull() || (footprint->node.IsSequence() && footprint->node.size() == 0);
    if (!empty)
      read_polygon_vertices(m.problems(), *footprint, model.footprint, kMaxFootprintVertices,
                            kMaxRobotSize, "footprint polygon");
  }
}

void read_poses(Problems& problems, const Field& field, std::vector<Pose>& poses) {
  if (!field.node.IsSequence()) {
    problems.report(field,
                    "expected a list of poses [x, y, theta], got " + yaml::describe(field.node));
    return;
  }
  const std::size_t n = field.node.size();
  if (n == 0 || n > static_cast<std::size_t>(kMaxRobots)) {
    problems.report(field, "expected 1 to " + std::to_string(kMaxRobots) +
                               " poses [x, y, theta], got " + yaml::describe(field.node));
    return;
  }
  poses.clear();
  poses.reserve(n);
  for (const Field& item : yaml::items(field)) {
    if (!item.node.IsSequence() || item.node.size() != 3) {
      problems.report(item, "expected [x, y, theta], got " + yaml::describe(item.node));
      continue;
    }
    const auto parts = yaml::items(item);
    const auto x = yaml::read_number(problems, parts[0], Limits::symmetric(kMaxCoordinate));
    const auto y = yaml::read_number(problems, parts[1], Limits::symmetric(kMaxCoordinate));
    const auto theta = yaml::read_angle(problems, parts[2], Limits::symmetric(kMaxAngle));
    if (x && y && theta) poses.push_back({*x, *y, *theta});
  }
}

void read_generate(const MapReader& m, GenerateSpec& spec) {
  if (const auto count = m.require("count", "the number of robots, 1 to 100000"))
    if (const auto value = yaml::read_integer(m.problems(), *count, 1, kMaxRobots))
      spec.count = static_cast<int>(*value);
  m.choice("layout", spec.layout, all(kLayouts));
  m.number("radius", spec.radius, Limits::positive(kMaxLength));
  m.number("min_spacing", spec.min_spacing, Limits::non_negative(kMaxLength));
  m.vec2("center", spec.center, Limits::symmetric(kMaxCoordinate));
  m.optional_angle("heading", spec.heading, Limits::symmetric(kMaxAngle));
}

/// robots.groups: a list of {model: {...}, poses: [...] | generate: {...}}; each group's model
/// starts from robots.model (read already), ids run in group order. A generated group's poses
/// are placeholders until the placement stage (read_scenario) generates them.
void read_groups(Problems& problems, const Field& field, Scenario& s) {
  if (!field.node.IsSequence() || field.node.size() == 0) {
    problems.report(field,
                    "expected a list of groups [{model: {...}, poses: [...] or generate: "
                    "{...}}, ...], got " +
                        yaml::describe(field.node));
    return;
  }
  std::int64_t total = 0;
  for (const Field& item : yaml::items(field)) {
    const MapReader group(problems, item, kGroupKeys);
    if (!group.is_map()) continue;
    RobotGroup g;
    g.model = s.model;
    if (const auto model = group.get("model")) {
      const MapReader m(problems, *model, kModelKeys);
      read_model(m, g.model);
      if (const auto saturation = m.get("saturation"))
        problems.report(*saturation,
                        "saturation is the team's (group saturation scales every robot by one "
                        "factor): set it in robots.model");
      g.model.saturation = s.model.saturation;
    }
    const auto poses = group.get("poses");
    const auto generate = group.get("generate");
    if (poses && generate) {
      problems.report(*generate, "give either poses or generate in a group, not both");
      continue;
    }
    if (!poses && !generate) {
      problems.report(item,
                      "a group without robots: expected poses: [[x, y, theta], ...] or "
                      "generate: {count: N, ...}, got neither");
      continue;
    }
    g.first = s.robot_count();
    if (poses) {
      std::vector<Pose> mine;
      const std::size_t before = problems.count();
      read_poses(problems, *poses, mine);
      if (problems.count() != before) continue;
      g.count = static_cast<int>(mine.size());
      s.poses.insert(s.poses.end(), mine.begin(), mine.end());
    } else {
      GenerateSpec spec;
      const std::size_t before = problems.count();
      read_generate(MapReader(problems, *generate, kGenerateKeys), spec);
      if (problems.count() != before) continue;
      g.count = spec.count;
      g.generate = spec;
      s.poses.resize(s.poses.size() + static_cast<std::size_t>(spec.count));
    }
    total += g.count;
    if (total > kMaxRobots) {
      problems.report(item, "expected at most " + std::to_string(kMaxRobots) +
                                " robots in all groups, got " + std::to_string(total) +
                                " up to this group");
      return;
    }
    s.groups.push_back(std::move(g));
  }
}

void read_robots(Problems& problems, const Field& field, Scenario& s) {
  const MapReader robots(problems, field, kRobotsKeys);
  if (!robots.is_map()) return;
  if (const auto model = robots.get("model"))
    read_model(MapReader(problems, *model, kModelKeys), s.model);
  const auto poses = robots.get("poses");
  const auto generate = robots.get("generate");
  if (const auto groups = robots.get("groups")) {
    if (poses || generate) {
      problems.report(poses ? *poses : *generate,
                      "give either groups (each with its poses or generate) or poses / generate, "
                      "not both");
      return;
    }
    read_groups(problems, *groups, s);
    return;
  }
  if (poses && generate) {
    problems.report(*generate, "give either poses or generate, not both");
  } else if (!poses && !generate) {
    problems.report(field.mark, field.path,
                    "expected poses: [[x, y, theta], ...] or generate: {count: N, ...} (or "
                    "groups: [{model: ..., poses: ... or generate: ...}, ...]), got none of them");
  }
  if (poses) read_poses(problems, *poses, s.poses);
  if (generate && !poses) {
    GenerateSpec spec;
    read_generate(MapReader(problems, *generate, kGenerateKeys), spec);
    s.generate = spec;
  }
}

void read_edges(Problems& problems, const Field& field, GraphSpec& graph,
                std::optional<int> robot_count) {
  if (!field.node.IsSequence()) {
    problems.report(field, "expected a list of edges [i, j] or [i, j, spacing], got " +
                               yaml::describe(field.node));
    return;
  }
  struct SeenEdge {
    int i, j;
    std::string path;
  };
  std::vector<SeenEdge> seen;
  graph.edges.clear();
  for (const Field& item : yaml::items(field)) {
    if (!item.node.IsSequence() || (item.node.size() != 2 && item.node.size() != 3)) {
      problems.report(item, "expected [i, j] or [i, j, spacing], got " + yaml::describe(item.node));
      continue;
    }
    const auto parts = yaml::items(item);
    bool ok = true;
    int ids[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const auto id = yaml::read_integer(problems, parts[k], 0, kMaxRobots - 1);
      if (!id) {
        ok = false;
        continue;
      }
      ids[k] = static_cast<int>(*id);
      if (robot_count && ids[k] >= *robot_count) {
        problems.report(parts[k], "robot " + std::to_string(ids[k]) + " does not exist (there " +
                                      (*robot_count == 1 ? "is 1 robot, id 0"
                                                         : "are " + std::to_string(*robot_count) +
                                                               " robots, ids 0 to " +
                                                               std::to_string(*robot_count - 1)) +
                                      ")");
        ok = false;
      }
    }
    Edge edge;
    if (parts.size() == 3) {
      if (const auto spacing = yaml::read_number(problems, parts[2], Limits::positive(kMaxLength)))
        edge.spacing = *spacing;
      else
        ok = false;
    }
    if (!ok) continue;
    edge.i = ids[0];
    edge.j = ids[1];
    const std::string pair = "[" + std::to_string(edge.i) + ", " + std::to_string(edge.j) + "]";
    if (edge.i == edge.j) {
      problems.report(item, "self-loop " + pair + ": a robot cannot hear itself");
      continue;
    }
    bool repeated = false;
    for (const SeenEdge& other : seen) {
      if (other.i == edge.i && other.j == edge.j) {
        problems.report(item, "duplicate edge " + pair + ", already given as " + other.path);
        repeated = true;
      } else if (graph.undirected && other.i == edge.j && other.j == edge.i) {
        problems.report(item, "edge " + pair + " is the reverse of " + other.path +
                                  ", which undirected: true already adds");
        repeated = true;
      }
      if (repeated) break;
    }
    if (repeated) continue;
    seen.push_back({edge.i, edge.j, item.path});
    graph.edges.push_back(edge);
  }
}

void read_graph(Problems& problems, const Field& field, GraphSpec& graph,
                std::optional<int> robot_count) {
  static constexpr std::string_view kNames[] = {"complete", "ring"};
  const std::string expected =
      "complete, ring, or a map {edges: [[i, j], ...]}, {k_nearest: k} or {disk: r}";
  if (field.node.IsScalar()) {
    const std::string& text = field.node.Scalar();
    if (text == "complete") {
      graph.kind = GraphKind::complete;
    } else if (text == "ring") {
      graph.kind = GraphKind::ring;
    } else {
      std::string what = "expected " + expected + ", got " + yaml::describe(field.node);
      if (const auto suggestion = yaml::closest_name(text, kNames))
        what += ", did you mean `" + std::string(*suggestion) + "`?";
      problems.report(field, what);
    }
    return;
  }
  if (!field.node.IsMap()) {
    problems.report(field, "expected " + expected + ", got " + yaml::describe(field.node));
    return;
  }
  const MapReader m(problems, field, kGraphKeys);
  const int kinds = int{m.has("edges")} + int{m.has("k_nearest")} + int{m.has("disk")};
  if (kinds != 1) {
    problems.report(
        field, "expected exactly one of edges, k_nearest or disk, got " + std::to_string(kinds));
    return;
  }
  if (const auto edges = m.get("edges")) {
    graph.kind = GraphKind::edges;
    m.boolean("undirected", graph.undirected);
    read_edges(problems, *edges, graph, robot_count);
    return;
  }
  if (const auto undirected = m.get("undirected"))
    problems.report(*undirected, "undirected only applies to an edges list");
  if (const auto k = m.get("k_nearest")) {
    graph.kind = GraphKind::k_nearest;
    if (const auto value = yaml::read_integer(problems, *k, 1, kMaxRobots - 1)) {
      const int most = robot_count ? std::max(1, *robot_count - 1) : kMaxRobots - 1;
      if (*value > most)
        problems.report(*k, "expected at most " + std::to_string(most) +
                                " neighbours (the other robots), got " + std::to_string(*value));
      else
        graph.k = static_cast<int>(*value);
    }
  }
  if (m.has("disk")) {
    graph.kind = GraphKind::disk;
    m.number("disk", graph.radius, Limits::positive(kMaxLength));
  }
}

/// record.robots: a list of robot numbers ([0, 4, 9]) or a range "FROM:TO" / "FROM:TO:STEP" (TO
/// excluded), into s.record.robots (ascending).
void read_recorded_robots(Problems& problems, const Field& field, Scenario& s,
                          std::optional<int> robot_count) {
  std::vector<int> ids;
  const auto check = [&](const Field& where, std::int64_t id) {
    if (robot_count && id >= *robot_count) {
      problems.report(where, "robot " + std::to_string(id) + " does not exist (there are " +
                                 std::to_string(*robot_count) + " robots, ids 0 to " +
                                 std::to_string(*robot_count - 1) + ")");
      return false;
    }
    return true;
  };
  if (field.node.IsSequence()) {
    for (const Field& item : yaml::items(field))
      if (const auto id = yaml::read_integer(problems, item, 0, kMaxRobots - 1))
        if (check(item, *id)) ids.push_back(static_cast<int>(*id));
  } else if (field.node.IsScalar()) {
    const std::string text = field.node.Scalar();
    std::vector<std::int64_t> parts;
    std::size_t start = 0;
    bool ok = true;
    while (ok && start <= text.size()) {
      const std::size_t colon = std::min(text.find(':', start), text.size());
      const std::string part = text.substr(start, colon - start);
      std::int64_t value = 0;
      const auto result = std::from_chars(part.data(), part.data() + part.size(), value);
      ok = !part.empty() && result.ec == std::errc() && result.ptr == part.data() + part.size() &&
           value >= 0 && value <= kMaxRobots;
      parts.push_back(value);
      start = colon + 1;
    }
    if (!ok || parts.size() < 2 || parts.size() > 3 || parts[1] <= parts[0] ||
        (parts.size() == 3 && parts[2] < 1)) {
      problems.report(field,
                      "expected a list of robot numbers or a range \"FROM:TO\" or "
                      "\"FROM:TO:STEP\" (TO excluded, e.g. \"0:100:10\"), got " +
                          yaml::describe(field.node));
      return;
    }
    const std::int64_t step = parts.size() == 3 ? parts[2] : 1;
    if (robot_count && parts[1] > *robot_count) {
      problems.report(field, "range " + text + " goes beyond the last robot (there are " +
                                 std::to_string(*robot_count) + " robots, ids 0 to " +
                                 std::to_string(*robot_count - 1) + ")");
      return;
    }
    for (std::int64_t id = parts[0]; id < parts[1]; id += step) ids.push_back(static_cast<int>(id));
  } else {
    problems.report(field, "expected a list of robot numbers or a range \"FROM:TO\", got " +
                               yaml::describe(field.node));
    return;
  }
  std::sort(ids.begin(), ids.end());
  if (const auto twice = std::adjacent_find(ids.begin(), ids.end()); twice != ids.end()) {
    problems.report(field, "robot " + std::to_string(*twice) + " is listed twice");
    return;
  }
  if (ids.empty()) {
    problems.report(field, "expected at least one robot to record");
    return;
  }
  if (s.record.format != RecordFormat::hdf5) {
    problems.report(field,
                    "record.robots needs record.format: hdf5 (trajectory.csv always "
                    "records every robot)");
    return;
  }
  s.record.robots = std::move(ids);
}

// ---------------------------------------------------------------------------------------------
// The controller: its law first, then that law's keys (the law table, controllers/controller.hpp)

/// The `controller` keys of `law`: law, c and spacing (uses_spacing), sensing (nearest_sensing),
/// then its parameters. The views point into the law table, whose rows never move.
std::vector<std::string_view> controller_keys(const LawDefinition& law) {
  std::vector<std::string_view> keys{"law"};
  if (law.uses_spacing) keys.insert(keys.end(), {"c", "spacing"});
  if (law.nearest_sensing) keys.emplace_back("sensing");
  for (const ParameterSpec& p : law.parameters) keys.emplace_back(p.name);
  return keys;
}

/// The keys of every registered law, each once.
std::vector<std::string_view> all_controller_keys() {
  std::vector<std::string_view> keys;
  for (const LawDefinition* law : registered_laws())
    for (const std::string_view key : controller_keys(*law))
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  return keys;
}

/// "formation_travel", "formation and invariant", "formation, formation_travel and invariant".
std::string names_text(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k)
    text += (k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
  return text;
}

/// One parameter of the law from `field` into `values` (left at its default when invalid).
void read_parameter(Problems& problems, const Field& field, const ParameterSpec& p,
                    ParameterValues& values) {
  using Kind = ParameterSpec::Kind;
  const Limits limits{p.min, p.max, p.min_open, p.max_open};
  switch (p.kind) {
    case Kind::number:
      if (const auto value = yaml::read_number(problems, field, limits)) values.set(p.name, *value);
      break;
    case Kind::angle:
      if (const auto value = yaml::read_angle(problems, field, limits)) values.set(p.name, *value);
      break;
    case Kind::optional_number:
      if (field.node.IsNull())  // `gain_limit:` or `gain_limit: null` = absent
        values.set(p.name, kNotObserved);
      else if (const auto value = yaml::read_number(problems, field, limits))
        values.set(p.name, *value);
      break;
    case Kind::integer: {
      constexpr double kWidest = 9.2e18;  // within std::int64_t
      const double lo = std::max(-kWidest, p.min_open ? std::floor(p.min) + 1 : std::ceil(p.min));
      const double hi = std::min(kWidest, p.max_open ? std::ceil(p.max) - 1 : std::floor(p.max));
      if (const auto value = yaml::read_integer(problems, field, static_cast<std::int64_t>(lo),
                                                static_cast<std::int64_t>(hi)))
        values.set(p.name, static_cast<double>(*value));
      break;
    }
    case Kind::boolean:
      if (const auto value = yaml::read_bool(problems, field)) values.set(p.name, *value ? 1 : 0);
      break;
    case Kind::choice: {
      const std::vector<std::string_view> names(p.choices.begin(), p.choices.end());
      if (const auto index = yaml::read_choice(problems, field, names))
        values.set(p.name, static_cast<double>(*index));
      break;
    }
  }
}

/// The keys of `law` in `m` that `wanted` accepts, into `controller` (whose law is `law`).
template <class Wanted>
void read_law_keys(const MapReader& m, const LawDefinition& law, ControllerSpec& controller,
                   Wanted&& wanted) {
  Problems& problems = m.problems();
  if (law.uses_spacing) {
    if (wanted("c")) m.number("c", controller.c, Limits::positive(1e12));
    if (const auto spacing = m.get("spacing"); spacing && wanted("spacing")) {
      if (m.has("c")) {
        problems.report(*spacing, "give either c or spacing, not both (c = spacing^2)");
      } else if (const auto value =
                     yaml::read_number(problems, *spacing, Limits::positive(kMaxLength))) {
        controller.c = *value * *value;
      }
    }
  }
  if (law.nearest_sensing && wanted("sensing"))
    m.choice("sensing", controller.sensing, all(kSensings));
  for (const ParameterSpec& p : law.parameters)
    if (const auto value = m.get(p.name); value && wanted(p.name))
      read_parameter(problems, *value, p, controller.parameters);
}

/// `controller`: the law (default kDefaultLaw), then the keys that law has. A key of another
/// law is reported as such (which laws have it); any other unknown key gets the closest key of
/// this law. With an unknown law each key is checked as the first law that has it would check
/// it, so a typo in the law's name does not hide the other problems.
void read_controller(Problems& problems, const Field& field, ControllerSpec& controller) {
  const std::vector<const LawDefinition*> laws = registered_laws();
  const LawDefinition* law = &controller.law();
  bool law_known = true;
  if (const auto law_field = lookup(field, "law")) {
    std::vector<std::string_view> names;
    for (const LawDefinition* row : laws) names.emplace_back(row->name);
    if (const auto index = yaml::read_choice(problems, *law_field, names))
      law = laws[*index];
    else
      law_known = false;
  }
  if (law != &controller.law()) controller.set_law(law->name);
  std::vector<std::string_view> keys = law_known ? controller_keys(*law) : all_controller_keys();

  // Keys of other laws: say which laws have them, and let MapReader accept them (it would
  // report them again, as unknown keys).
  if (field.node.IsMap()) {
    const std::size_t own = keys.size();
    for (const auto& entry : field.node) {
      if (!entry.first.IsScalar()) continue;
      const std::string key = entry.first.Scalar();
      if (std::find(keys.begin(), keys.begin() + own, key) != keys.begin() + own) continue;
      std::vector<std::string> homes;
      std::string_view home_key;  // the key as the law table spells it (outlives this loop)
      for (const LawDefinition* row : laws)
        for (const std::string_view theirs : controller_keys(*row))
          if (theirs == key) {
            homes.push_back(row->name);
            home_key = theirs;
          }
      if (homes.empty()) continue;  // unknown everywhere: MapReader suggests the closest key
      const YAML::Mark mark = entry.first.Mark().is_null() ? field.mark : entry.first.Mark();
      problems.report(mark, field.path + "." + key,
                      "not a parameter of law " + law_label(*law) + "; " + key +
                          " is a parameter of " + names_text(homes));
      if (std::find(keys.begin(), keys.end(), home_key) == keys.end()) keys.push_back(home_key);
    }
  }
  const MapReader m(problems, field, keys);
  if (!m.is_map()) return;
  if (law_known) {
    read_law_keys(m, *law, controller, [](std::string_view) { return true; });
    return;
  }
  std::vector<std::string_view> checked{"law"};
  for (const LawDefinition* row : laws) {
    ControllerSpec scratch;
    scratch.set_law(row->name);
    read_law_keys(m, *row, scratch, [&](std::string_view key) {
      if (std::find(checked.begin(), checked.end(), key) != checked.end()) return false;
      checked.push_back(key);
      return true;
    });
  }
}

void read_avoidance(const MapReader& m, AvoidanceSpec& avoidance) {
  avoidance.enabled = true;  // present = on
  m.boolean("enabled", avoidance.enabled);
  m.choice("strategy", avoidance.strategy, all(kStrategies));
  const bool paper = avoidance.strategy == AvoidanceStrategy::paper;
  for (const std::string_view key : paper ? std::span<const std::string_view>(kCbfKeys)
                                          : std::span<const std::string_view>(kPaperKeys))
    if (const auto field = m.get(key))
      m.problems().report(*field, std::string(key) + " is read only by strategy " +
                                      (paper ? "cbf" : "paper") + ", not by strategy " +
                                      to_string(avoidance.strategy));
  m.number("clearance", avoidance.clearance, Limits::non_negative(kMaxLength));
  m.number("look_ahead", avoidance.look_ahead, Limits::positive(kMaxLength));
  m.number("decay", avoidance.decay, Limits::positive(1000.0));
  m.number("influence", avoidance.influence, Limits::positive(kMaxLength));
  m.boolean("occlusion", avoidance.occlusion);
  m.number("escape_after", avoidance.escape_after, Limits::non_negative(kMaxDuration));
  m.number("follow_after", avoidance.follow_after, Limits::non_negative(kMaxDuration));
  m.number("follow_speed", avoidance.follow_speed, Limits::positive(kMaxSpeed));
  m.number("follow_max", avoidance.follow_max, Limits::positive(kMaxDuration));
  m.number("r_detection", avoidance.r_detection, Limits::positive(kMaxLength));
  m.number("k_u", avoidance.k_u, Limits::positive(kMaxSpeed));
  m.optional_number("r_exit", avoidance.r_exit, Limits::positive(kMaxLength));
  m.number("min_dwell", avoidance.min_dwell, Limits::non_negative(kMaxDuration));
  m.choice("alpha", avoidance.alpha, all(kAlphas));
  if (avoidance.r_exit && *avoidance.r_exit < avoidance.r_detection) {
    m.problems().report(*m.get("r_exit"),
                        "expected r_exit >= r_detection = " + number_text(avoidance.r_detection) +
                            ", got " + number_text(*avoidance.r_exit));
    avoidance.r_exit.reset();
  }
}

void read_sensor(const MapReader& m, SensorSpec& sensor) {
  m.integer("rays", sensor.rays, 1, kMaxRays);
  m.number("range", sensor.range, Limits::positive(kMaxLength));
  m.angle("fov", sensor.fov, Limits::positive(2.0 * std::numbers::pi));
  m.number("noise_std", sensor.noise_std, Limits::non_negative(kMaxLength));
  m.boolean("detect_robots", sensor.detect_robots);
  m.number("period", sensor.period, Limits::non_negative(kMaxDuration));
}

/// The `generate: {...}` map of obstacles entry `entry`.
void read_obstacle_field(const MapReader& m, int entry, ObstacleFieldSpec& spec) {
  Problems& problems = m.problems();
  spec.entry = entry;
  if (!m.is_map()) return;
  if (const auto count = m.require("count", "the number of obstacles, 1 to 100000"))
    if (const auto value =
            yaml::read_integer(problems, *count, 1, static_cast<std::int64_t>(kMaxObstacles)))
      spec.count = static_cast<int>(*value);
  if (const auto kinds = m.get("kinds")) {
    if (!kinds->node.IsSequence() || kinds->node.size() == 0) {
      problems.report(*kinds, "expected a non-empty list of circle, box, polygon, got " +
                                  yaml::describe(kinds->node));
    } else {
      std::vector<std::string_view> names;
      for (const ObstacleShape shape : kShapes) names.emplace_back(to_string(shape));
      std::vector<ObstacleShape> chosen;
      bool all_read = true;
      for (const Field& item : yaml::items(*kinds)) {
        const auto index = yaml::read_choice(problems, item, names);
        if (!index) {
          all_read = false;
          continue;
        }
        if (std::find(chosen.begin(), chosen.end(), kShapes[*index]) != chosen.end()) {
          problems.report(item, std::string(names[*index]) + " is listed twice");
          all_read = false;
          continue;
        }
        chosen.push_back(kShapes[*index]);
      }
      if (all_read) spec.kinds = std::move(chosen);
    }
  }
  if (const auto size = m.get("size")) {
    if (!size->node.IsSequence() || size->node.size() != 2) {
      problems.report(*size, "expected [min, max] in m, got " + yaml::describe(size->node));
    } else {
      const auto parts = yaml::items(*size);
      const Limits limits{kMinFieldSize, kMaxLength};
      const auto lo = yaml::read_number(problems, parts[0], limits);
      const auto hi = yaml::read_number(problems, parts[1], limits);
      if (lo && hi && *lo > *hi) {
        problems.report(
            *size, "expected min <= max, got [" + number_text(*lo) + ", " + number_text(*hi) + "]");
      } else if (lo && hi) {
        spec.size_min = *lo;
        spec.size_max = *hi;
      }
    }
  }
  if (const auto region = m.require("region", "[x0, y0, x1, y1]")) {
    if (!region->node.IsSequence() || region->node.size() != 4) {
      problems.report(*region,
                      "expected [x0, y0, x1, y1] in m, got " + yaml::describe(region->node));
    } else {
      const auto parts = yaml::items(*region);
      std::optional<double> v[4];
      for (std::size_t k = 0; k < 4; ++k)
        v[k] = yaml::read_number(problems, parts[k], Limits::symmetric(kMaxCoordinate));
      if (v[0] && v[1] && v[2] && v[3]) {
        if (!(*v[0] < *v[2] && *v[1] < *v[3]))
          problems.report(*region,
                          "expected x0 < x1 and y0 < y1 (a region of positive area), got [" +
                              number_text(*v[0]) + ", " + number_text(*v[1]) + ", " +
                              number_text(*v[2]) + ", " + number_text(*v[3]) + "]");
        spec.region_min = Eigen::Vector2d(*v[0], *v[1]);
        spec.region_max = Eigen::Vector2d(*v[2], *v[3]);
      }
    }
  }
  m.number("clearance", spec.clearance, Limits::non_negative(kMaxLength));
  m.number("spacing", spec.spacing, Limits::non_negative(kMaxLength));
}

void read_obstacle(Problems& problems, const Field& item, Obstacle& obstacle, bool& ok,
                   std::optional<ObstacleFieldSpec>& field, int entry) {
  ok = false;
  if (item.node.IsNull()) {
    problems.report(item,
                    "expected {circle: ...}, {box: ...}, {polygon: ...} or {generate: ...}, got "
                    "nothing");
    return;
  }
  const MapReader m(problems, item, kObstacleKeys);
  if (!m.is_map()) return;
  const int shapes =
      int{m.has("circle")} + int{m.has("box")} + int{m.has("polygon")} + int{m.has("generate")};
  if (shapes != 1) {
    if (shapes > 1)
      problems.report(item,
                      "expected one shape per obstacle (circle, box or polygon) or a generate "
                      "entry, got " +
                          std::to_string(shapes));
    else if (item.node.size() == 0)
      problems.report(item,
                      "expected {circle: ...}, {box: ...}, {polygon: ...} or {generate: ...}, got "
                      "an empty map");
    return;
  }
  if (const auto generate = m.get("generate")) {
    const std::size_t before = problems.count();
    ObstacleFieldSpec spec;
    read_obstacle_field(MapReader(problems, *generate, kObstacleFieldKeys), entry, spec);
    if (problems.count() == before) field = std::move(spec);
    return;
  }
  const std::size_t before = problems.count();
  if (const auto circle = m.get("circle")) {
    obstacle.shape = ObstacleShape::circle;
    const MapReader c(problems, *circle, kCircleKeys);
    if (c.is_map()) {
      c.require("center", "[x, y]");
      c.require("radius", "a number > 0");
      c.vec2("center", obstacle.center, Limits::symmetric(kMaxCoordinate));
      c.number("radius", obstacle.radius, Limits::positive(kMaxLength));
    }
  } else if (const auto box = m.get("box")) {
    obstacle.shape = ObstacleShape::box;
    const MapReader b(problems, *box, kBoxKeys);
    if (b.is_map()) {
      b.require("center", "[x, y]");
      b.require("size", "[width, height]");
      b.vec2("center", obstacle.center, Limits::symmetric(kMaxCoordinate));
      b.vec2("size", obstacle.size, Limits::positive(kMaxLength));
      b.angle("angle", obstacle.angle, Limits::symmetric(kMaxAngle));
    }
  } else if (const auto polygon = m.get("polygon")) {
    obstacle.shape = ObstacleShape::polygon;
    read_polygon_vertices(problems, *polygon, obstacle.vertices, kMaxPolygonVertices,
                          kMaxCoordinate, "polygon");
  }
  ok = problems.count() == before;
}

/// The `obstacles` list: explicit obstacles into `obstacles` (their entry indices into
/// `explicit_entries`), generate entries into `fields` (expanded later, expand_obstacle_fields).
void read_obstacles(Problems& problems, const Field& field, std::vector<Obstacle>& obstacles,
                    std::vector<int>& explicit_entries, std::vector<ObstacleFieldSpec>& fields) {
  if (field.node.IsNull()) return;
  if (!field.node.IsSequence()) {
    problems.report(field,
                    "expected a list of obstacles ({circle: ...}, {box: ...}, "
                    "{polygon: ...}), got " +
                        yaml::describe(field.node));
    return;
  }
  if (field.node.size() > kMaxObstacles) {
    problems.report(field, "expected at most " + std::to_string(kMaxObstacles) +
                               " obstacles, got " + std::to_string(field.node.size()));
    return;
  }
  obstacles.clear();
  std::size_t total = 0;
  int entry = 0;
  for (const Field& item : yaml::items(field)) {
    Obstacle obstacle;
    bool ok = false;
    std::optional<ObstacleFieldSpec> generator;
    read_obstacle(problems, item, obstacle, ok, generator, entry);
    if (ok) {
      obstacles.push_back(std::move(obstacle));
      explicit_entries.push_back(entry);
      ++total;
    } else if (generator) {
      total += static_cast<std::size_t>(generator->count);
      if (total > kMaxObstacles) {
        problems.report(*lookup(lookup(item, "generate"), "count"),
                        "expected at most " + std::to_string(kMaxObstacles) +
                            " obstacles in all, got " + std::to_string(total) + " up to here");
      } else {
        fields.push_back(std::move(*generator));
      }
    }
    ++entry;
  }
}

/// Expands the generate entries of `fields` (entry order) among s.obstacles (the explicit ones,
/// from entries `explicit_entries`) and the robots' start poses: s.obstacles becomes the whole
/// list in file order, s.obstacle_fields the fields, `paths` the file path each obstacle came
/// from ("obstacles.3", "obstacles.1.generate"). A field that cannot be placed is reported at
/// its generate key; then s.obstacles is left as it was.
void expand_obstacle_fields(Problems& problems, const std::optional<Field>& list, Scenario& s,
                            const std::vector<int>& explicit_entries,
                            std::vector<ObstacleFieldSpec> fields,
                            std::vector<std::string>& paths) {
  std::vector<std::vector<Obstacle>> generated;
  std::vector<Obstacle> existing = s.obstacles;
  std::vector<ConvexPiece> robots;
  robots.reserve(s.poses.size());
  for (std::size_t k = 0; k < s.poses.size(); ++k)
    robots.push_back(robot_footprint(s.robot_model(static_cast<int>(k)), s.poses[k]));
  bool all_placed = true;
  for (const ObstacleFieldSpec& spec : fields) {
    try {
      generated.push_back(generate_obstacle_field(spec, existing, robots, s.arena, s.seed));
      existing.insert(existing.end(), generated.back().begin(), generated.back().end());
    } catch (const InputError& error) {
      const auto item = item_at(*list, static_cast<std::size_t>(spec.entry));
      problems.report(*lookup(item, "generate"), error.what());
      all_placed = false;
      generated.emplace_back();
    }
  }
  if (!all_placed) return;
  std::vector<Obstacle> merged;
  paths.clear();
  std::size_t next_explicit = 0;
  std::size_t next_field = 0;
  while (next_explicit < explicit_entries.size() || next_field < fields.size()) {
    const bool take_field =
        next_field < fields.size() && (next_explicit == explicit_entries.size() ||
                                       fields[next_field].entry < explicit_entries[next_explicit]);
    if (take_field) {
      ObstacleFieldSpec& spec = fields[next_field];
      spec.first = static_cast<int>(merged.size());
      for (Obstacle& obstacle : generated[next_field]) {
        merged.push_back(std::move(obstacle));
        paths.push_back("obstacles." + std::to_string(spec.entry) + ".generate");
      }
      ++next_field;
    } else {
      merged.push_back(std::move(s.obstacles[next_explicit]));
      paths.push_back("obstacles." + std::to_string(explicit_entries[next_explicit]));
      ++next_explicit;
    }
  }
  s.obstacles = std::move(merged);
  s.obstacle_fields = std::move(fields);
}

/// `path` with a leading "obstacles.K" (K an index into the current Scenario::obstacles) put
/// as the file spells it (`paths`, from expand_obstacle_fields); a generated obstacle is named
/// by its generate entry.
std::string file_obstacle_path(const std::string& path, const std::vector<std::string>& paths) {
  constexpr std::string_view kPrefix = "obstacles.";
  if (!path.starts_with(kPrefix)) return path;
  const std::size_t end = path.find('.', kPrefix.size());
  const std::string index_text = path.substr(
      kPrefix.size(), end == std::string::npos ? std::string::npos : end - kPrefix.size());
  std::size_t index = 0;
  const auto result =
      std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
  if (index_text.empty() || result.ec != std::errc() || index >= paths.size()) return path;
  const std::string& to = paths[index];
  if (to.ends_with(".generate")) return to;
  return to + (end == std::string::npos ? std::string() : path.substr(end));
}

void read_arena(const MapReader& m, ArenaSpec& arena) {
  arena.enabled = true;  // present = on
  m.boolean("enabled", arena.enabled);
  m.vec2("min", arena.min, Limits::symmetric(kMaxCoordinate));
  m.vec2("max", arena.max, Limits::symmetric(kMaxCoordinate));
  m.number("wall_thickness", arena.wall_thickness, Limits::positive(kMaxLength));
  if (!(arena.min.x() < arena.max.x() && arena.min.y() < arena.max.y())) {
    const auto at = m.get("max") ? *m.get("max") : m.field();
    m.problems().report(at, "expected max > min in both x and y, got min " + vec2_text(arena.min) +
                                " and max " + vec2_text(arena.max));
  }
}

// ---------------------------------------------------------------------------------------------
// The whole file

Scenario read_scenario(Problems& problems, const YAML::Node& root,
                       const std::string& default_name) {
  Scenario s;
  s.name = default_name;
  const Field top_field{root, "", root.Mark().is_null() ? YAML::Mark() : root.Mark()};
  const std::vector<std::string_view> controller_keys_of_all_laws = all_controller_keys();
  const MapReader top(problems, top_field, kTopKeys, sections(controller_keys_of_all_laws));

  if (const auto name = top.get("name")) {
    if (const auto text = yaml::read_string(problems, *name)) {
      if (text->size() > kMaxNameBytes)
        problems.report(*name, "expected a name of at most " + std::to_string(kMaxNameBytes) +
                                   " bytes (it names the output folder), got " +
                                   std::to_string(text->size()) + " bytes: " + yaml::quoted(*text));
      else if (is_usable_name(*text))
        s.name = *text;
      else
        problems.report(*name,
                        "expected a name usable as a folder name (not empty, no '/', '\\' "
                        "or control characters), got " +
                            yaml::quoted(*text));
    }
  }
  top.number("duration", s.duration, Limits::positive(kMaxDuration));
  top.number("dt", s.dt, Limits::positive(kMaxDt));
  if (const auto seed = top.get("seed"))
    if (const auto value = yaml::read_unsigned(problems, *seed)) s.seed = *value;
  top.choice("physics", s.physics, all(kPhysics));

  // Robots, obstacles and arena decide where generated robots can go.
  const std::size_t before_placement = problems.count();
  if (const auto robots =
          top.require("robots", "a map {model: ..., poses: [...] or generate: ...}"))
    read_robots(problems, *robots, s);
  std::optional<int> robot_count;
  if (problems.count() == before_placement) {
    robot_count = s.generate ? s.generate->count : s.robot_count();
  }
  std::vector<int> explicit_entries;
  std::vector<ObstacleFieldSpec> obstacle_fields;
  const auto obstacles_list = top.get("obstacles");
  if (obstacles_list)
    read_obstacles(problems, *obstacles_list, s.obstacles, explicit_entries, obstacle_fields);
  // The file path of each obstacle of s.obstacles, for messages (identity until fields expand).
  std::vector<std::string> obstacle_paths;
  for (const int entry : explicit_entries)
    obstacle_paths.push_back("obstacles." + std::to_string(entry));
  if (const auto arena = top.get("arena"))
    read_arena(MapReader(problems, *arena, kArenaKeys), s.arena);
  const bool placement_ok = problems.count() == before_placement;

  if (const auto graph = top.get("graph")) read_graph(problems, *graph, s.graph, robot_count);
  if (const auto controller = top.get("controller"))
    read_controller(problems, *controller, s.controller);
  if (const auto avoidance = top.get("avoidance"))
    read_avoidance(MapReader(problems, *avoidance, kAvoidanceKeys), s.avoidance);
  if (const auto sensor = top.get("sensor")) {
    const MapReader m(problems, *sensor, kSensorKeys);
    read_sensor(m, s.sensor);
    if (s.avoidance.enabled && s.avoidance.strategy != AvoidanceStrategy::paper &&
        !s.sensor.detect_robots)
      if (const auto field = m.get("detect_robots"))
        problems.report(*field, std::string("avoidance strategy ") +
                                    to_string(s.avoidance.strategy) +
                                    " keeps robots clear of the robots it scans: detect_robots "
                                    "cannot be false (use strategy: paper for obstacles only)");
  }
  if (const auto noise = top.get("noise")) {
    const MapReader m(problems, *noise, kNoiseKeys);
    m.number("range_std", s.noise.range_std, Limits::non_negative(kMaxLength));
    m.angle("bearing_std", s.noise.bearing_std, Limits::non_negative(2.0 * std::numbers::pi));
    m.angle("heading_std", s.noise.heading_std, Limits::non_negative(2.0 * std::numbers::pi));
    m.number("wheel_std", s.noise.wheel_std, Limits::non_negative(1.0));
  }
  if (const auto comm = top.get("comm")) {
    const MapReader m(problems, *comm, kCommKeys);
    m.number("dropout", s.comm.dropout, Limits{0.0, 1.0, false, true});
    m.number("delay", s.comm.delay, Limits::non_negative(kMaxDuration));
  }
  if (const auto record = top.get("record")) {
    const MapReader m(problems, *record, kRecordKeys);
    m.number("every", s.record.every, Limits::positive(kMaxDuration));
    m.choice("format", s.record.format, all(kRecordFormats));
    if (const auto robots = m.get("robots"))
      read_recorded_robots(problems, *robots, s, robot_count);
  }
  if (const auto metrics = top.get("metrics")) {
    const MapReader m(problems, *metrics, kMetricsKeys);
    m.optional_number("tolerance", s.metrics.tolerance, Limits::positive(kMaxLength));
    m.number("heading_tolerance", s.metrics.heading_tolerance, Limits::positive(std::numbers::pi));
    m.optional_number("speed_tolerance", s.metrics.speed_tolerance, Limits::positive(kMaxSpeed));
  }
  if (const auto kinematic = top.get("kinematic")) {
    const MapReader m(problems, *kinematic, kKinematicKeys);
    m.number("tolerance", s.kinematic.tolerance, Limits{1e-15, 1.0});
    m.number("min_step", s.kinematic.min_step, Limits{1e-12, 1.0});
    m.integer("locate_jumps_up_to", s.kinematic.locate_jumps_up_to, 0, 100000);
    m.choice("integrator", s.kinematic.integrator, all(kIntegrators));
    m.integer("adaptive_up_to", s.kinematic.adaptive_up_to, 0, 10000000);
    m.boolean("saturate", s.kinematic.saturate);
  }

  // Rules across keys.
  const auto place_of = [&](std::string_view key) {
    const auto f = top.get(key);
    return f ? *f : Field{YAML::Node(), std::string(key), top_field.mark};
  };
  const double steps = s.duration / s.dt;
  if (steps > kMaxSteps) {
    problems.report(place_of("duration"), "expected duration / dt <= 1e8 steps, got " +
                                              number_text(s.duration) + " / " + number_text(s.dt) +
                                              " = " + number_text(steps) + " steps");
  } else if (s.step_count() < 1) {
    problems.report(place_of("duration"), "expected duration >= dt = " + number_text(s.dt) +
                                              " (at least one step), got " +
                                              number_text(s.duration));
  }
  if (s.record.every < 1e-5 && s.record.every >= s.dt) {
    if (const auto every = lookup(top.get("record"), "every"))
      problems.report(*every,
                      "expected record.every >= 1e-05 s (trajectory.csv gives t to the "
                      "microsecond), got " +
                          number_text(s.record.every));
  }
  if (s.record.every < s.dt) {
    if (const auto every = lookup(top.get("record"), "every")) {
      problems.report(*every, "expected record.every >= dt = " + number_text(s.dt) + ", got " +
                                  number_text(s.record.every));
    } else {
      s.record.every = s.dt;  // the default sample period is finer than a step: every step
    }
  }
  if (s.sensor.period > 0.0 && s.sensor.period < s.dt) {
    const Field at = lookup(top.get("sensor"), "period").value_or(place_of("dt"));
    problems.report(at, "expected 0 (every control step) or a period >= dt = " + number_text(s.dt) +
                            ", got " + number_text(s.sensor.period));
  }
  if (s.comm.delay > 0.0) {
    const Field at = lookup(top.get("comm"), "delay").value_or(place_of("dt"));
    const double periods = s.comm.delay / s.dt;
    if (std::abs(periods - std::round(periods)) > 1e-9 * std::max(1.0, periods))
      problems.report(at, "expected a whole number of control periods dt = " + number_text(s.dt) +
                              " s, got " + number_text(s.comm.delay) +
                              " s = " + number_text(periods) + " periods");
    else if (s.comm.delay > s.duration)
      problems.report(at, "expected a delay <= duration = " + number_text(s.duration) + " s, got " +
                              number_text(s.comm.delay));
  }
  // What a backend would build, once the placement input reads cleanly: validate_scenario's two
  // halves, shape_problems and start_overlaps, with robots.generate expanded between them.
  const std::size_t before_checks = problems.count();
  if (placement_ok && s.arena.enabled && s.mixed()) {
    for (const RobotGroup& g : s.groups) {
      if (g.generate) continue;
      const double r = robot_bounding_radius(g.model);
      for (int k = g.first; k < g.first + g.count; ++k) {
        const Pose& p = s.poses[static_cast<std::size_t>(k)];
        if (p.x - r < s.arena.min.x() || p.x + r > s.arena.max.x() || p.y - r < s.arena.min.y() ||
            p.y + r > s.arena.max.y())
          problems.report_whole(field_at(top_field, robot_path(s, k)),
                                "robot " + std::to_string(k) + " at (" + number_text(p.x) + ", " +
                                    number_text(p.y) + ") does not fit inside the arena " +
                                    vec2_text(s.arena.min) + " to " + vec2_text(s.arena.max));
      }
    }
  } else if (placement_ok && s.arena.enabled && !s.generate) {
    const double r = robot_bounding_radius(s.model);
    const auto poses = lookup(top.get("robots"), "poses");
    for (std::size_t k = 0; k < s.poses.size(); ++k) {
      const Pose& p = s.poses[k];
      if (p.x - r < s.arena.min.x() || p.x + r > s.arena.max.x() || p.y - r < s.arena.min.y() ||
          p.y + r > s.arena.max.y())
        if (const auto item = poses ? item_at(*poses, k) : std::nullopt)
          problems.report_whole(*item,
                                "robot " + std::to_string(k) + " at (" + number_text(p.x) + ", " +
                                    number_text(p.y) + ") does not fit inside the arena " +
                                    vec2_text(s.arena.min) + " to " + vec2_text(s.arena.max));
    }
  }
  // Each problem at the value it is about; `closing` (start_overlaps' "... and N more" at the
  // list itself) goes after the last one listed.
  const auto report_problems = [&](const std::vector<ScenarioProblem>& found, bool closing) {
    std::optional<Field> last;  // emplaced, never assigned (see field_at)
    for (std::size_t k = 0; k < found.size(); ++k) {
      ScenarioProblem problem = found[k];
      problem.path = file_obstacle_path(problem.path, obstacle_paths);
      if (!problem.other.empty()) problem.other = file_obstacle_path(problem.other, obstacle_paths);
      if (closing && last && k + 1 == found.size()) {
        if (problems.set_by_override(last->path))
          problems.report_whole(field_at(top_field, problem.path), problem.what);
        else
          problems.report(last->mark, problem.path, problem.what);
        break;
      }
      // A pair of robots is named where one of them came from a --set, if only one did.
      const bool at_other = !problem.other.empty() && !problems.set_by_override(problem.path) &&
                            problems.set_by_override(problem.other);
      last.emplace(field_at(top_field, at_other ? problem.other : problem.path));
      problems.report_whole(*last, problem.what);
    }
  };
  if (placement_ok) {
    const std::vector<ScenarioProblem> shapes = shape_problems(s);
    report_problems(shapes, false);
    // robots.generate -> poses, among obstacles that can be built.
    if (shapes.empty() && s.generate) {
      try {
        s.poses = generate_poses(*s.generate, s.model, s.obstacles, s.arena, s.seed);
      } catch (const InputError& error) {
        problems.report(lookup(top.get("robots"), "generate").value_or(place_of("robots")),
                        error.what());
      }
    }
    // robots.groups: each generated group among the given robots and the groups generated
    // before it, clear of each by the pair's radii.
    if (shapes.empty() && s.mixed()) {
      std::vector<PlacedRobot> placed;
      for (const RobotGroup& g : s.groups) {
        if (g.generate) continue;
        const double r = robot_bounding_radius(g.model);
        for (int k = g.first; k < g.first + g.count; ++k) {
          const Pose& p = s.poses[static_cast<std::size_t>(k)];
          placed.push_back({Eigen::Vector2d(p.x, p.y), r, k});
        }
      }
      for (std::size_t gi = 0; gi < s.groups.size(); ++gi) {
        const RobotGroup& g = s.groups[gi];
        if (!g.generate) continue;
        try {
          const std::vector<Pose> poses =
              generate_poses(*g.generate, g.model, s.obstacles, s.arena, s.seed, placed, g.first);
          const double r = robot_bounding_radius(g.model);
          for (int k = 0; k < g.count; ++k) {
            const Pose& p = poses[static_cast<std::size_t>(k)];
            s.poses[static_cast<std::size_t>(g.first + k)] = p;
            placed.push_back({Eigen::Vector2d(p.x, p.y), r, g.first + k});
          }
        } catch (const InputError& error) {
          problems.report(field_at(top_field, "robots.groups." + std::to_string(gi) + ".generate"),
                          error.what());
        }
      }
    }
    // obstacles' generate entries, clear of the robots' start poses.
    if (shapes.empty() && !obstacle_fields.empty() && problems.count() == before_checks)
      expand_obstacle_fields(problems, obstacles_list, s, explicit_entries,
                             std::move(obstacle_fields), obstacle_paths);
    if (problems.count() == before_checks && s.physics == Physics::box2d) {
      const std::vector<ScenarioProblem> overlaps = start_overlaps(s, scenario_pieces(s));
      const bool closing = !overlaps.empty() && overlaps.back().what.starts_with("... and ");
      report_problems(overlaps, closing);
    }
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Text, YAML and overrides

/// The first byte that makes this not a UTF-8 text file (invalid UTF-8, or a control character
/// other than tab, newline and carriage return), with its 0-based line and column.
std::optional<std::pair<YAML::Mark, std::string>> find_non_text(std::string_view text) {
  YAML::Mark mark;
  std::size_t k = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") k = 3;  // UTF-8 byte order mark
  const auto problem = [&](const std::string& what) {
    return std::optional<std::pair<YAML::Mark, std::string>>({mark, what});
  };
  while (k < text.size()) {
    const auto byte = static_cast<unsigned char>(text[k]);
    std::size_t length = 1;
    if (byte < 0x80) {
      if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", byte);
        return problem(std::string("not a text file: control character ") + hex +
                       " (is this a binary file?)");
      }
    } else {
      std::uint32_t code = 0;
      if ((byte & 0xE0) == 0xC0) {
        length = 2;
        code = byte & 0x1F;
      } else if ((byte & 0xF0) == 0xE0) {
        length = 3;
        code = byte & 0x0F;
      } else if ((byte & 0xF8) == 0xF0) {
        length = 4;
        code = byte & 0x07;
      } else {
        length = 0;
      }
      bool valid = length > 0 && k + length <= text.size();
      for (std::size_t c = 1; valid && c < length; ++c) {
        const auto continuation = static_cast<unsigned char>(text[k + c]);
        valid = (continuation & 0xC0) == 0x80;
        code = (code << 6) | (continuation & 0x3F);
      }
      static constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
      valid = valid && code >= kSmallest[length] && code <= 0x10FFFF &&
              !(code >= 0xD800 && code <= 0xDFFF);
      if (!valid) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", byte);
        return problem(std::string("not a UTF-8 text file: invalid byte ") + hex +
                       " (save the file as UTF-8)");
      }
    }
    if (byte == '\n') {
      ++mark.line;
      mark.column = 0;
    } else {
      ++mark.column;
    }
    k += length;
  }
  return std::nullopt;
}

/// yaml-cpp's message for a tab in the indentation ("illegal map value") does not say so.
std::string tab_hint(std::string_view text, const YAML::Mark& mark) {
  if (mark.is_null()) return {};
  std::size_t start = 0;
  for (int line = 0; line < mark.line && start != std::string_view::npos; ++line) {
    start = text.find('\n', start);
    if (start != std::string_view::npos) ++start;
  }
  if (start == std::string_view::npos) return {};
  const std::string_view line = text.substr(start, text.find('\n', start) - start);
  const auto indent_end = line.find_first_not_of(" \t");
  if (line.substr(0, indent_end).find('\t') == std::string_view::npos) return {};
  return " (this line is indented with a tab; YAML allows only spaces)";
}

/// The text's lines, without their line breaks.
std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = text.find('\n', start);
    std::string_view line =
        text.substr(start, end == std::string_view::npos ? text.npos : end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return lines;
}

bool is_blank_or_comment(std::string_view line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string_view::npos || line[first] == '#';
}

/// `---` or `...` at the start of a line, alone or followed by a space.
bool is_marker(std::string_view line, std::string_view marker) {
  return line.substr(0, 3) == marker && (line.size() == 3 || line[3] == ' ' || line[3] == '\t');
}

/// Where a second YAML document starts: a `---` after content, or content after a `...`.
std::optional<YAML::Mark> second_document(std::string_view text) {
  bool content = false;
  bool ended = false;
  const auto lines = lines_of(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string_view line = lines[k];
    YAML::Mark mark;
    mark.line = static_cast<int>(k);
    if (is_marker(line, "---")) {
      if (content || ended) return mark;
      content = !is_blank_or_comment(line.substr(3));
      continue;
    }
    if (is_marker(line, "...")) {
      ended = true;
      continue;
    }
    if (is_blank_or_comment(line) || (!content && line.starts_with('%'))) continue;
    if (ended) return mark;
    content = true;
  }
  return std::nullopt;
}

/// Anything but blank lines, comments and document markers.
bool has_content(std::string_view text) {
  for (const std::string_view line : lines_of(text))
    if (!is_blank_or_comment(line) && !is_marker(line, "---") && !is_marker(line, "..."))
      return true;
  return false;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

std::optional<std::size_t> parse_index(const std::string& text) {
  std::size_t value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size())
    return std::nullopt;
  return value;
}

Field field_at(const Field& top, const std::string& path) {
  // Fields are re-made, never assigned: assigning a YAML::Node would change the tree.
  std::optional<Field> at(top);
  for (const std::string& part : split_path(path)) {
    std::optional<Field> next;
    if (at->node.IsSequence()) {
      if (const auto index = parse_index(part)) next = item_at(*at, *index);
    } else {
      next = lookup(at, part);
    }
    if (!next) break;
    at.emplace(*next);
  }
  return Field{at->node, path, at->mark};
}

/// Puts the override's value into the tree at its path, creating the maps it needs (a scalar in
/// the way, such as `graph: ring` under `--set graph.k_nearest=3`, is replaced by a map).
void apply_override(YAML::Node& root, const Override& override_, Problems& problems) {
  const std::string label = "--set " + override_.path + "=" + override_.value;
  if (const auto bad = find_non_text(override_.value)) {
    problems.report_override(label, override_.path, bad->second);
    return;
  }
  YAML::Node value;
  try {
    value = YAML::Load(override_.value);
  } catch (const YAML::Exception& error) {
    problems.report_override(label, override_.path,
                             "expected a YAML value, got a syntax error: " + error.msg);
    return;
  }
  const std::vector<std::string> parts = split_path(override_.path);
  std::vector<std::string> created;
  std::string path;
  YAML::Node current;
  current.reset(root);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    path += (k == 0 ? "" : ".") + part;
    const bool last = k + 1 == parts.size();
    if (current.IsSequence()) {
      const auto index = parse_index(part);
      if (!index || *index > current.size()) {
        problems.report_override(
            label, path,
            "expected an item index from 0 to " + std::to_string(current.size()) + " (" +
                std::to_string(current.size()) + " appends an item to the list of " +
                std::to_string(current.size()) + "), got " + yaml::quoted(part));
        return;
      }
      if (*index == current.size()) {
        current.push_back(last ? value : YAML::Node(YAML::NodeType::Map));
        if (!last) created.push_back(path);
      } else if (last) {
        current[*index] = value;
      } else if (!current[*index].IsMap() && !current[*index].IsSequence()) {
        current[*index] = YAML::Node(YAML::NodeType::Map);
        created.push_back(path);
      }
      if (!last) {
        YAML::Node next = current[*index];
        current.reset(next);
      }
    } else {
      if (last) {
        current[part] = value;
      } else {
        if (!current[part].IsMap() && !current[part].IsSequence()) {
          current[part] = YAML::Node(YAML::NodeType::Map);
          created.push_back(path);
        }
        YAML::Node next = current[part];
        current.reset(next);
      }
    }
  }
  problems.add_override(label, override_.path, std::move(created));
}

std::string stem_name(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  return is_usable_name(stem) && stem.size() <= kMaxNameBytes ? stem : std::string("unnamed");
}

/// Stages 1 and 2 of load: the text's root map. Throws InputError if it is none.
YAML::Node parse_root(const std::string& text, Problems& problems) {
  // Stage 1: text.
  if (const auto bad = find_non_text(text)) {
    problems.report_file(bad->first, bad->second);
    problems.throw_if_any();
  }
  // Stage 2: YAML. One document only; YAML::LoadAll is avoided on purpose: yaml-cpp 0.7 loops
  // forever, allocating, on a stray ',', ']' or '}' there (jbeder/yaml-cpp PR #1319), while
  // YAML::Load reports it as a syntax error.
  if (const auto second = second_document(text)) {
    problems.report_file(*second,
                         "expected one YAML document, got a second one (remove the "
                         "'---' or '...' line before it)");
    problems.throw_if_any();
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    problems.report_file(error.mark,
                         "YAML syntax error: " + error.msg + tab_hint(text, error.mark));
    problems.throw_if_any();
  }
  if (!root.IsDefined() || root.IsNull()) {
    problems.report_file(YAML::Mark(),
                         has_content(text)
                             ? "expected a map of scenario keys (name, duration, dt, robots, "
                               "graph, controller, ...), got no value"
                             : "empty scenario file: expected a map of scenario keys "
                               "(name, duration, dt, robots, graph, controller, ...)");
    problems.throw_if_any();
  }
  if (!root.IsMap()) {
    problems.report_file(root.Mark(),
                         "expected a map of scenario keys (name, duration, dt, "
                         "robots, graph, controller, ...), got " +
                             yaml::describe(root));
    problems.throw_if_any();
  }
  return root;
}

/// Stages 3 and 4 of load, on `root` (changed by the overrides).
Scenario read_root(YAML::Node& root, Problems& problems, const std::string& display_name,
                   const std::vector<Override>& overrides, const std::string& default_name) {
  // Stage 3: overrides onto the tree, so they are validated exactly like the file's values.
  for (const Override& override_ : overrides) apply_override(root, override_, problems);
  // Stage 4: read, validate and expand robots.generate.
  Scenario scenario = read_scenario(problems, root, default_name);
  problems.throw_if_any();
  assert(validate_scenario(scenario).empty());  // what the world builders assert
  scenario.source = display_name;
  scenario.warnings = problems.warnings();
  return scenario;
}

Scenario load(const std::string& text, const std::string& display_name,
              const std::vector<Override>& overrides, const std::string& default_name) {
  Problems problems(display_name);
  YAML::Node root = parse_root(text, problems);
  return read_root(root, problems, display_name, overrides, default_name);
}

}  // namespace

Override parse_override(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos)
    throw InputError("--set " + text +
                     ": expected key.path=value (e.g. controller.c=4), got no '='");
  Override result{text.substr(0, equals), text.substr(equals + 1)};
  const auto first = result.path.find_first_not_of(" \t");
  const auto last = result.path.find_last_not_of(" \t");
  result.path =
      first == std::string::npos ? std::string() : result.path.substr(first, last - first + 1);
  if (result.path.empty())
    throw InputError("--set " + text + ": expected key.path=value, got an empty key path");
  for (const std::string& part : split_path(result.path))
    if (part.empty())
      throw InputError("--set " + text +
                       ": expected key.path=value, got an empty part in key path " +
                       yaml::quoted(result.path));
  return result;
}

Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const std::vector<Override>& overrides) {
  return load(text, display_name, overrides, stem_name(display_name));
}

Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError("cannot open " + path + ": is a directory, expected a scenario file (.yaml)");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw InputError("cannot open " + path + ": " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  std::size_t got = 0;
  bool too_large = false;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    text.append(buffer, got);
    if (text.size() > kMaxFileBytes) {
      too_large = true;
      break;
    }
  }
  const bool failed = std::ferror(file) != 0;
  const int read_errno = errno;
  std::fclose(file);
  if (failed) throw InputError("cannot read " + path + ": " + std::strerror(read_errno));
  if (too_large)
    throw InputError("cannot read " + path + ": larger than 256 MiB, not a scenario file");
  return load(text, path, overrides, stem_name(path));
}

struct ParsedScenario::Tree {
  std::mutex clone;  ///< yaml-cpp promises nothing about reading one tree from two threads
  YAML::Node root;
};

ParsedScenario::ParsedScenario(std::string text, std::string display_name)
    : text_(std::move(text)), display_name_(std::move(display_name)) {
  Problems problems(display_name_);
  try {
    YAML::Node root = parse_root(text_, problems);
    tree_ = std::make_shared<Tree>();
    tree_->root = root;
  } catch (const InputError&) {
    // load() reports it, run after run, as load_scenario_text does.
  }
}

Scenario ParsedScenario::load(const std::vector<Override>& overrides) const {
  const std::string default_name = stem_name(display_name_);
  if (tree_) {
    YAML::Node root;
    {
      const std::lock_guard<std::mutex> lock(tree_->clone);
      root = YAML::Clone(tree_->root);
    }
    // The copy has the file's values but none of their file:line:col (yaml-cpp's Clone drops
    // the marks), which only messages use: a load with any problem or warning is done again
    // from the text, so that what it throws or warns is load_scenario_text's, to the byte.
    Problems problems(display_name_);
    try {
      Scenario scenario = read_root(root, problems, display_name_, overrides, default_name);
      if (scenario.warnings.empty()) return scenario;
    } catch (...) {  // InputError; anything else is thrown again below, by the same load
    }
  }
  return swarmbox::load(text_, display_name_, overrides, default_name);
}

}  // namespace swarmbox
