// swarmbox: command-line entry point. Exit codes: 0 success, 1 runtime failure, 2 bad input.
#include <cstdio>
#include <exception>
#include <iostream>

#include "app/commands.hpp"
#include "sim/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarmbox: simulate teams of differential-drive robots running consensus formation laws.\n"
      "Run `swarmbox <command> --help` for the options of one command."};
  app.set_version_flag("--version", "swarmbox 0.1.0");
  app.require_subcommand(1);
  swarmbox::app::setup_run(app);
  swarmbox::app::setup_check(app);
  swarmbox::app::setup_render(app);
  swarmbox::app::setup_list(app);
  swarmbox::app::setup_sweep(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarmbox: " << e.what() << " (see swarmbox --help)\n";
    return 2;
  } catch (const swarmbox::InputError& e) {
    for (const auto& message : e.messages()) std::cerr << message << '\n';
    return 2;
  } catch (const swarmbox::RuntimeFailure& e) {
    std::cerr << "swarmbox: run failed: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "swarmbox: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
