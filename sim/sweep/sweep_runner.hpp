// The real SweepRunner: each run loads the scenario file with its overrides and runs it in its
// own world on the calling worker thread. Also the two loader calls the sweep command needs
// before the workers start.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_yaml.hpp"
#include "sim/sweep/sweep.hpp"

namespace swarmbox {

/// `--set` texts as overrides (parse_override). Throws InputError.
std::vector<Override> parse_sets(const std::vector<std::string>& texts);

/// The scenario file with `sets` applied: the base every run of a sweep starts from (its seed is
/// the plan's base seed). Throws InputError for a bad file or override.
Scenario load_base_scenario(const std::string& scenario_file, const std::vector<Override>& sets);

/// `scenario_file` is the resolved path of the plan's scenario. With `save_runs_dir`, each run's
/// outputs (write_run_outputs) go to `<save_runs_dir>/<run id>/`.
SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir = std::nullopt);

}  // namespace swarmbox
