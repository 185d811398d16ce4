// The real SweepRunner: each run loads the scenario (the file's text, read once when the runner is
// made) with its overrides and runs it in its own world on the calling worker thread.
#pragma once

#include <optional>
#include <string>

#include "sim/sweep/sweep.hpp"

namespace swarmbox {

/// `scenario_file` is the resolved path of the plan's scenario. With `save_runs_dir`, each run's
/// outputs (write_run_outputs) go to `<save_runs_dir>/<run id>/`.
SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir = std::nullopt);

}  // namespace swarmbox
