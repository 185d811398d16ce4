#include "sim/sweep/sweep_runner.hpp"

#include <filesystem>

#include "sim/run/output.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {

SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir) {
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
