// swarmbox::main (app/swarmbox.hpp): the command line, and the only place that turns how a command
// ended into an exit code: 0 success, 1 runtime failure, 2 bad input, 128 + N stopped by signal N.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/swarmbox.hpp"
#include "sim/base/closest_name.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/message_text.hpp"

namespace {

/// ", did you mean --plots?" for the first unknown option among `extras` that is close to an
/// option of `command`, or "".
std::string option_hint(const CLI::App& command, const std::vector<std::string>& extras) {
  std::vector<std::string> options;
  for (const CLI::Option* option : command.get_options()) {
    for (const auto& name : option->get_lnames()) options.push_back("--" + name);
    for (const auto& name : option->get_snames()) options.push_back("-" + name);
  }
  for (const std::string& extra : extras) {
    if (extra.size() < 2 || extra[0] != '-') continue;
    const std::string name = extra.substr(0, extra.find('='));
    if (const auto guess = swarmbox::closest_name(name, options))
      return "unknown option " + swarmbox::shown_text(name) + ", did you mean " + *guess + "?";
  }
  return "";
}

/// One line for a command-line mistake, pointing at the help of the command it concerns.
std::string usage_problem(CLI::App& app, const CLI::ParseError& error, int argc, char** argv) {
  std::string commands;
  std::vector<std::string> command_names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    commands += (commands.empty() ? "" : ", ") + sub->get_name();
    command_names.push_back(sub->get_name());
  }
  // CLI11 echoes the offending arguments whole: bound them and escape what is not plain text.
  const std::string what = swarmbox::shown_text(error.what(), 300);
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  if (parsed.empty()) {
    if (argc < 2) return "expected a command (" + commands + "); see swarmbox --help";
    const std::string first = argv[1];
    if (!first.empty() && first[0] != '-') {
      const auto guess = swarmbox::closest_name(first, command_names);
      return "unknown command `" + swarmbox::shown_text(first) + "`" +
             (guess ? ", did you mean `" + *guess + "`?" : std::string()) +
             " (commands: " + commands + "); see swarmbox --help";
    }
    return what + " (see swarmbox --help)";
  }
  const std::string see = " (see swarmbox " + parsed.front()->get_name() + " --help)";
  const std::string hint = option_hint(*parsed.front(), parsed.front()->remaining());
  if (!hint.empty()) return parsed.front()->get_name() + ": " + hint + see;
  return what + see;
}

}  // namespace

namespace swarmbox {

namespace app {
namespace {
std::string& program() {
  static std::string name = "swarmbox";
  return name;
}
}  // namespace
const std::string& program_name() {
  return program();
}
}  // namespace app

int main(int argc, char** argv) {
  if (argc > 0 && argv[0] && *argv[0]) {
    const std::string path = argv[0];
    const std::string name = path.substr(path.find_last_of('/') + 1);
    if (!name.empty()) app::program() = name;
  }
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
  // After the subcommands, so that they do not inherit it.
  app.footer(
      "Examples:\n"
      "  swarmbox list                      the shipped scenarios\n"
      "  swarmbox run paper/fig3            writes out/fig3-formation-travel/\n"
      "  swarmbox run my.yaml --set controller.c=4 -o out/c4\n"
      "  swarmbox sweep paper/fig3 --param controller.c=4,8 --seeds 4\n"
      "Exit codes: 0 success, 1 the run failed, 2 bad input (usage or scenario file).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarmbox: " << usage_problem(app, e, argc, argv) << '\n';
    return 2;
  } catch (const swarmbox::InputError& e) {
    for (const auto& message : e.messages()) std::cerr << message << '\n';
    return 2;
  } catch (const swarmbox::RuntimeFailure& e) {
    const std::vector<CLI::App*> parsed = app.get_subcommands();
    std::cerr << "swarmbox: " << (parsed.empty() ? "run" : parsed.front()->get_name())
              << " failed: " << e.what() << '\n';
    return 1;
  } catch (const swarmbox::Interrupted& e) {
    std::cerr << e.what() << '\n';
    return e.exit_code();
  } catch (const std::filesystem::filesystem_error& e) {
    // A folder or file the command could not look at or change (no permission, a full or
    // read-only disk): a runtime failure that names the path and the OS reason.
    const std::vector<CLI::App*> parsed = app.get_subcommands();
    std::cerr << "swarmbox: " << (parsed.empty() ? "run" : parsed.front()->get_name())
              << " failed: cannot use " << swarmbox::shown_text(e.path1().string(), 300) << ": "
              << e.code().message() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "swarmbox: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace swarmbox
