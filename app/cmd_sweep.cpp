// swarmbox sweep: a grid of `--param` values x seeds on -j workers into DIR/results.csv, and
// `swarmbox sweep --merge DIR... -o OUT` to join shard folders. See docs/sweeps.md.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.hpp"
#include "app/progress.hpp"
#include "app/run_budget.hpp"
#include "app/scenario_lookup.hpp"
#include "app/sweep_figures.hpp"
#include "sim/base/atomic_file.hpp"
#include "sim/base/closest_name.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/folder_lock.hpp"
#include "sim/base/folder_name.hpp"
#include "sim/base/message_text.hpp"
#include "sim/base/number_text.hpp"
#include "sim/base/shell_quote.hpp"
#include "sim/sweep/sweep.hpp"
#include "sim/sweep/sweep_runner.hpp"
#include "sim/sweep/sweep_summary.hpp"

namespace swarmbox::app {

namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string scenario;             ///< path or shipped name; empty with --merge
  std::vector<std::string> params;  ///< key.path=SPEC
  std::vector<std::string> sets;    ///< key.path=value, applied to every run
  int seeds = 1;
  int jobs = 0;        ///< 0 = all cores
  std::string output;  ///< -o; empty = out/sweep-<scenario name>[-shard<I>of<N>]
  bool resume = false;
  std::string shard;  ///< "I/N"; empty = the whole plan
  bool save_runs = false;
  bool quiet = false;
  bool allow_large = false;
  std::vector<std::string> plots{"formation_error", "convergence_time"};
  std::vector<std::string> merge;  ///< shard folders to join into -o
};

/// Every rule that involves more than one option.
void check_options(const SweepOptions& options) {
  std::vector<std::string> problems;
  if (!options.merge.empty()) {
    if (options.output.empty())
      problems.emplace_back("sweep --merge: give the merged folder with -o OUT");
    if (!options.scenario.empty() || !options.params.empty() || !options.sets.empty() ||
        options.resume || !options.shard.empty() || options.save_runs)
      problems.emplace_back(
          "sweep --merge DIR... -o OUT only joins finished shard folders: drop SCENARIO, --param, "
          "--set, --resume, --shard and --save-runs");
  } else {
    if (options.scenario.empty())
      problems.emplace_back("sweep: give a SCENARIO (a file or a shipped name, see swarmbox list)");
  }
  if (options.seeds < 1)
    problems.push_back("--seeds " + std::to_string(options.seeds) + ": must be at least 1");
  if (options.jobs < 0)
    problems.push_back("-j " + std::to_string(options.jobs) +
                       ": must be at least 1 (0 = all cores)");
  for (const auto& metric : options.plots)
    if (!metric_index(metric)) {
      std::string known;
      for (const auto& name : metric_names()) known += (known.empty() ? "" : ", ") + name;
      const auto guess = closest_name(metric, metric_names());
      problems.push_back("--plot " + shown_text(metric) + ": not a metric" +
                         (guess ? ", did you mean " + *guess + "?" : std::string()) + " (one of " +
                         known + ")");
    }
  if (!problems.empty()) throw InputError(problems);
}

std::string resume_command(const SweepOptions& options, const std::string& dir) {
  std::string command = "swarmbox sweep " + shell_quote(options.scenario);
  for (const auto& param : options.params) command += " --param " + shell_quote(param);
  for (const auto& set : options.sets) command += " --set " + shell_quote(set);
  command += " --seeds " + std::to_string(options.seeds);
  if (!options.shard.empty()) command += " --shard " + options.shard;
  if (options.allow_large) command += " --allow-large";
  return command + " -o " + shell_quote(dir) + " --resume";
}

// SIGINT / SIGTERM: stop dispatching, cancel the running runs, keep the finished rows. A second
// signal gets the default action (the handler resets it), so a stuck sweep still dies.
std::atomic<bool> stop_requested{false};
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_stop_signal(int signal_number) {
  stop_signal = signal_number;
  stop_requested.store(true);
  std::signal(signal_number, SIG_DFL);
}

