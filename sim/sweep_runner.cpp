#include "sim/sweep_runner.hpp"

#include <filesystem>

#include "sim/errors.hpp"
#include "sim/scenario_yaml.hpp"
#include "sim/simulation.hpp"

// TODO(lead): once merged, delete SWARMBOX_SWEEP_HAS_CORE and SWARMBOX_SWEEP_HAS_BOX2D
// (sim/CMakeLists.txt sets them when simulation.cpp / box2d_world.cpp exist) and keep the first
// branch of each #if. They let the sweep branch build before the simulation core and the Box2D
// backend were in main. Weak references would not do: a weak undefined symbol never pulls its
// object out of the static library.
#if SWARMBOX_SWEEP_HAS_BOX2D
#include "sim/box2d_world.hpp"
#endif

namespace swarmbox {

#if !SWARMBOX_SWEEP_HAS_CORE
namespace {

[[noreturn]] void no_core() {
  throw RuntimeFailure("this swarmbox was built without the simulation core (sim/simulation.cpp)");
}

}  // namespace
#endif

bool simulation_core_linked() {
#if SWARMBOX_SWEEP_HAS_CORE
  return true;
#else
  return false;
#endif
}

std::vector<Override> parse_sets(const std::vector<std::string>& texts) {
#if SWARMBOX_SWEEP_HAS_CORE
  std::vector<Override> overrides;
  for (const auto& text : texts) overrides.push_back(parse_override(text));
  return overrides;
#else
  (void)texts;
  no_core();
#endif
}

Scenario load_base_scenario(const std::string& scenario_file, const std::vector<Override>& sets) {
#if SWARMBOX_SWEEP_HAS_CORE
  return load_scenario_file(scenario_file, sets);
#else
  (void)scenario_file, (void)sets;
  no_core();
#endif
}

SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir) {
  // Box2D registers contact types and bumps global counters lazily: one throw-away world step
  // on this thread first, so the workers never race on them (DESIGN.md, Box2D notes).
#if SWARMBOX_SWEEP_HAS_BOX2D
  box2d_warm_up();
#endif
  return [scenario_file, save_runs_dir](const PlannedRun& run, const std::atomic<bool>& cancel) {
#if SWARMBOX_SWEEP_HAS_CORE
    const Scenario scenario = load_scenario_file(scenario_file, run.overrides);
    RunOptions options;
    options.cancel = &cancel;
    const RunResult result = run_scenario(scenario, options);
    if (save_runs_dir)
      write_run_outputs((std::filesystem::path(*save_runs_dir) / run.id).string(), scenario,
                        result);
    return result.metrics;
#else
    (void)run, (void)cancel, (void)scenario_file, (void)save_runs_dir;
    no_core();
    return Metrics{};
#endif
  };
}

}  // namespace swarmbox
