#include "app/commands.hpp"

namespace swarmbox::app {

void setup_list(CLI::App& app) {
  app.add_subcommand("list", "(not implemented yet)");
}

}  // namespace swarmbox::app