/// SIGINT and SIGTERM stop the sweep while it lives; the previous handlers come back after.
class StopSignals {
 public:
  StopSignals() {
    stop_requested = false;
    stop_signal = 0;
    previous_int_ = std::signal(SIGINT, on_stop_signal);
    previous_term_ = std::signal(SIGTERM, on_stop_signal);
  }
  ~StopSignals() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  void (*previous_int_)(int) = nullptr;
  void (*previous_term_)(int) = nullptr;
};

/// ", plot_formation_error.png, plot_convergence_time.png" for the summary line.
std::string plot_list(const std::vector<std::string>& paths) {
  std::string list;
  for (const auto& path : paths) list += ", " + fs::path(path).filename().string();
  return list;
}

/// The pass fractions at the end of a sweep: a table of every grid point when there are at most
/// 20, otherwise the whole sweep's fractions on one line (sweep_summary.csv has every point).
void print_pass_fractions(const SweepSummary& summary) {
  constexpr std::size_t kMaxTablePoints = 20;
  if (summary.points.size() <= kMaxTablePoints) {
    std::cerr << "sweep: pass fractions over each point's ok runs (passed = converged and "
                 "contact-free):\n"
              << pass_fraction_table(summary);
    return;
  }
  GridPoint all;
  for (const auto& point : summary.points) {
    all.runs += point.runs;
    all.failed += point.failed;
    all.converged += point.converged;
    all.contact_free += point.contact_free;
    all.passed += point.passed;
  }
  auto shown = [&](std::size_t count) {
    const auto fraction = all.fraction(count);
    return fraction ? shortest_number(std::round(*fraction * 1000.0) / 1000.0) : std::string("-");
  };
  std::cerr << "sweep: over all " << all.ok() << " ok runs of " << summary.points.size()
            << " points: converged " << shown(all.converged) << ", contact-free "
            << shown(all.contact_free) << ", passed " << shown(all.passed)
            << " (per point: converged_fraction, contact_free_fraction, passed_fraction in "
               "sweep_summary.csv)\n";
}

