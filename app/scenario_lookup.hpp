// Shipped scenarios: `swarmbox run paper/fig3` finds scenarios/paper/fig3_formation_travel.yaml.
#pragma once

#include <string>
#include <vector>

namespace swarmbox::app {

/// The folder of shipped scenarios: $SWARMBOX_SCENARIOS if set, else the source tree's.
std::string scenario_dir();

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

/// The scenario `swarmbox run` runs when none is named: the paper's obstacle avoidance.
inline constexpr const char* kDefaultScenario = "paper/fig7";

}  // namespace swarmbox::app
