#include "app/commands.hpp"

namespace swarmbox::app {

void setup_check(CLI::App& app) {
  app.add_subcommand("check", "(not implemented yet)");
}

}  // namespace swarmbox::app
