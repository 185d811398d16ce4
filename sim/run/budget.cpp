#include "sim/run/budget.hpp"

#include "sim/base/number_text.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox {

RunEstimate estimate_run(const Scenario& scenario, bool streamed) {
  RunEstimate estimate;
  const double robots = static_cast<double>(scenario.robot_count());
  const double recorded =
      scenario.record.robots.empty() ? robots : static_cast<double>(scenario.record.robots.size());
  const double steps = static_cast<double>(scenario.step_count());
  estimate.robot_steps = steps * robots;
  estimate.samples = static_cast<double>(scenario.step_count() / scenario.record_stride()) + 1.0;
  estimate.streamed = streamed;
  estimate.format = scenario.record.format;
  // Per sample, whatever is recorded: time, formation error, heading error and the centroid
  // (over all robots), kept for the metrics.
  const double series = estimate.samples * 5.0 * static_cast<double>(sizeof(double));
  if (streamed) {
    estimate.memory_bytes =
        series + sink_buffer_bytes(scenario.record.format, static_cast<int>(recorded));
  } else {
    // What Simulation reserves up front: a RobotSample per recorded robot and sample.
    estimate.memory_bytes =
        estimate.samples * recorded * static_cast<double>(sizeof(RobotSample)) + series;
  }
  estimate.trajectory_bytes =
      estimate.samples * recorded * disk_bytes_per_robot_sample(scenario.record.format);
  return estimate;
}

std::vector<std::string> budget_problems(const RunEstimate& estimate, const RunLimits& limits) {
  std::vector<std::string> problems;
  if (estimate.robot_steps > limits.robot_steps)
    problems.push_back("needs " + significant_number(estimate.robot_steps, 3) +
                       " robot-steps (control steps x robots; limit " +
                       significant_number(limits.robot_steps, 3) +
                       "); shorten duration, raise dt or use fewer robots, or pass --allow-large");
  if (estimate.memory_bytes > limits.memory_bytes)
    problems.push_back("needs about " + byte_text(estimate.memory_bytes) +
                       " of memory for its recording (" + significant_number(estimate.samples, 3) +
                       " samples; limit " + byte_text(limits.memory_bytes) +
                       "); raise record.every, shorten duration, use fewer robots" +
                       (estimate.streamed ? "" : ", run with --no-png (streams it to disk)") +
                       ", or pass --allow-large");
  if (estimate.trajectory_bytes > limits.trajectory_bytes)
    problems.push_back(
        "would write about " + byte_text(estimate.trajectory_bytes) + " of " +
        trajectory_file_name(estimate.format) + " (limit " + byte_text(limits.trajectory_bytes) +
        "); raise record.every, shorten duration, use fewer robots or record.format: hdf5, "
        "or pass --allow-large");
  return problems;
}

std::string byte_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int unit = 0;
  while (bytes >= 1000.0 && unit < 5) {
    bytes /= 1000.0;
    ++unit;
  }
  return significant_number(bytes, 3) + " " + units[unit];
}

}  // namespace swarmbox
