// Which scenario a command means and how its command line changes it: `swarmbox run paper/fig3`
// finds scenarios/paper/fig3_formation_travel.yaml; `--set` and `--physics` become overrides.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox::app {

/// Where `cmake --install` puts the shipped scenarios, relative to the install prefix.
inline constexpr const char* kInstalledScenarioDir = "share/swarmbox/scenarios";

/// The folder of shipped scenarios, the first of: $SWARMBOX_SCENARIOS if set and not empty; the
/// folder given to set_installed_scenario_dir; PREFIX/share/swarmbox/scenarios when the running
/// executable is PREFIX/bin/NAME (an installed swarmbox, wherever its prefix was moved); the
/// source tree's scenarios/ (a build tree). Candidates that are not folders are skipped (except
/// $SWARMBOX_SCENARIOS, which is taken as given); none -> the first candidate, for messages.
std::string scenario_dir();

/// Another installed scenario folder to try before the executable's own (the Python module
/// passes PREFIX/share/swarmbox/scenarios, found from its own location). Empty = none.
void set_installed_scenario_dir(const std::string& folder);

struct ShippedScenario {
  std::string name;         ///< short name, e.g. "paper/fig3"
  std::string path;         ///< the YAML file
  std::string description;  ///< first comment line of the file
};

/// Every shipped scenario, sorted by name.
std::vector<ShippedScenario> shipped_scenarios();

/// A path to an existing file is returned as is; otherwise the name of a shipped scenario
/// ("paper/fig3" or "paper/fig3_formation_travel"). Throws InputError naming the choices.
std::string resolve_scenario(const std::string& name_or_path);

/// The overrides of a command line, for every command that takes them: each `--set
/// key.path=value` in order, then `--physics NAME` (empty = none) as physics=NAME, so --physics
/// wins over a --set physics=... . Throws InputError for a malformed --set.
std::vector<Override> scenario_overrides(const std::vector<std::string>& sets,
                                         const std::string& physics = "");

/// The scenario `swarmbox run` runs when none is named: the paper's obstacle avoidance.
inline constexpr const char* kDefaultScenario = "paper/fig7";

}  // namespace swarmbox::app
