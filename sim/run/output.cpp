// Outputs of `swarmbox run`: trajectory.csv (or trajectory.h5), summary.json, scenario.yaml, each
// written atomically (atomic_file.hpp), so an interrupted or failed write never leaves a
// half-written file that looks finished.
#include <filesystem>
#include <memory>
#include <sstream>

#include "sim/base/atomic_file.hpp"
#include "sim/base/json.hpp"
#include "sim/run/output.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {

std::string summary_json(const Scenario& scenario, const RunResult& result) {
  std::ostringstream out;
  const double simulated = static_cast<double>(result.steps) * scenario.dt;
  out << "{\n";
  out << "  \"scenario\": " << json::quote(scenario.name) << ",\n";
  out << "  \"physics\": " << json::quote(to_string(scenario.physics)) << ",\n";
  out << "  \"law\": " << json::quote(scenario.controller.law().name) << ",\n";
  out << "  \"seed\": " << scenario.seed << ",\n";
  out << "  \"robots\": " << scenario.robot_count() << ",\n";
  out << "  \"duration\": " << json::number(scenario.duration) << ",\n";
  out << "  \"dt\": " << json::number(scenario.dt) << ",\n";
  out << "  \"steps\": " << result.steps << ",\n";
  out << "  \"wall_seconds\": " << json::number(result.wall_seconds) << ",\n";
  out << "  \"real_time_factor\": "
      << json::number(result.wall_seconds > 0.0 ? simulated / result.wall_seconds : 0.0) << ",\n";
  out << "  \"metrics\": {\n";
  const std::vector<MetricField> fields = metric_fields(result.metrics);
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const MetricField& field = fields[f];
    out << "    " << json::quote(field.name) << ": ";
    if (field.is_boolean)
      out << (field.value && *field.value != 0.0 ? "true" : "false");
    else
      out << json::number(field.value);
    out << (f + 1 < fields.size() || scenario.mixed() ? ",\n" : "\n");
  }
  if (scenario.mixed())
    out << "    \"min_clearance\": " << json::number(result.metrics.min_clearance) << "\n";
  out << "  }";
  if (scenario.mixed()) {  // each robot's model (robots.groups)
    out << ",\n  \"robot_models\": [\n";
    for (int i = 0; i < scenario.robot_count(); ++i) {
      const RobotModel& m = scenario.robot_model(i);
      out << "    {\"id\": " << i << ", \"group\": " << scenario.group_of(i)
          << ", \"radius\": " << json::number(m.radius)
          << ", \"wheel_base\": " << json::number(m.wheel_base)
          << ", \"max_wheel_speed\": " << json::number(m.max_wheel_speed)
          << ", \"mass\": " << json::number(m.mass)
          << ", \"footprint\": " << (m.footprint.empty() ? "false" : "true") << "}"
          << (i + 1 < scenario.robot_count() ? ",\n" : "\n");
    }
    out << "  ]";
  }
  out << "\n}\n";
  return out.str();
}

RecordingHeader recording_header(const Scenario& scenario) {
  RecordingHeader header;
  header.scenario = scenario.name;
  header.scenario_robots = scenario.robot_count();
  header.robot_ids = scenario.record.robots;
  header.edges =
      scenario.record.format == RecordFormat::hdf5 &&
      (scenario.graph.kind == GraphKind::k_nearest || scenario.graph.kind == GraphKind::disk);
  header.graph = to_string(scenario.graph.kind);
  header.expected_samples = scenario.step_count() / scenario.record_stride() + 1;
  return header;
}

std::unique_ptr<RecordingSink> open_trajectory_sink(const std::string& dir,
                                                    const Scenario& scenario) {
  create_output_folder(dir);
  const RecordFormat format = scenario.record.format;
  return open_sink(format, (std::filesystem::path(dir) / trajectory_file_name(format)).string(),
                   recording_header(scenario));
}

void write_run_outputs(const std::string& dir, const Scenario& scenario, const RunResult& result) {
  const std::filesystem::path folder(dir);
  create_output_folder(dir);
  const RecordFormat format = scenario.record.format;
  if (result.recording_file.empty()) {
    if (format == RecordFormat::csv) {
      write_file_atomically((folder / "trajectory.csv").string(), [&](std::ostream& out) {
        write_trajectory_csv(result.recording, out);
      });
    } else {
      const std::unique_ptr<RecordingSink> sink = open_trajectory_sink(dir, scenario);
      write_recording(*sink, result.recording);
    }
  }
  // The other form, from an earlier run in this folder, would no longer match (and render reads
  // trajectory.h5 first).
  std::error_code ignored;
  std::filesystem::remove(
      folder / trajectory_file_name(format == RecordFormat::csv ? RecordFormat::hdf5
                                                                : RecordFormat::csv),
      ignored);
  write_file_atomically((folder / "summary.json").string(), summary_json(scenario, result));
  write_file_atomically((folder / "scenario.yaml").string(), write_scenario_yaml(scenario));
}

}  // namespace swarmbox
