#include "app/commands.hpp"

namespace swarmbox::app {

void setup_run(CLI::App& app) {
  app.add_subcommand("run", "(not implemented yet)");
}

}  // namespace swarmbox::app
