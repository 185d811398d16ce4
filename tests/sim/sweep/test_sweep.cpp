// Sweep plan, results.csv, resume, shards and merge, with a fake runner (no simulation): the
// metrics are a pure function of the run's overrides, so equal plans must give equal rows.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "sim/base/csv.hpp"
#include "sim/base/errors.hpp"
#include "sim/sweep/sweep.hpp"
#include "sim/sweep/sweep_summary.hpp"

namespace fs = std::filesystem;
using namespace swarmbox;

namespace {

using Strings = std::vector<std::string>;

std::string value_of(const PlannedRun& run, const std::string& path) {
  for (const auto& override_ : run.overrides)
    if (override_.path == path) return override_.value;
  return "";
}

/// formation_error = c * u_d + seed / 1000; c < 0 is invalid input; convergence is null above
/// u_d 0.6. Counts its calls per run id.
struct FakeRunner {
  std::mutex mutex;
  std::map<std::string, int> calls;

  SweepRunner runner() {
    return [this](const PlannedRun& run, const std::atomic<bool>&) {
      {
        std::lock_guard lock(mutex);
        ++calls[run.id];
      }
      const double c = std::stod(value_of(run, "controller.c"));
      const double u_d = std::stod(value_of(run, "controller.u_d"));
      if (c < 0)
        throw InputError("--set controller.c=" + value_of(run, "controller.c") + ": must be > 0");
      Metrics metrics;
      metrics.formation_error = c * u_d + static_cast<double>(run.seed) / 1000.0;
      metrics.converged = u_d <= 0.6;
      if (metrics.converged) metrics.convergence_time = 10.0 * c;
      metrics.robot_contacts = static_cast<std::int64_t>(run.seed);
      return metrics;
    };
  }
};

SweepRequest fig3_request(const std::string& c_spec = "4,8") {
  SweepRequest request;
  request.scenario = "paper/fig3";
  request.sets = {{"physics", "kinematic"}};
  request.params = {parse_param("controller.c=" + c_spec),
                    parse_param("controller.u_d=0.25:0.75:0.25")};
  request.seeds = 2;
  request.base_seed = 1;
  return request;
}

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("swarmbox_sweep_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Rows as comparable text without the wall-clock column, sorted by run id.
Strings comparable(std::vector<ResultRow> rows) {
  Strings lines;
  for (auto& row : rows) {
    row.wall_seconds.clear();
    lines.push_back(result_record(row));
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

SweepSettings settings_for(const std::string& dir, int jobs = 1) {
  SweepSettings settings;
  settings.dir = dir;
  settings.jobs = jobs;
  return settings;
}

}  // namespace

TEST(SweepSpec, ListKeepsAnyStringsInOrder) {
  EXPECT_EQ(expand_param_values("box2d,kinematic", "x"), (Strings{"box2d", "kinematic"}));
  EXPECT_EQ(expand_param_values("8,4,45deg", "x"), (Strings{"8", "4", "45deg"}));
  EXPECT_EQ(expand_param_values("formation", "x"), (Strings{"formation"}));
}

TEST(SweepSpec, RangeIsInclusiveAndPrintsShortestDecimals) {
  EXPECT_EQ(expand_param_values("0.1:0.3:0.1", "x"), (Strings{"0.1", "0.2", "0.3"}));
  EXPECT_EQ(expand_param_values("0.25:0.75:0.25", "x"), (Strings{"0.25", "0.5", "0.75"}));
  EXPECT_EQ(expand_param_values("0:1:0.1", "x").size(), 11u);
  EXPECT_EQ(expand_param_values("0:1:0.1", "x")[7], "0.7");
  EXPECT_EQ(expand_param_values("5:1:-2", "x"), (Strings{"5", "3", "1"}));
  EXPECT_EQ(expand_param_values("2:2:1", "x"), (Strings{"2"}));
  EXPECT_EQ(expand_param_values("-0.3:0.3:0.3", "x"), (Strings{"-0.3", "0", "0.3"}));
  EXPECT_EQ(expand_param_values("1e-3:3e-3:1e-3", "x"), (Strings{"0.001", "0.002", "0.003"}));
}

TEST(SweepSpec, BadSpecsSayWhatIsWrong) {
  auto message = [](const std::string& spec) {
    try {
      expand_param_values(spec, "--param k=" + spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("1:2").find("three numbers"), std::string::npos);
  EXPECT_NE(message("a:2:1").find("lo of range"), std::string::npos);
  EXPECT_NE(message("0:1:0").find("must not be 0"), std::string::npos);
  EXPECT_NE(message("0:1:0.4").find("not a whole number of steps"), std::string::npos);
  EXPECT_NE(message("1:0:1").find("wrong sign"), std::string::npos);
  EXPECT_NE(message("a,,b").find("value 2"), std::string::npos);
  EXPECT_NE(message("4,4").find("listed twice"), std::string::npos);
  EXPECT_NE(message("").find("no values"), std::string::npos);
  EXPECT_NE(message("0:1:0.4").find("--param k=0:1:0.4"), std::string::npos);
}

TEST(SweepSpec, ParamAndShardParsing) {
  const auto param = parse_param("robots.generate.count=10,20");
  EXPECT_EQ(param.path, "robots.generate.count");
  EXPECT_EQ(param.values, (Strings{"10", "20"}));
  EXPECT_THROW(parse_param("controller.c"), InputError);
  EXPECT_THROW(parse_param("=1,2"), InputError);

  EXPECT_EQ(parse_shard("2/3"), (Shard{2, 3}));
  EXPECT_EQ(parse_shard("1/1"), (Shard{1, 1}));
  for (const char* bad : {"0/3", "4/3", "a/b", "3", "1/0", "-1/2", "1/2/3"})
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
}

TEST(SweepPlan, CartesianProductTimesSeedsWithStableIds) {
  const auto plan = make_sweep_plan(fig3_request());
  ASSERT_EQ(plan.runs.size(), 12u);
  EXPECT_EQ(plan.runs.front().id, "r0000");
  EXPECT_EQ(plan.runs.back().id, "r0011");
  // First key slowest, seeds innermost.
  EXPECT_EQ(plan.runs[0].values, (Strings{"4", "0.25"}));
  EXPECT_EQ(plan.runs[1].values, (Strings{"4", "0.25"}));
  EXPECT_EQ(plan.runs[2].values, (Strings{"4", "0.5"}));
  EXPECT_EQ(plan.runs[6].values, (Strings{"8", "0.25"}));
  EXPECT_EQ(plan.runs[11].values, (Strings{"8", "0.75"}));
  EXPECT_EQ(plan.runs[0].seed, 1u);
  EXPECT_EQ(plan.runs[1].seed, 2u);
  Strings overrides;
  for (const auto& override_ : plan.runs[3].overrides)
    overrides.push_back(override_text(override_));
  EXPECT_EQ(overrides,
            (Strings{"physics=kinematic", "controller.c=4", "controller.u_d=0.5", "seed=2"}));

  const auto again = make_sweep_plan(fig3_request());
  EXPECT_EQ(again.hash, plan.hash);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) EXPECT_EQ(again.runs[i].id, plan.runs[i].id);
  EXPECT_NE(make_sweep_plan(fig3_request("4,9")).hash, plan.hash);
  auto other_seed = fig3_request();
  other_seed.base_seed = 7;
  EXPECT_NE(make_sweep_plan(other_seed).hash, plan.hash);
}

TEST(SweepPlan, IdsWidenForLargePlansAndSeedsOnlyPlansWork) {
  SweepRequest request;
  request.scenario = "s.yaml";
  request.params = {parse_param("controller.c=1:12000:1")};
  const auto plan = make_sweep_plan(request);
  EXPECT_EQ(plan.runs.front().id, "r00000");
  EXPECT_EQ(plan.runs.back().id, "r11999");

  SweepRequest seeds_only;
  seeds_only.scenario = "s.yaml";
  seeds_only.seeds = 3;
  seeds_only.base_seed = 41;
  const auto seeds_plan = make_sweep_plan(seeds_only);
  ASSERT_EQ(seeds_plan.runs.size(), 3u);
  EXPECT_EQ(seeds_plan.runs[2].seed, 43u);
}

TEST(SweepPlan, RejectsSeedSweepsDuplicatesAndConflicts) {
  auto request = fig3_request();
  request.params.push_back(parse_param("seed=1,2"));
  EXPECT_THROW(make_sweep_plan(request), InputError);
  request = fig3_request();
  request.params.push_back(parse_param("controller.c=1,2"));
  EXPECT_THROW(make_sweep_plan(request), InputError);
  request = fig3_request();
  request.sets.push_back({"controller.u_d", "1"});
  EXPECT_THROW(make_sweep_plan(request), InputError);
  request = fig3_request();
  request.seeds = 0;
  EXPECT_THROW(make_sweep_plan(request), InputError);
}

TEST(SweepPlan, ReplayCommandAndManifestRoundTrip) {
  auto request = fig3_request();
  request.sets.push_back({"name", "my run"});
  const auto plan = make_sweep_plan(request);
  EXPECT_EQ(
      replay_command(plan, plan.runs[3]),
      "swarmbox run paper/fig3 --set physics=kinematic --set 'name=my run' --set controller.c=4 "
      "--set controller.u_d=0.5 --set seed=2");
  TempDir temp;
  fs::create_directories(temp / "");
  std::ofstream(temp / "sweep.json") << sweep_json(plan, Shard{2, 3});
  const auto manifest = read_sweep_manifest(temp / "sweep.json");
  EXPECT_EQ(manifest.hash, plan.hash);
  EXPECT_EQ(make_sweep_plan(manifest.request).hash, plan.hash);
  ASSERT_TRUE(manifest.shard.has_value());
  EXPECT_EQ(*manifest.shard, (Shard{2, 3}));
  const std::string json = read_file(temp / "sweep.json");
  EXPECT_NE(json.find("\"id\": \"r0003\", \"seed\": 2"), std::string::npos);
  EXPECT_NE(json.find(overrides_hash(plan.runs[3].overrides)), std::string::npos);
  EXPECT_THROW(read_sweep_manifest(temp / "missing.json"), InputError);
}

TEST(SweepCsv, QuotesAndReadsBackAwkwardFields) {
  const Strings fields{"plain", "a,b", "say \"hi\"", "two\nlines", ""};
  std::istringstream in(csv_record(fields) + "\n" + csv_record({"x", "y"}) + "\n" +
                        "torn,\"unfinished");
  EXPECT_EQ(read_csv_record(in), fields);
  EXPECT_EQ(read_csv_record(in), (Strings{"x", "y"}));
  EXPECT_EQ(read_csv_record(in), std::nullopt);  // the torn last line is not a record
  std::istringstream no_newline("a,b");
  EXPECT_EQ(read_csv_record(no_newline), std::nullopt);
}

TEST(SweepRun, GivesOneOkRowPerRunWithSweptColumns) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner fake;
  const auto outcome = run_sweep(plan, settings_for(temp / "out", 2), fake.runner());
  EXPECT_FALSE(outcome.interrupted);
  EXPECT_EQ(outcome.progress.done, 12u);
  EXPECT_EQ(outcome.progress.failed, 0u);

  std::ifstream in(temp / "out/results.csv");
  const auto header = read_csv_record(in);
  ASSERT_TRUE(header);
  Strings expected{"run_id", "controller.c", "controller.u_d", "seed"};
  for (const auto& field : metric_fields(Metrics{})) expected.push_back(field.name);
  for (const char* name : {"min_clearance", "wall_seconds", "status", "error"})
    expected.emplace_back(name);
  EXPECT_EQ(*header, expected);

  const auto rows = read_sweep_rows(temp / "out", plan);
  ASSERT_EQ(rows.size(), 12u);
  std::set<Strings> points;
  for (const auto& row : rows) {
    EXPECT_TRUE(row.ok) << row.error;
    points.insert(row.values);
  }
  EXPECT_EQ(points.size(), 6u);
  EXPECT_EQ(rows[2].run_id, "r0002");
  EXPECT_EQ(rows[2].values, (Strings{"4", "0.5"}));
  EXPECT_EQ(rows[2].metrics[0], "2.001");  // formation_error = 4 * 0.5 + 1/1000
  EXPECT_EQ(rows[2].metrics[2], "1");      // converged
  EXPECT_EQ(rows[5].metrics[3], "");       // convergence_time null at u_d = 0.75
  EXPECT_TRUE(fs::exists(temp / "out/sweep.json"));
}

TEST(SweepRun, JobsDoNotChangeResults) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner one, two;
  run_sweep(plan, settings_for(temp / "j1", 1), one.runner());
  run_sweep(plan, settings_for(temp / "j2", 2), two.runner());
  EXPECT_EQ(comparable(read_sweep_rows(temp / "j1", plan)),
            comparable(read_sweep_rows(temp / "j2", plan)));
}

TEST(SweepRun, WhileRunningIsCalledOnceOnTheCallingThreadAsTheWorkersRun) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner fake;
  auto settings = settings_for(temp / "out", 2);
  int calls = 0;
  std::thread::id called_on;
  settings.while_running = [&] {
    ++calls;
    called_on = std::this_thread::get_id();
  };
  const auto outcome = run_sweep(plan, settings, fake.runner());
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(called_on, std::this_thread::get_id());
  EXPECT_EQ(outcome.progress.done, 12u);

  // Its exception comes out once the rows are written, not as std::terminate.
  auto failing = settings_for(temp / "failing", 2);
  failing.while_running = [] { throw std::runtime_error("no GL"); };
  EXPECT_THROW(run_sweep(plan, failing, fake.runner()), std::runtime_error);
  EXPECT_EQ(read_sweep_rows(temp / "failing", plan).size(), 12u);
}

TEST(SweepRun, InvalidValueGivesErrorRowsAndTheSweepGoesOn) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request("-1,4"));
  FakeRunner fake;
  const auto outcome = run_sweep(plan, settings_for(temp / "out", 2), fake.runner());
  EXPECT_EQ(outcome.progress.failed, 6u);
  for (const auto& row : read_sweep_rows(temp / "out", plan)) {
    if (row.values[0] == "-1") {
      EXPECT_FALSE(row.ok);
      EXPECT_EQ(row.error, "--set controller.c=-1: must be > 0");
      EXPECT_EQ(row.metrics[0], "");
    } else {
      EXPECT_TRUE(row.ok);
    }
  }
}

