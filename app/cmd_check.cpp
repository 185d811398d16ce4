// swarmbox check: parse and validate scenario files, report the graph against Assumption 1.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/run_budget.hpp"
#include "app/scenario_lookup.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"
#include "sim/scenario/scenario_yaml.hpp"
#include "sim/sensing/graph.hpp"

namespace swarmbox::app {

struct CheckCommandOptions {
  std::vector<std::string> scenarios;
  std::vector<std::string> sets;
  std::string physics;  ///< empty = as in each file
  bool allow_large = false;
  bool print = false;  ///< also print each file's fully resolved scenario.yaml
};

namespace {

const char* yes_no(bool value) {
  return value ? "yes" : "no";
}

/// "1 box", "3 boxes", "0 circles".
std::string counted(int n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : noun.ends_with("x") ? "es" : "s");
}

void check_command(const CheckCommandOptions& options) {
  const std::vector<Override> overrides = scenario_overrides(options.sets, options.physics);
  std::vector<std::string> problems;
  for (const std::string& name : options.scenarios) {
    std::string path = name;
    try {
      path = resolve_scenario(name);
      // The loader checks everything a run would refuse, the start overlaps of box2d included.
      const Scenario scenario = load_scenario_file(path, overrides);
      // Over the budget is refused like any other problem (a run would be).
      std::vector<std::string> over = budget_messages(scenario, path, options.allow_large);
      if (!over.empty()) {
        problems.insert(problems.end(), over.begin(), over.end());
        continue;
      }
      const GraphReport report = analyse_graph(scenario);
      std::printf("%s: ok: \"%s\", %d robots, law %s, physics %s, %.6g s at dt %.6g s\n",
                  path.c_str(), scenario.name.c_str(), scenario.robot_count(),
                  scenario.controller.law().name.c_str(), to_string(scenario.physics),
                  scenario.duration, scenario.dt);
      std::printf("  graph %s%s: %zu edges, balanced %s, strongly connected %s\n",
                  to_string(scenario.graph.kind),
                  report.time_varying ? " (time-varying; at the initial poses)" : "", report.edges,
                  yes_no(report.balanced), yes_no(report.strongly_connected));
      const RunEstimate estimate = estimate_run(scenario);
      const RunEstimate streamed = estimate_run(scenario, /*streamed=*/true);
      std::printf(
          "  budget: %s robot-steps, %s samples, recording %s in memory (streamed with "
          "--no-png: %s), %s about %s%s\n",
          significant_number(estimate.robot_steps, 3).c_str(),
          significant_number(estimate.samples, 3).c_str(), byte_text(estimate.memory_bytes).c_str(),
          byte_text(streamed.memory_bytes).c_str(), trajectory_file_name(scenario.record.format),
          byte_text(estimate.trajectory_bytes).c_str(),
          options.allow_large ? " (--allow-large: not limited)" : "");
      for (const ObstacleFieldSpec& field : scenario.obstacle_fields) {
        int kinds[3] = {0, 0, 0};
        for (int k = field.first; k < field.first + field.count; ++k)
          ++kinds[static_cast<int>(scenario.obstacles[static_cast<std::size_t>(k)].shape)];
        std::printf(
            "  obstacles.%d.generate: %s (%s, %s, %s) at seed %llu, obstacles.%d to %d of "
            "the expanded list%s\n",
            field.entry, counted(field.count, "obstacle").c_str(),
            counted(kinds[0], "circle").c_str(), counted(kinds[1], "box").c_str(),
            counted(kinds[2], "polygon").c_str(), static_cast<unsigned long long>(scenario.seed),
            field.first, field.first + field.count - 1,
            options.print ? "" : " (--print lists them)");
      }
      if (options.print) std::printf("%s", write_scenario_yaml(scenario).c_str());
      for (const std::string& warning : scenario.warnings)
        std::fprintf(stderr, "%s\n", warning.c_str());
      for (const std::string& warning : feasibility_warnings(scenario, report))
        std::fprintf(stderr, "%s: warning: %s\n", path.c_str(), warning.c_str());
    } catch (const InputError& e) {
      // With several files, say which one a --set was rejected for.
      for (const std::string& message : e.messages())
        problems.push_back(options.scenarios.size() > 1 && message.rfind("--set ", 0) == 0
                               ? path + ": " + message
                               : message);
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace

void setup_check(CLI::App& app) {
  auto options = std::make_shared<CheckCommandOptions>();
  CLI::App* check = app.add_subcommand(
      "check",
      "Parse and validate scenario files without running them; report whether the graph meets "
      "the paper's Assumption 1 (balanced, strongly connected) and warn about infeasible "
      "formations. Exit code 2 if any file is invalid.");
  check
      ->add_option("SCENARIO", options->scenarios,
                   "Scenario files or shipped names (see `swarmbox list`)")
      ->required();
  check
      ->add_option("--set", options->sets,
                   "Override a value in every file before checking, repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  check->add_option("--physics", options->physics, "Backend to check for, overriding the files")
      ->check(CLI::IsMember({"box2d", "kinematic"}));
  check->add_flag("--allow-large", options->allow_large, kAllowLargeHelp);
  check->add_flag("--print", options->print,
                  "Also print each file's fully resolved scenario (as a run's scenario.yaml, "
                  "generated poses and obstacles written out)");
  check->callback([options] { check_command(*options); });
}

}  // namespace swarmbox::app