/// Threads for the end-of-sweep plots: -j (0 = all cores).
int plot_threads(const SweepOptions& options) {
  return options.jobs > 0 ? options.jobs
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void run_merge(const SweepOptions& options) {
  const FolderLock lock(options.output);
  const auto outcome = merge_sweeps(options.merge, options.output);
  std::vector<std::string> plot_files;
  {
    const auto manifest = read_sweep_manifest((fs::path(options.output) / "sweep.json").string());
    const SweepPlan plan = make_sweep_plan(manifest.request);
    const auto summary = summarize_sweep(plan, read_sweep_rows(options.output, plan));
    const auto plots =
        write_sweep_plots(options.output, plan, summary, options.plots, {}, plot_threads(options));
    if (!plots.skipped.empty()) std::cerr << "sweep: " << plots.skipped << '\n';
    plot_files = plots.written;
    if (!options.quiet) print_pass_fractions(summary);
  }
  if (!options.quiet) {
    std::cerr << "sweep: merged " << outcome.rows << " of " << outcome.planned << " runs into "
              << (fs::path(options.output) / "results.csv").string() << plot_list(plot_files)
              << '\n';
  }
  if (!outcome.missing.empty()) {
    std::cerr << "sweep: warning: " << outcome.missing.size()
              << " runs have no row yet (first: " << outcome.missing.front()
              << "); resume their shards, then merge again\n";
  }
}

void run_sweep_command(const SweepOptions& options) {
  check_options(options);
  if (!options.merge.empty()) return run_merge(options);

  // Everything the plan needs is checked before anything is written.
  const std::string scenario_file = resolve_scenario(options.scenario);
  SweepRequest request;
  request.scenario = options.scenario;
  request.program = program_name();
  request.sets = scenario_overrides(options.sets);
  std::vector<std::string> problems;
  for (const auto& param : options.params) {
    try {
      request.params.push_back(parse_param(param));
    } catch (const InputError& error) {
      problems.insert(problems.end(), error.messages().begin(), error.messages().end());
    }
  }
  if (!problems.empty()) throw InputError(problems);
  const Scenario base = load_scenario_file(scenario_file, request.sets);  // the plan's base seed
  for (const std::string& warning : base.warnings) std::cerr << warning << '\n';
  // A misspelt --param key would make every run an error row: refuse it before the first run.
  // (A bad value is one run's problem, which the sweep records and goes on.)
  for (std::size_t k = 0; k < request.params.size(); ++k) {
    const ParamSpec& param = request.params[k];
    std::vector<Override> with_param = request.sets;
    with_param.push_back({param.path, param.values.front()});
    try {
      load_scenario_file(scenario_file, with_param);
    } catch (const InputError& error) {
      const std::string label = "--set " + param.path + "=" + param.values.front() + ": ";
      for (const auto& message : error.messages())
        if (message.rfind(label, 0) == 0 && message.find(": unknown key") != std::string::npos)
          problems.push_back("--param " + shown_text(options.params[k]) + ": " +
                             message.substr(label.size()));
    }
  }
  if (!problems.empty()) throw InputError(problems);
  request.seeds = options.seeds;
  request.base_seed = base.seed;
  const SweepPlan plan = make_sweep_plan(request);
  // Every grid point once, before any run (its seeds differ in nothing these look at): its
  // resource budget, and whether anything in it draws on the seed. A point whose values are
  // invalid is skipped: it becomes an error row of the sweep.
  bool random = false;
  for (const PlannedRun& run : plan.runs) {
    if (run.seed_index != 0) continue;
    std::optional<Scenario> point;
    try {
      point = load_scenario_file(scenario_file, run.overrides);
    } catch (const InputError&) {
      continue;
    }
    random = random || depends_on_seed(*point);
    const bool budget_done = options.allow_large || problems.size() >= 5;  // 5: enough to show
    if (!budget_done)
      for (std::string& message : budget_messages(*point, scenario_file, false))
        problems.push_back("run " + run.id + ": " + std::move(message));
    if (budget_done && (random || options.seeds <= 1)) break;
  }
  if (!problems.empty()) throw InputError(problems);
  if (options.seeds > 1 && !random)
    std::cerr << "sweep: warning: nothing in this scenario is random (no random_disk layout, "
                 "no generated obstacles, no noise, no comm.dropout, no ray noise with "
                 "avoidance), so its "
              << options.seeds << " seeds give " << options.seeds
              << " identical runs of each point\n";
  std::optional<Shard> shard;
  if (!options.shard.empty()) shard = parse_shard(options.shard);

  SweepSettings settings;
  settings.dir = options.output;
  if (settings.dir.empty()) {
    settings.dir = "out/sweep-" + folder_name(base.name);
    if (shard)
      settings.dir += "-shard" + std::to_string(shard->index) + "of" + std::to_string(shard->count);
  }
  // One writer per folder: a second sweep (or --resume) into DIR while this one runs is refused.
  const FolderLock lock(settings.dir);
  settings.jobs = options.jobs;
  settings.resume = options.resume;
  settings.shard = shard;
  settings.stop = &stop_requested;
  std::optional<std::string> save_runs;
  if (options.save_runs) save_runs = (fs::path(settings.dir) / "runs").string();

  const SweepRunner runner = scenario_runner(scenario_file, save_runs);  // reads the file once
  ProgressBar bar("sweep", options.quiet);
  settings.progress = [&bar](const SweepProgress& progress) {
    const double total = static_cast<double>(std::max<std::size_t>(progress.total, 1));
    bar.count_from(static_cast<double>(progress.resumed) / total);  // earlier runs set no pace
    bar.update(progress.total ? static_cast<double>(progress.done) / total : 1.0,
               std::to_string(progress.done) + "/" + std::to_string(progress.total) + " runs, " +
                   std::to_string(progress.failed) + " failed");
  };
  // A whole plan's plots are drawn at the end: their font and GL context are made on this
  // thread while the workers run (see SweepPlotter), not after the last run.
  const bool whole_plan = !(shard && shard->count > 1);
  SweepPlotter plotter;
  if (whole_plan) settings.while_running = [&] { plotter.prepare(plan, options.plots); };
  SweepOutcome outcome;
  {
    const StopSignals signals;
    outcome = run_sweep(plan, settings, runner);
  }
  bar.finish();

  const auto rows = read_sweep_rows(settings.dir, plan);
  const SweepSummary summary = summarize_sweep(plan, rows);
  write_file_atomically((fs::path(settings.dir) / "sweep_summary.csv").string(),
                        sweep_summary_csv(summary));
  // Sweep plots (DIR/plot_<metric>.png) of a whole, finished plan: a shard's plots would miss
  // the other shards' cells (--merge draws them), an interrupted sweep's its unfinished ones.
  std::vector<std::string> plot_files;
  if (!whole_plan) {
    if (!options.quiet) std::cerr << "sweep: no plots for a shard; --merge draws them\n";
  } else if (!outcome.interrupted) {
    const auto plots =
        plotter.write(settings.dir, plan, summary, options.plots, plot_threads(options));
    if (!plots.skipped.empty()) std::cerr << "sweep: " << plots.skipped << '\n';
    plot_files = plots.written;
  }

  const auto& progress = outcome.progress;
  const std::string results = (fs::path(settings.dir) / "results.csv").string();
  if (outcome.interrupted)
    throw Interrupted(stop_signal == SIGTERM ? SIGTERM : SIGINT,
                      "sweep: interrupted after " + std::to_string(progress.done) + " of " +
                          std::to_string(progress.total) + " runs; finished rows are in " +
                          results + ". Resume with:\n  " + resume_command(options, settings.dir));
  if (!options.quiet) print_pass_fractions(summary);
  if (!options.quiet)
    std::cerr << "sweep: " << progress.total << " runs (" << progress.failed << " failed, "
              << progress.resumed << " resumed) in "
              << std::lround(progress.elapsed_seconds * 10) / 10.0 << " s -> " << results
              << plot_list(plot_files) << '\n';
}

}  // namespace

