// The resource budget (sim/run/budget.hpp) as the commands apply it: refused unless
// --allow-large, the messages prefixed with the scenario file.
#pragma once

#include <string>
#include <vector>

#include "sim/base/errors.hpp"
#include "sim/run/budget.hpp"

namespace swarmbox::app {

/// The help text of --allow-large, the same for every command.
inline constexpr const char* kAllowLargeHelp =
    "Run even beyond the resource budget (2e8 robot-steps, 4.29 GB of recording in memory, "
    "4.29 GB of trajectory file); see scenarios/README.md";

/// "<path>: budget: ..." for each limit `scenario` exceeds; empty if within it or `allow_large`.
/// `streamed`: the run streams its recording to disk (run --no-png), so its samples take no memory.
inline std::vector<std::string> budget_messages(const Scenario& scenario, const std::string& path,
                                                bool allow_large, bool streamed = false) {
  std::vector<std::string> messages;
  if (allow_large) return messages;
  for (const std::string& problem : budget_problems(estimate_run(scenario, streamed)))
    messages.push_back(path + ": over the resource budget: " + problem);
  return messages;
}

/// Throws InputError (exit code 2, before anything is written) when `scenario` is over budget.
inline void require_budget(const Scenario& scenario, const std::string& path, bool allow_large,
                           bool streamed = false) {
  const std::vector<std::string> messages = budget_messages(scenario, path, allow_large, streamed);
  if (!messages.empty()) throw InputError(messages);
}

}  // namespace swarmbox::app