TEST(SweepRun, RefusesAFolderWithResultsUnlessResumingTheSamePlan) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner fake;
  run_sweep(plan, settings_for(temp / "out"), fake.runner());
  EXPECT_THROW(run_sweep(plan, settings_for(temp / "out"), fake.runner()), InputError);
  auto resume = settings_for(temp / "out");
  resume.resume = true;
  EXPECT_THROW(run_sweep(make_sweep_plan(fig3_request("4,9")), resume, fake.runner()), InputError);
  resume.shard = Shard{1, 2};
  EXPECT_THROW(run_sweep(plan, resume, fake.runner()), InputError);
}

TEST(SweepRun, ResumeRestoresExactlyTheFullSet) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner full_runner;
  run_sweep(plan, settings_for(temp / "full"), full_runner.runner());
  const auto full = comparable(read_sweep_rows(temp / "full", plan));

  // Keep the header and 5 rows, then a torn half line, as a killed sweep leaves it.
  FakeRunner first;
  run_sweep(plan, settings_for(temp / "out"), first.runner());
  std::istringstream text(read_file(temp / "out/results.csv"));
  std::string kept, line;
  for (int i = 0; i < 6 && std::getline(text, line); ++i) kept += line + "\n";
  std::getline(text, line);
  kept += line.substr(0, line.size() / 2);
  std::ofstream(temp / "out/results.csv", std::ios::trunc) << kept;

  FakeRunner second;
  auto resume = settings_for(temp / "out", 2);
  resume.resume = true;
  const auto outcome = run_sweep(plan, resume, second.runner());
  EXPECT_EQ(outcome.progress.resumed, 5u);
  EXPECT_EQ(second.calls.size(), 7u);
  for (const auto& [id, calls] : second.calls) EXPECT_EQ(calls, 1) << id;
  EXPECT_EQ(comparable(read_sweep_rows(temp / "out", plan)), full);

  // Resuming a finished sweep runs nothing and duplicates nothing.
  FakeRunner third;
  run_sweep(plan, resume, third.runner());
  EXPECT_TRUE(third.calls.empty());
  EXPECT_EQ(comparable(read_sweep_rows(temp / "out", plan)), full);
}

