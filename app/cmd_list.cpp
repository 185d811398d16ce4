// swarmbox list: the shipped scenarios.
#include <cstdio>

#include "app/commands.hpp"
#include "app/scenario_lookup.hpp"

namespace swarmbox::app {

void setup_list(CLI::App& app) {
  CLI::App* list = app.add_subcommand("list", "List the shipped scenarios (run one by its name).");
  list->callback([] {
    const auto scenarios = shipped_scenarios();
    if (scenarios.empty()) {
      std::printf("no shipped scenarios found in %s (set SWARMBOX_SCENARIOS)\n",
                  scenario_dir().c_str());
      return;
    }
    for (const ShippedScenario& s : scenarios)
      std::printf("%-22s %s\n", s.name.c_str(), s.description.c_str());
  });
}

}  // namespace swarmbox::app
