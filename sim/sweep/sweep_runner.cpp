#include "sim/sweep/sweep_runner.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "sim/base/errors.hpp"
#include "sim/run/output.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox {

SweepRunner scenario_runner(const std::string& scenario_file,
                            const std::optional<std::string>& save_runs_dir) {
  // The file is read once, here: every run parses the same text (a file edited while the sweep
  // runs changes none of its runs), under the file's name, so its messages are those of
  // load_scenario_file.
  std::ifstream in(scenario_file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || std::filesystem::is_directory(scenario_file))
    load_scenario_file(scenario_file);  // throws the file's own InputError
  // Parsed once too: each run loads a copy of the tree with its overrides (ParsedScenario::load,
  // the same scenario or messages as load_scenario_text, without parsing the text again).
  auto parsed = std::make_shared<const ParsedScenario>(text.str(), scenario_file);
  return [scenario_file, parsed, save_runs_dir](const PlannedRun& run,
                                                const std::atomic<bool>& cancel) {
    const Scenario scenario = parsed->load(run.overrides);
    RunOptions options;
    options.cancel = &cancel;
    // The row needs only the metrics, which a run computes over all robots either way; keep the
    // trajectory samples only for --save-runs' trajectory file.
    options.keep_recording = save_runs_dir.has_value();
    const RunResult result = run_scenario(scenario, options);
    if (save_runs_dir)
      write_run_outputs((std::filesystem::path(*save_runs_dir) / run.id).string(), scenario,
                        result);
    return result.metrics;
  };
}

}  // namespace swarmbox