TEST(SweepRun, StopKeepsFinishedRowsAndCancelledRunsLeaveNone) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  std::atomic<bool> stop{false};
  std::atomic<int> started{0};
  // The fifth run plays Ctrl-C: it raises stop, then ends as a cancelled run does.
  SweepRunner runner = [&](const PlannedRun& run, const std::atomic<bool>& cancel) -> Metrics {
    if (++started == 5) {
      stop = true;
      while (!cancel.load()) std::this_thread::yield();
      throw RuntimeFailure("cancelled");
    }
    Metrics metrics;
    metrics.formation_error = static_cast<double>(run.index);
    return metrics;
  };
  auto settings = settings_for(temp / "out", 1);
  settings.stop = &stop;
  const auto outcome = run_sweep(plan, settings, runner);
  EXPECT_TRUE(outcome.interrupted);
  const auto rows = read_sweep_rows(temp / "out", plan);
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) EXPECT_TRUE(row.ok);
  EXPECT_EQ(started.load(), 5);  // nothing dispatched after stop

  FakeRunner fake;
  settings.stop = nullptr;
  settings.resume = true;
  run_sweep(plan, settings, fake.runner());
  EXPECT_EQ(fake.calls.size(), 8u);
  EXPECT_EQ(read_sweep_rows(temp / "out", plan).size(), 12u);
}

