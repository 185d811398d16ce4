// Scenario files: YAML -> Scenario with validation, `--set key.path=value` overrides, and the
// fully resolved scenario written back. Every error names file:line:col and the key path:
//   fig3.yaml:14:7: controller.c: expected a number, got "eight"
// and all problems of a file are reported at once (InputError::messages()).
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// One `--set key.path=value` (sweeps use the same form). Sequence items are addressed by
/// index: `robots.poses.0.2=0`.
struct Override {
  std::string path;
  std::string value;
};

/// Parses "key.path=value". Throws InputError on a missing '=' or an empty path.
Override parse_override(const std::string& text);

/// Loads and validates a scenario file, applying overrides on top of the file's values (an
/// override is validated exactly like a value in the file; its errors name `--set key=value`).
/// `robots.generate` is expanded into `poses`. Throws InputError listing every problem found.
Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides = {});

/// The same from text; `display_name` stands for the file name in messages.
Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const std::vector<Override>& overrides = {});

/// The fully resolved scenario as YAML (every key, defaults applied, angles in radians), so that
/// load_scenario_text(write_scenario_yaml(s)) reproduces s exactly.
std::string write_scenario_yaml(const Scenario& scenario);

}  // namespace swarmbox
