#include "sim/sweep_runner.hpp"

#include <filesystem>

#include "sim/errors.hpp"
#include "sim/scenario_yaml.hpp"
#include "sim/simulation.hpp"

// TODO(lead): remove this block once main has sim/simulation.cpp, the YAML loader and the Box2D
// warm-up. Until then these weak declarations let the sweep link (and fail each run with a clear
// message) while the implementations are written in parallel; once the real definitions are
// linked they win and nothing else changes. box2d_warm_up()'s real name/header is the Box2D
// engineer's: include that header here and drop the weak declaration.
namespace swarmbox {
[[gnu::weak]] Scenario load_scenario_file(const std::string& path,
                                          const std::vector<Override>& overrides);
[[gnu::weak]] RunResult run_scenario(const Scenario& scenario, const RunOptions& options);
[[gnu::weak]] void write_run_outputs(const std::string& dir, const Scenario& scenario,
                                     const RunResult& result);
[[gnu::weak]] void box2d_warm_up();
}  // namespace swarmbox

namespace swarmbox {

SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir) {
  // Box2D registers contact types and bumps global counters lazily: one throw-away world step
  // on this thread first, so the workers never race on them (DESIGN.md, Box2D notes).
  if (&box2d_warm_up != nullptr) box2d_warm_up();
  return [scenario_file, save_runs_dir](const PlannedRun& run, const std::atomic<bool>& cancel) {
    if (&load_scenario_file == nullptr || &run_scenario == nullptr)
      throw RuntimeFailure("this swarmbox was built without the simulation core");
    const Scenario scenario = load_scenario_file(scenario_file, run.overrides);
    RunOptions options;
    options.cancel = &cancel;
    const RunResult result = run_scenario(scenario, options);
    if (save_runs_dir && &write_run_outputs != nullptr)
      write_run_outputs((std::filesystem::path(*save_runs_dir) / run.id).string(), scenario,
                        result);
    return result.metrics;
  };
}

}  // namespace swarmbox