TEST(SweepShard, ShardsPartitionThePlanAndMergeJoinsThem) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner full_runner, a, b;
  run_sweep(plan, settings_for(temp / "full"), full_runner.runner());
  auto shard1 = settings_for(temp / "s1");
  shard1.shard = Shard{1, 2};
  auto shard2 = settings_for(temp / "s2");
  shard2.shard = Shard{2, 2};
  EXPECT_EQ(run_sweep(plan, shard1, a.runner()).progress.total, 6u);
  run_sweep(plan, shard2, b.runner());
  std::set<std::string> ids_a, ids_b;
  for (const auto& [id, n] : a.calls) ids_a.insert(id);
  for (const auto& [id, n] : b.calls) ids_b.insert(id);
  EXPECT_EQ(ids_a.size(), 6u);
  EXPECT_EQ(ids_b.size(), 6u);
  std::set<std::string> both;
  std::set_intersection(ids_a.begin(), ids_a.end(), ids_b.begin(), ids_b.end(),
                        std::inserter(both, both.begin()));
  EXPECT_TRUE(both.empty());

  const auto merged = merge_sweeps({temp / "s2", temp / "s1"}, temp / "merged");
  EXPECT_EQ(merged.rows, 12u);
  EXPECT_TRUE(merged.missing.empty());
  const auto rows = read_sweep_rows(temp / "merged", plan);
  EXPECT_EQ(comparable(rows), comparable(read_sweep_rows(temp / "full", plan)));
  // Written sorted by run id.
  std::istringstream text(read_file(temp / "merged/results.csv"));
  std::string line, previous;
  std::getline(text, line);
  while (std::getline(text, line)) {
    EXPECT_LT(previous, line);
    previous = line;
  }
  EXPECT_TRUE(fs::exists(temp / "merged/sweep_summary.csv"));

  const auto partial = merge_sweeps({temp / "s1"}, temp / "partial");
  EXPECT_EQ(partial.missing.size(), 6u);
}

