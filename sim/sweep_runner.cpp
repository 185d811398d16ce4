#include "sim/sweep_runner.hpp"

#include <filesystem>

#include "sim/errors.hpp"
#include "sim/scenario_yaml.hpp"
#include "sim/simulation.hpp"

namespace swarmbox {

bool simulation_core_linked() {
  return &parse_override != nullptr && &load_scenario_file != nullptr && &run_scenario != nullptr &&
         &write_run_outputs != nullptr;
}

SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir) {
  // Box2D registers contact types and bumps global counters lazily: one throw-away world step
  // on this thread first, so the workers never race on them (DESIGN.md, Box2D notes).
  if (&box2d_warm_up != nullptr) box2d_warm_up();
  return [scenario_file, save_runs_dir](const PlannedRun& run, const std::atomic<bool>& cancel) {
    if (!simulation_core_linked())
      throw RuntimeFailure("this swarmbox was built without the simulation core");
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
