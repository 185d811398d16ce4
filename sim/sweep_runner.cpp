#include "sim/sweep_runner.hpp"

#include <filesystem>

#include "sim/box2d_world.hpp"
#include "sim/errors.hpp"
#include "sim/scenario_yaml.hpp"
#include "sim/simulation.hpp"

namespace swarmbox {

std::vector<Override> parse_sets(const std::vector<std::string>& texts) {
  std::vector<Override> overrides;
  for (const auto& text : texts) overrides.push_back(parse_override(text));
  return overrides;
}

Scenario load_base_scenario(const std::string& scenario_file, const std::vector<Override>& sets) {
  return load_scenario_file(scenario_file, sets);
}

SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir) {
  // Box2D registers contact types and bumps global counters lazily: one throw-away world step
  // on this thread first, so the workers never race on them (DESIGN.md, Box2D notes).
  box2d_warm_up();
  return [scenario_file, save_runs_dir](const PlannedRun& run, const std::atomic<bool>& cancel) {
    const Scenario scenario = load_scenario_file(scenario_file, run.overrides);
    RunOptions options;
    options.cancel = &cancel;
    const RunResult result = run_scenario(scenario, options);
    if (save_runs_dir)
      write_run_outputs((std::filesystem::path(*save_runs_dir) / run.id).string(), scenario,
                        result);
    return result.metrics;
  };
}

}  // namespace swarmbox