TEST(SweepShard, MergeRejectsDuplicatesAndDifferentPlans) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner fake;
  auto shard1 = settings_for(temp / "s1");
  shard1.shard = Shard{1, 2};
  run_sweep(plan, shard1, fake.runner());
  run_sweep(plan, settings_for(temp / "full"), fake.runner());
  run_sweep(make_sweep_plan(fig3_request("4,9")), settings_for(temp / "other"), fake.runner());
  EXPECT_THROW(merge_sweeps({temp / "s1", temp / "full"}, temp / "m1"), InputError);
  EXPECT_THROW(merge_sweeps({temp / "s1", temp / "other"}, temp / "m2"), InputError);
  EXPECT_THROW(merge_sweeps({temp / "s1"}, temp / "full"), InputError);  // OUT has results
  EXPECT_FALSE(fs::exists(temp / "m1"));
}

/// The message of the InputError `action` throws ("" if none).
template <class Action>
std::string input_error_of(Action&& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(SweepShard, MergeRefusesADamagedShardInsteadOfReadingItAsMissingRows) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner fake;
  auto shard1 = settings_for(temp / "s1");
  shard1.shard = Shard{1, 2};
  run_sweep(plan, shard1, fake.runner());
  const std::string results = temp / "s1/results.csv";
  const std::string good = read_file(results);
  auto damaged = [&](const std::string& text, const std::string& out) {
    std::ofstream(results, std::ios::binary | std::ios::trunc) << text;
    return input_error_of([&] { merge_sweeps({temp / "s1"}, temp / out); });
  };
  // One unbalanced quote swallowed every row after it: "5 runs have no row yet", exit 0.
  std::string quote = good;
  quote.insert(quote.find('\n', quote.find('\n') + 1) + 1 + 3, "\"");
  EXPECT_NE(damaged(quote, "m_quote").find("never closed"), std::string::npos);
  // A 0-byte results.csv read as a shard with no rows.
  EXPECT_NE(damaged("", "m_empty").find(":1: no whole header line"), std::string::npos);
  // A nan metric copied into the merged results.
  std::string nan = good;
  const auto second_line = nan.find('\n') + 1;
  const auto row_end = nan.find('\n', second_line);
  std::string row = nan.substr(second_line, row_end - second_line);
  const auto fourth_comma = [&] {
    std::size_t at = 0;
    for (int k = 0; k < 4; ++k) at = row.find(',', at) + 1;
    return at;
  }();
  row.replace(fourth_comma, row.find(',', fourth_comma) - fourth_comma, "nan");
  nan.replace(second_line, row_end - second_line, row);
  EXPECT_NE(damaged(nan, "m_nan")
                .find(": formation_error: expected a finite number or nothing, "
                      "got \"nan\""),
            std::string::npos)
      << row;
  for (const char* out : {"m_quote", "m_empty", "m_nan"}) EXPECT_FALSE(fs::exists(temp / out));
  // The undamaged file still merges, and a torn last row (a run cut off) is still no row.
  std::ofstream(results, std::ios::binary | std::ios::trunc) << good << "r00";
  EXPECT_EQ(merge_sweeps({temp / "s1"}, temp / "m_good").rows, 6u);
}

