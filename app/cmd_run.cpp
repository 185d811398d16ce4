// swarmbox run: one scenario -> trajectory.csv, summary.json, scenario.yaml, trajectory.png.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "app/figures.hpp"
#include "app/progress.hpp"
#include "app/run_budget.hpp"
#include "app/scenario_lookup.hpp"
#include "sim/base/atomic_file.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/folder_lock.hpp"
#include "sim/base/folder_name.hpp"
#include "sim/base/json.hpp"
#include "sim/run/output.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace fs = std::filesystem;

namespace swarmbox::app {

struct RunCommandOptions {
  std::string scenario = kDefaultScenario;
  std::string output_dir;  ///< empty = out/<scenario name>
  std::vector<std::string> sets;
  std::string physics;  ///< empty = as in the file
  bool no_png = false;
  bool plots = false;
  bool quiet = false;
  bool allow_large = false;
  bool profile = false;
};

namespace {

std::string default_output_dir(const std::string& scenario_name) {
  return "out/" + folder_name(scenario_name);
}

/// Fails fast, before a possibly long run, when `dir` or one of its parents is an existing
/// non-folder (the outputs could never be written).
void require_creatable_folder(const std::string& dir) {
  std::error_code error;
  for (fs::path p = fs::path(dir); !p.empty(); p = p.parent_path()) {
    const fs::file_status status = fs::status(p, error);
    if (fs::exists(status)) {
      if (!fs::is_directory(status))
        throw InputError(dir + ": cannot be the output folder: " + p.string() +
                         " exists and is not a folder (choose another with -o)");
      return;
    }
    if (p == p.parent_path()) return;
  }
}

/// profile.json (--profile): each stage's wall seconds and process CPU seconds, summed over the
/// run's steps, their shares, and the robot-steps per second of the step loop.
std::string profile_json(const Scenario& scenario, const RunResult& result) {
  const StageProfile& p = *result.profile;
  const double robot_steps =
      static_cast<double>(scenario.robot_count()) * static_cast<double>(result.steps);
  std::string text = "{\n  \"robots\": " + std::to_string(scenario.robot_count()) +
                     ",\n  \"physics\": " + json::quote(to_string(scenario.physics)) +
                     ",\n  \"steps\": " + std::to_string(result.steps) +
                     ",\n  \"threads\": " + std::to_string(scenario.threads);
  // record_overlapped: the record stage's file writing on a worker while the main thread ran
  // the next steps' stages (from physics on). Its CPU seconds are the process's work (in the CPU
  // total and shares); its wall seconds were hidden (listed, not in the wall total or shares).
  for (const auto& [clock, times] : {std::pair{"wall", p.wall}, std::pair{"cpu", p.cpu}}) {
    const bool cpu = clock[0] == 'c';
    const double total = times.total() + (cpu ? times.record_overlapped : 0.0);
    const std::pair<const char*, double> stages[] = {
        {"sense", times.sense},   {"control", times.control},
        {"act", times.act},       {"physics", times.physics},
        {"record", times.record}, {"record_overlapped", times.record_overlapped}};
    text +=
        ",\n  " + json::quote(clock) + ": {\"step_seconds\": " + json::number(total) +
        ", \"robot_steps_per_second\": " + json::number(total > 0.0 ? robot_steps / total : 0.0);
    for (const char* part : {"seconds", "share"}) {
      text += ",\n    " + json::quote(part) + ": {";
      bool first = true;
      for (const auto& [name, seconds] : stages) {
        if (!cpu && part[1] == 'h' && std::string_view(name) == "record_overlapped")
          continue;  // wall: not a share of the step
        const double value = part[1] == 'e' ? seconds : (total > 0.0 ? seconds / total : 0.0);
        text += std::string(first ? "" : ", ") + json::quote(name) + ": " + json::number(value);
        first = false;
      }
      text += "}";
    }
    text += "}";
  }
  return text + "\n}\n";
}

/// The stages' shares on one line per clock (--profile without -q).
void print_profile(const Scenario& scenario, const RunResult& result) {
  for (const auto& [clock, p] :
       {std::pair{"wall", result.profile->wall}, std::pair{"CPU", result.profile->cpu}}) {
    const bool cpu = clock[0] == 'C';
    const double total = p.total() + (cpu ? p.record_overlapped : 0.0);
    if (total <= 0.0) continue;
    std::printf(
        "  profile (%s): sense %.1f %%, control %.1f %%, act %.1f %%, physics %.1f %%, record "
        "%.1f %% of %.3f s in the steps: %.3g M robot-steps/s\n",
        clock, 100 * p.sense / total, 100 * p.control / total, 100 * p.act / total,
        100 * p.physics / total, 100 * p.record / total, total,
        static_cast<double>(scenario.robot_count()) * static_cast<double>(result.steps) / total /
            1e6);
    if (p.record_overlapped > 0.0)
      std::printf(cpu ? "  profile (CPU): of which %.1f %% recording overlapped (on a worker)\n"
                      : "  profile (wall): %.3f s more recording overlapped the stages, hidden\n",
                  cpu ? 100 * p.record_overlapped / total : p.record_overlapped);
  }
}

void run_command(const RunCommandOptions& options) {
  const std::vector<Override> overrides = scenario_overrides(options.sets, options.physics);
  const std::string path = resolve_scenario(options.scenario);
  const Scenario scenario = load_scenario_file(path, overrides);
  // With --no-png the samples are streamed to disk and never held in memory.
  require_budget(scenario, path, options.allow_large, /*streamed=*/options.no_png);
  for (const std::string& warning : scenario.warnings) std::cerr << warning << '\n';
  const std::string dir =
      options.output_dir.empty() ? default_output_dir(scenario.name) : options.output_dir;
  require_creatable_folder(dir);

  // One writer per folder, from before the run to the last figure.
  const FolderLock lock(dir);

  ProgressBar bar(scenario.name, options.quiet);
  RunOptions run_options;
  if (bar.enabled()) run_options.progress = [&](double fraction) { bar.update(fraction); };
  // The trajectory goes to disk as the run goes; the samples stay in memory only for the figures.
  const std::unique_ptr<RecordingSink> sink = open_trajectory_sink(dir, scenario);
  run_options.sink = sink.get();
  run_options.keep_recording = !options.no_png;
  run_options.profile = options.profile;
  const RunResult result = run_scenario(scenario, run_options);
  bar.finish();

  write_run_outputs(dir, scenario, result);
  std::string files =
      std::string(trajectory_file_name(scenario.record.format)) + ",summary.json,scenario.yaml";
  // Figures (and a profile) of an earlier run in the same folder would no longer match its data.
  for (const char* stale :
       {"trajectory.png", "formation_error.png", "headings.png", "profile.json"})
    std::filesystem::remove(std::filesystem::path(dir) / stale);
  if (result.profile) {
    write_file_atomically((fs::path(dir) / "profile.json").string(),
                          profile_json(scenario, result));
    files += ",profile.json";
  }
  if (!options.no_png) {
    render::RenderOptions render_options;
    render_options.plots = options.plots;
    // Figures of a large run take seconds: their own bar (none with -q or off a terminal).
    ProgressBar figures_bar("figures", options.quiet);
    if (figures_bar.enabled())
      render_options.progress = [&figures_bar](double f) { figures_bar.update(f); };
    files += "," + write_figures(dir, scenario, result.metrics, result.recording, render_options);
    figures_bar.finish();
  }
  if (options.quiet) return;
  const Metrics& m = result.metrics;
  std::printf("%s: %d robots, %s, %s, %.1f s simulated in %.3f s\n", scenario.name.c_str(),
              scenario.robot_count(), scenario.controller.law().name.c_str(),
              to_string(scenario.physics), scenario.duration, result.wall_seconds);
  std::printf("  formation_error %.4g m (tolerance %.3g m), %s", m.formation_error, m.tolerance,
              m.converged ? "converged" : "not converged");
  if (m.convergence_time) std::printf(" at t = %.2f s", *m.convergence_time);
  std::printf("\n");
  if (result.profile) print_profile(scenario, result);
  std::printf("  wrote %s/{%s}\n", dir.c_str(), files.c_str());
}

}  // namespace

void setup_run(CLI::App& app) {
  auto options = std::make_shared<RunCommandOptions>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Run one scenario (default: paper/fig7, the paper's obstacle avoidance) and write "
      "trajectory.csv, summary.json, scenario.yaml and trajectory.png into the output folder.");
  run->add_option("SCENARIO", options->scenario,
                  "Scenario file, or the name of a shipped one (see `swarmbox list`)")
      ->capture_default_str();
  run->add_option("-o,--output", options->output_dir,
                  "Output folder, created if needed; its files are overwritten "
                  "(default: out/<scenario name>)")
      ->type_name("DIR");
  run->add_option("--set", options->sets,
                  "Override a scenario value, repeatable (key paths: scenarios/README.md): "
                  "--set controller.c=4 --set robots.poses.0.2=90deg")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  run->add_option("--physics", options->physics,
                  "Physics backend, overriding the file's: kinematic (the paper's ideal model) "
                  "or box2d (rigid bodies, wheel limits, contacts)")
      ->check(CLI::IsMember({"box2d", "kinematic"}));
  CLI::Option* no_png = run->add_flag("--no-png", options->no_png, "Do not render trajectory.png");
  run->add_flag("--plots", options->plots,
                "Also render formation_error.png and headings.png (time series)")
      ->excludes(no_png);
  run->add_flag("-q,--quiet", options->quiet, "No progress bar and no summary on stdout");
  run->add_flag("--allow-large", options->allow_large, kAllowLargeHelp);
  run->add_flag("--profile", options->profile,
                "Time each stage of the step (sense, control, act, physics, record) and write "
                "their seconds and shares to profile.json (and a line on stdout without -q)");
  run->footer("Exit codes: 0 success, 1 the run failed, 2 bad input (nothing is written then).");
  run->callback([options] { run_command(*options); });
}

}  // namespace swarmbox::app
