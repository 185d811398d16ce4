#include "sim/sweep/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "sim/base/atomic_file.hpp"
#include "sim/base/errors.hpp"
#include "sim/sweep/sweep_summary.hpp"

namespace swarmbox {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string results_path(const std::string& dir) {
  return (fs::path(dir) / "results.csv").string();
}
std::string manifest_path(const std::string& dir) {
  return (fs::path(dir) / "sweep.json").string();
}

std::string shard_text(const std::optional<Shard>& shard) {
  return shard ? std::to_string(shard->index) + "/" + std::to_string(shard->count) : "none";
}

std::string joined_messages(const InputError& error) {
  std::string text;
  for (const auto& message : error.messages()) text += (text.empty() ? "" : "; ") + message;
  return text.empty() ? std::string(error.what()) : text;
}

void sort_by_plan_order(std::vector<ResultRow>& rows, const SweepPlan& plan) {
  std::map<std::string, std::size_t> index;
  for (const auto& run : plan.runs) index[run.id] = run.index;
  std::sort(rows.begin(), rows.end(), [&](const ResultRow& a, const ResultRow& b) {
    return index.at(a.run_id) < index.at(b.run_id);
  });
}

}  // namespace

SweepOutcome run_sweep(const SweepPlan& plan, const SweepSettings& settings,
                       const SweepRunner& runner) {
  const std::string results = results_path(settings.dir);
  const std::string manifest = manifest_path(settings.dir);

  // 1. Check DIR before writing anything.
  std::vector<ResultRow> kept;
  if (!settings.resume && fs::exists(results))
    throw InputError(settings.dir + ": already holds a sweep's results.csv; pass --resume to " +
                     "finish that sweep, or choose another -o folder");
  if (settings.resume && fs::exists(manifest)) {
    const auto existing = read_sweep_manifest(manifest);
    if (existing.hash != plan.hash)
      throw InputError(manifest + ": holds a different sweep (plan " + existing.hash +
                       ", this command's " + plan.hash +
                       "); resume with the same scenario, --set, --param and --seeds");
    if (existing.shard != settings.shard)
      throw InputError(manifest + ": was shard " + shard_text(existing.shard) +
                       ", this command is shard " + shard_text(settings.shard));
  }
  if (settings.resume && fs::exists(results)) kept = read_results(results, plan);

  // 2. Write the plan, and results.csv with the kept rows only (drops a torn last line).
  create_output_folder(settings.dir);
  write_file_atomically(manifest, sweep_json(plan, settings.shard));
  write_results(results, plan, kept);

  std::set<std::string> done_ids;
  for (const auto& row : kept) done_ids.insert(row.run_id);
  std::vector<const PlannedRun*> pending;
  SweepProgress progress;
  for (const auto& run : plan.runs) {
    if (settings.shard && !in_shard(run, *settings.shard)) continue;
    ++progress.total;
    if (done_ids.count(run.id)) {
      ++progress.done;
      ++progress.resumed;
    } else {
      pending.push_back(&run);
    }
  }
  for (const auto& row : kept)
    if (!row.ok) ++progress.failed;

  // 3. Run the pending runs on the workers; one mutex guards the file and the counters.
  AppendFile out(results);
  const std::atomic<bool> never{false};
  const std::atomic<bool>& stop = settings.stop ? *settings.stop : never;
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> fatal_stop{false};
  std::exception_ptr fatal;
  const auto start = Clock::now();
  auto report = [&] {
    progress.elapsed_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (settings.progress) settings.progress(progress);
  };
  report();

  auto worker = [&] {
    while (!stop.load() && !fatal_stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= pending.size()) return;
      const PlannedRun& run = *pending[i];
      const auto run_start = Clock::now();
      std::optional<ResultRow> row;
      auto seconds = [&] {
        return std::chrono::duration<double>(Clock::now() - run_start).count();
      };
      try {
        const Metrics metrics = runner(run, stop);
        row = ok_row(run, metrics, seconds());
      } catch (const InputError& error) {
        if (!stop.load()) row = error_row(run, joined_messages(error), seconds());
      } catch (const RuntimeFailure& error) {
        // A run cancelled by `stop` leaves no row, so --resume runs it again.
        if (!stop.load()) row = error_row(run, error.what(), seconds());
      } catch (const std::exception& error) {
        if (!stop.load())
          row = error_row(run, std::string("internal error: ") + error.what(), seconds());
      }
      if (!row) continue;
      std::lock_guard lock(mutex);
      try {
        out.append(result_record(*row) + '\n');
      } catch (...) {
        if (!fatal) fatal = std::current_exception();
        fatal_stop = true;
        return;
      }
      ++progress.done;
      if (!row->ok) ++progress.failed;
      report();
    }
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs =
      std::min<std::size_t>(settings.jobs > 0 ? static_cast<std::size_t>(settings.jobs) : hardware,
                            std::max<std::size_t>(1, pending.size()));
  std::vector<std::thread> workers;
  for (std::size_t j = 0; j < jobs; ++j) workers.emplace_back(worker);
  std::exception_ptr while_running_error;
  if (settings.while_running) {
    try {
      settings.while_running();
    } catch (...) {
      while_running_error = std::current_exception();
    }
  }
  for (auto& thread : workers) thread.join();
  if (fatal) std::rethrow_exception(fatal);
  if (while_running_error) std::rethrow_exception(while_running_error);

  SweepOutcome outcome;
  progress.elapsed_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  outcome.progress = progress;
  outcome.interrupted = progress.done < progress.total;
  return outcome;
}