TEST(SweepSummary, AveragesEachGridPointOverSeeds) {
  TempDir temp;
  const auto plan = make_sweep_plan(fig3_request());
  FakeRunner fake;
  run_sweep(plan, settings_for(temp / "out"), fake.runner());
  const auto summary = summarize_sweep(plan, read_sweep_rows(temp / "out", plan));
  ASSERT_EQ(summary.points.size(), 6u);
  const auto& point = summary.points[2];  // c = 4, u_d = 0.75, seeds 1 and 2
  EXPECT_EQ(point.values, (Strings{"4", "0.75"}));
  EXPECT_EQ(point.runs, 2u);
  const auto error = point.metrics[*metric_index("formation_error")];
  EXPECT_EQ(error.count, 2u);
  EXPECT_DOUBLE_EQ(error.mean, 3.0015);
  EXPECT_DOUBLE_EQ(error.min, 3.001);
  EXPECT_DOUBLE_EQ(error.max, 3.002);
  EXPECT_EQ(point.metrics[*metric_index("convergence_time")].count, 0u);
  EXPECT_EQ(sweep_plot_kind(plan), SweepPlotKind::heatmap);
  auto physics = fig3_request();
  physics.sets.clear();
  physics.params = {parse_param("physics=box2d,kinematic")};
  EXPECT_EQ(sweep_plot_kind(make_sweep_plan(physics)), SweepPlotKind::none);
  const auto csv = sweep_summary_csv(summary);
  EXPECT_EQ(csv.rfind("controller.c,controller.u_d,runs,failed,converged_fraction,"
                      "contact_free_fraction,passed_fraction,formation_error_count,"
                      "formation_error_mean,",
                      0),
            0u)
      << csv.substr(0, csv.find('\n'));
  EXPECT_FALSE(metric_index("no_such_metric").has_value());
}

