// One file per subcommand (cmd_*.cpp): an options struct, a setup function that binds it to
// CLI11, and a run function that takes the struct and never sees CLI11. main() alone turns
// InputError into exit code 2.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace swarmbox::app {

/// Each setup_* adds its subcommand to `app` and arranges for its run function to be called.
void setup_run(CLI::App& app);
void setup_check(CLI::App& app);
void setup_list(CLI::App& app);
void setup_render(CLI::App& app);
void setup_sweep(CLI::App& app);

/// The name the program was started as (argv[0] without its folder; "swarmbox" if none), for
/// the commands a sweep writes: a user's own executable (docs/cpp-law.md) replays its own runs.
const std::string& program_name();

}  // namespace swarmbox::app