void setup_sweep(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  auto* command = app.add_subcommand("sweep",
                                     "Run a grid of --param values x seeds on all cores into "
                                     "DIR/results.csv (see docs/sweeps.md)");
  command->add_option("scenario", options->scenario, "Scenario file or shipped name (paper/fig3)");
  command
      ->add_option("--param", options->params,
                   "key.path=SPEC to sweep; SPEC is a,b,c or lo:hi:step (inclusive); repeatable")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  command->add_option("--set", options->sets, "key.path=value applied to every run; repeatable")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  command->add_option("--seeds", options->seeds,
                      "Seeds per grid point: scenario seed S gives seeds S, S+1, ..., S+N-1");
  command->add_option("-j,--jobs", options->jobs, "Worker threads (default: all cores)");
  command->add_option("-o,--output", options->output,
                      "Output folder (default out/sweep-<scenario name>[-shard<I>of<N>])");
  command->add_flag("--resume", options->resume,
                    "Keep DIR's finished rows and run only the missing runs");
  command->add_option("--shard", options->shard,
                      "I/N: run the runs with index % N == I-1 (I in 1..N)");
  command->add_flag("--save-runs", options->save_runs,
                    "Keep each run's outputs in DIR/runs/<run id>/");
  command->add_flag("-q,--quiet", options->quiet, "No progress bar or summary line");
  command->add_flag("--allow-large", options->allow_large, kAllowLargeHelp);
  command
      ->add_option("--plot", options->plots,
                   "Metric to plot over the grid (default formation_error, convergence_time)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  command->add_option("--merge", options->merge, "Join these shard folders into -o OUT")
      ->take_all();
  command->callback([options] { run_sweep_command(*options); });
}

}  // namespace swarmbox::app