TEST(SweepSummary, PassFractionsCountConvergedAndContactFreeOkRunsPerPoint) {
  SweepRequest request;
  request.scenario = "paper/fig3";
  request.params = {parse_param("controller.u_d=0.25,0.5,0.75")};
  request.seeds = 4;
  const auto plan = make_sweep_plan(request);
  ASSERT_EQ(plan.runs.size(), 12u);
  // Point 0.25: seeds converged, converged, not, converged (with a robot contact) -> of 4 ok runs
  // 3 converged, 3 contact-free, 2 passed. Point 0.5: one error row, then converged and
  // contact-free, converged but touching an obstacle, contact-free but not converged -> of 3 ok
  // runs 2, 2, 1. Point 0.75: every run an error -> no fractions.
  struct Spec {
    bool error;
    bool converged;
    std::int64_t robot_contacts;
    std::int64_t obstacle_contacts;
  };
  const Spec specs[12] = {{false, true, 0, 0}, {false, true, 0, 0},  {false, false, 0, 0},
                          {false, true, 2, 0}, {true, false, 0, 0},  {false, true, 0, 0},
                          {false, true, 0, 3}, {false, false, 0, 0}, {true, false, 0, 0},
                          {true, false, 0, 0}, {true, false, 0, 0},  {true, false, 0, 0}};
  std::vector<ResultRow> rows;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (specs[i].error) {
      rows.push_back(error_row(plan.runs[i], "broken", 0.0));
      continue;
    }
    Metrics metrics;
    metrics.converged = specs[i].converged;
    metrics.robot_contacts = specs[i].robot_contacts;
    metrics.obstacle_contacts = specs[i].obstacle_contacts;
    rows.push_back(ok_row(plan.runs[i], metrics, 0.0));
  }
  // Rows arrive in finish order: the summary must not care.
  std::reverse(rows.begin(), rows.end());
  const auto summary = summarize_sweep(plan, rows);
  ASSERT_EQ(summary.points.size(), 3u);
  const auto& first = summary.points[0];
  EXPECT_EQ(first.ok(), 4u);
  EXPECT_EQ(first.converged, 3u);
  EXPECT_EQ(first.contact_free, 3u);
  EXPECT_EQ(first.passed, 2u);
  EXPECT_DOUBLE_EQ(*first.fraction(first.passed), 0.5);
  const auto& second = summary.points[1];
  EXPECT_EQ(second.ok(), 3u);
  EXPECT_EQ(second.converged, 2u);
  EXPECT_EQ(second.contact_free, 2u);
  EXPECT_EQ(second.passed, 1u);
  const auto& third = summary.points[2];
  EXPECT_EQ(third.ok(), 0u);
  EXPECT_FALSE(third.fraction(third.passed).has_value());

  std::istringstream csv(sweep_summary_csv(summary));
  const auto header = read_csv_record(csv);
  ASSERT_TRUE(header.has_value());
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header->begin(), header->end(), name) -
                                    header->begin());
  };
  const std::size_t converged = column("converged_fraction");
  const std::size_t contact_free = column("contact_free_fraction");
  const std::size_t passed = column("passed_fraction");
  ASSERT_LT(passed, header->size());
  std::vector<Strings> cells;
  while (auto record = read_csv_record(csv))
    cells.push_back({(*record)[converged], (*record)[contact_free], (*record)[passed]});
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0], (Strings{"0.75", "0.75", "0.5"}));
  EXPECT_EQ(cells[1][2], "0.3333333333333333");
  EXPECT_EQ(cells[2], (Strings{"", "", ""}));

  const std::string table = pass_fraction_table(summary);
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "controller.u_d  ok  converged  contact_free  passed");
  EXPECT_NE(table.find("\n0.25            4   0.75       0.75          0.5\n"), std::string::npos)
      << table;
  EXPECT_NE(table.find("\n0.5             3   0.667      0.667         0.333\n"), std::string::npos)
      << table;
  EXPECT_NE(table.find("\n0.75            0   -          -             -\n"), std::string::npos)
      << table;
}
