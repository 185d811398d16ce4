#include "sim/run/budget.hpp"

#include "sim/base/number_text.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox {

namespace {

/// Bytes of one trajectory.csv row: 11 fields of about 9 characters and a mode word.
constexpr double kCsvBytesPerRow = 100.0;

}  // namespace

RunEstimate estimate_run(const Scenario& scenario) {
  RunEstimate estimate;
  const double robots = static_cast<double>(scenario.robot_count());
  const double steps = static_cast<double>(scenario.step_count());
  estimate.robot_steps = steps * robots;
  estimate.samples = static_cast<double>(scenario.step_count() / scenario.record_stride()) + 1.0;
  // What Simulation reserves up front: a RobotSample per robot and sample, and two doubles per
  // sample (time, formation error).
  estimate.memory_bytes = estimate.samples * (robots * static_cast<double>(sizeof(RobotSample)) +
                                              2.0 * static_cast<double>(sizeof(double)));
  estimate.trajectory_bytes = estimate.samples * robots * kCsvBytesPerRow;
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
                       "); raise record.every, shorten duration or use fewer robots, or pass "
                       "--allow-large");
  if (estimate.trajectory_bytes > limits.trajectory_bytes)
    problems.push_back("would write about " + byte_text(estimate.trajectory_bytes) +
                       " of trajectory.csv (limit " + byte_text(limits.trajectory_bytes) +
                       "); raise record.every, shorten duration or use fewer robots, or pass "
                       "--allow-large");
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
