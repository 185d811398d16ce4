// The real SweepRunner: each run loads the scenario file with its overrides and runs it in its
// own world on the calling worker thread.
#pragma once

#include <optional>
#include <string>

#include "sim/scenario_yaml.hpp"
#include "sim/simulation.hpp"
#include "sim/sweep.hpp"

// TODO(lead): delete this block once main has sim/simulation.cpp, the YAML loader and the Box2D
// warm-up. Until then these weak declarations let the sweep link while the implementations are
// written in parallel (a missing one is a null address, checked before use); once the real
// definitions are linked they win and nothing else changes. box2d_warm_up()'s real header is
// the Box2D engineer's: include it in sweep_runner.cpp instead.
namespace swarmbox {
[[gnu::weak]] Override parse_override(const std::string& text);
[[gnu::weak]] Scenario load_scenario_file(const std::string& path,
                                          const std::vector<Override>& overrides);
[[gnu::weak]] RunResult run_scenario(const Scenario& scenario, const RunOptions& options);
[[gnu::weak]] void write_run_outputs(const std::string& dir, const Scenario& scenario,
                                     const RunResult& result);
[[gnu::weak]] void box2d_warm_up();
}  // namespace swarmbox

namespace swarmbox {

/// False while this binary lacks the simulation core (see the TODO above).
bool simulation_core_linked();

/// `scenario_file` is the resolved path of the plan's scenario. With `save_runs_dir`, each run's
/// outputs (write_run_outputs) go to `<save_runs_dir>/<run id>/`. Warms Box2D up on the calling
/// (main) thread, so call it before the workers start.
SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir = std::nullopt);

}  // namespace swarmbox