std::vector<ResultRow> read_sweep_rows(const std::string& dir, const SweepPlan& plan) {
  auto rows = read_results(results_path(dir), plan);
  sort_by_plan_order(rows, plan);
  return rows;
}

MergeOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) throw InputError("--merge: give at least one sweep folder");
  std::vector<std::string> problems;
  std::optional<SweepPlan> plan;
  std::string first_dir;
  for (const auto& dir : dirs) {
    if (fs::exists(out) && fs::exists(dir) && fs::equivalent(dir, out))
      throw InputError("--merge " + dir + ": -o must be a new folder, not one of the shards");
    const auto manifest = read_sweep_manifest(manifest_path(dir));
    if (!plan) {
      plan = make_sweep_plan(manifest.request);
      first_dir = dir;
      if (plan->hash != manifest.hash)
        throw InputError(manifest_path(dir) + ": plan_hash " + manifest.hash +
                         " does not match its own plan (" + plan->hash + "); the file was edited");
    } else if (manifest.hash != plan->hash) {
      problems.push_back(manifest_path(dir) + ": a different sweep than " +
                         manifest_path(first_dir) + " (plan " + manifest.hash + " vs " +
                         plan->hash + ")");
    }
  }
  if (!problems.empty()) throw InputError(problems);
  if (fs::exists(results_path(out)))
    throw InputError(out + ": already holds a results.csv; merge into a new folder");

  std::vector<ResultRow> rows;
  std::map<std::string, std::string> folder_of;
  for (const auto& dir : dirs) {
    if (!fs::exists(results_path(dir))) continue;  // a shard that wrote nothing yet
    for (auto& row : read_results(results_path(dir), *plan)) {
      const auto [it, fresh] = folder_of.emplace(row.run_id, dir);
      if (!fresh) {
        problems.push_back("run " + row.run_id + " is in both " + it->second + " and " + dir);
        continue;
      }
      rows.push_back(std::move(row));
    }
  }
  if (!problems.empty()) throw InputError(problems);
  sort_by_plan_order(rows, *plan);

  create_output_folder(out);
  write_file_atomically(manifest_path(out), sweep_json(*plan, std::nullopt));
  write_results(results_path(out), *plan, rows);
  write_file_atomically((fs::path(out) / "sweep_summary.csv").string(),
                        sweep_summary_csv(summarize_sweep(*plan, rows)));
  MergeOutcome outcome;
  outcome.rows = rows.size();
  outcome.planned = plan->runs.size();
  for (const auto& run : plan->runs)
    if (!folder_of.count(run.id)) outcome.missing.push_back(run.id);
  return outcome;
}

}  // namespace swarmbox
