// `swarmbox sweep` end to end: the real binary on paper/fig3 with the kinematic backend.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/csv.hpp"

namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

namespace {

struct Result {
  int exit_code = -1;
  std::string err;
};

/// A scratch folder per test process, removed when the process ends.
struct ScratchFolder {
  fs::path path = fs::temp_directory_path() / ("swarmbox_sweep_cli_" + std::to_string(::getpid()));
  ScratchFolder() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

fs::path temp_root() {
  static const ScratchFolder scratch;
  return scratch.path;
}

pid_t spawn(const Strings& args, const fs::path& err_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string exe = SWARMBOX_EXE;
    argv.push_back(exe.data());
    Strings copy = args;
    for (auto& arg : copy) argv.push_back(arg.data());
    argv.push_back(nullptr);
    std::freopen(err_file.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits at most `timeout` for `pid`; kills it when the time is up (exit code -1).
int wait_for(pid_t pid, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Result run_swarmbox(const Strings& args) {
  static int counter = 0;
  const fs::path err = temp_root() / ("stderr_" + std::to_string(counter++));
  const pid_t pid = spawn(args, err);
  Result result;
  result.exit_code = wait_for(pid, std::chrono::seconds(300));
  result.err = read_file(err);
  return result;
}

struct Table {
  Strings header;
  std::vector<Strings> rows;
  std::string column(const Strings& row, const std::string& name) const {
    const auto at = std::find(header.begin(), header.end(), name);
    return at == header.end() ? "<no column " + name + ">"
                              : row[static_cast<std::size_t>(at - header.begin())];
  }
};

/// results.csv with every record checked for its field count.
/// A CSV file with a header line (results.csv, sweep_summary.csv); every row as wide as it.
Table read_table(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  Table table;
  auto header = swarmbox::read_csv_record(in);
  if (!header) return table;
  table.header = *header;
  while (auto row = swarmbox::read_csv_record(in)) {
    EXPECT_EQ(row->size(), table.header.size());
    table.rows.push_back(*row);
  }
  return table;
}

Table read_results(const fs::path& dir) {
  return read_table(dir / "results.csv");
}

/// Run id -> the row without wall_seconds: what must not depend on -j, shards or resume.
std::map<std::string, Strings> by_run(const Table& table) {
  std::map<std::string, Strings> runs;
  const auto wall =
      std::find(table.header.begin(), table.header.end(), "wall_seconds") - table.header.begin();
  for (auto row : table.rows) {
    row.erase(row.begin() + wall);
    EXPECT_TRUE(runs.emplace(row.front(), row).second) << "duplicate " << row.front();
  }
  return runs;
}

const Strings kGrid{"sweep",   "paper/fig3",
                    "--set",   "physics=kinematic",
                    "--param", "controller.c=4,8",
                    "--param", "controller.u_d=0.25:0.75:0.25",
                    "--seeds", "2",
                    "-q"};

Strings with(Strings base, const Strings& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

class SweepCli : public ::testing::Test {
 protected:
  fs::path dir(const std::string& name) const { return temp_root() / name; }
};

}  // namespace

TEST_F(SweepCli, Fig3GridGivesTwelveOkRowsWithTheSweptColumns) {
  const auto result = run_swarmbox(with(kGrid, {"-j", "2", "-o", dir("grid").string()}));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto table = read_results(dir("grid"));
  ASSERT_GE(table.header.size(), 4u);
  EXPECT_EQ((Strings{table.header[0], table.header[1], table.header[2], table.header[3]}),
            (Strings{"run_id", "controller.c", "controller.u_d", "seed"}));
  ASSERT_EQ(table.rows.size(), 12u);
  std::set<Strings> points;
  for (const auto& row : table.rows) {
    EXPECT_EQ(table.column(row, "status"), "ok") << table.column(row, "error");
    EXPECT_NE(table.column(row, "formation_error"), "");
    points.insert({row[1], row[2]});
  }
  EXPECT_EQ(points.size(), 6u);
  EXPECT_TRUE(points.count({"8", "0.75"}));
  EXPECT_TRUE(fs::exists(dir("grid") / "sweep.json"));
  EXPECT_TRUE(fs::exists(dir("grid") / "sweep_summary.csv"));
}

TEST_F(SweepCli, OneAndTwoJobsGiveIdenticalMetrics) {
  ASSERT_EQ(run_swarmbox(with(kGrid, {"-j", "1", "-o", dir("j1").string()})).exit_code, 0);
  ASSERT_EQ(run_swarmbox(with(kGrid, {"-j", "2", "-o", dir("j2").string()})).exit_code, 0);
  const auto one = by_run(read_results(dir("j1")));
  EXPECT_EQ(one.size(), 12u);
  EXPECT_EQ(one, by_run(read_results(dir("j2"))));
}

TEST_F(SweepCli, ShardsPartitionThePlanAndMergeToTheUnshardedSweep) {
  ASSERT_EQ(run_swarmbox(with(kGrid, {"-o", dir("whole").string()})).exit_code, 0);
  ASSERT_EQ(run_swarmbox(with(kGrid, {"--shard", "1/2", "-o", dir("s1").string()})).exit_code, 0);
  ASSERT_EQ(run_swarmbox(with(kGrid, {"--shard", "2/2", "-o", dir("s2").string()})).exit_code, 0);
  const auto first = by_run(read_results(dir("s1")));
  const auto second = by_run(read_results(dir("s2")));
  EXPECT_EQ(first.size(), 6u);
  EXPECT_EQ(second.size(), 6u);
  for (const auto& [id, row] : first) EXPECT_FALSE(second.count(id)) << id;
  const auto merge = run_swarmbox({"sweep", "--merge", dir("s1").string(), dir("s2").string(), "-o",
                                   dir("merged").string(), "-q"});
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  EXPECT_EQ(by_run(read_results(dir("merged"))), by_run(read_results(dir("whole"))));
  // Merging a shard with the whole sweep would duplicate runs.
  EXPECT_EQ(run_swarmbox({"sweep", "--merge", dir("s1").string(), dir("whole").string(), "-o",
                          dir("bad_merge").string()})
                .exit_code,
            2);
}

TEST_F(SweepCli, ResumeAfterDeletingRowsRestoresExactlyTheFullSet) {
  ASSERT_EQ(run_swarmbox(with(kGrid, {"-o", dir("resume").string()})).exit_code, 0);
  const auto full = by_run(read_results(dir("resume")));
  std::istringstream text(read_file(dir("resume") / "results.csv"));
  std::string kept, line;
  for (int i = 0; i < 5 && std::getline(text, line); ++i) kept += line + "\n";
  std::getline(text, line);
  kept += line.substr(0, 7);  // a torn last line
  std::ofstream(dir("resume") / "results.csv", std::ios::trunc) << kept;
  EXPECT_EQ(run_swarmbox(with(kGrid, {"-o", dir("resume").string()})).exit_code, 2);  // no --resume
  const auto resumed = run_swarmbox(with(kGrid, {"-o", dir("resume").string(), "--resume"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(by_run(read_results(dir("resume"))), full);
}

TEST_F(SweepCli, InvalidValueGivesErrorRowsWhileTheOthersSucceed) {
  const auto result =
      run_swarmbox({"sweep", "paper/fig3", "--set", "physics=kinematic", "--param",
                    "controller.c=-1,4", "--seeds", "2", "-q", "-o", dir("invalid").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto table = read_results(dir("invalid"));
  ASSERT_EQ(table.rows.size(), 4u);
  for (const auto& row : table.rows) {
    if (table.column(row, "controller.c") == "-1") {
      EXPECT_EQ(table.column(row, "status"), "error");
      EXPECT_NE(table.column(row, "error").find("controller.c"), std::string::npos);
    } else {
      EXPECT_EQ(table.column(row, "status"), "ok") << table.column(row, "error");
    }
  }
}

/// Enough runs on one worker that the sweep is still going when a test acts on it.
constexpr std::size_t kLongRuns = 20 * 20;  // u_d values x seeds

Strings long_sweep(const fs::path& out) {
  return {"sweep",     "paper/fig3",
          "--set",     "physics=kinematic",
          "--param",   "controller.u_d=0.1:2:0.1",
          "--seeds",   "20",
          "-j",        "1",
          "-q",        "-o",
          out.string()};
}

/// Starts `args` and returns its pid once OUT/results.csv holds two rows (or after 120 s).
pid_t start_and_wait_for_rows(const Strings& args, const fs::path& out, const fs::path& err) {
  const pid_t pid = spawn(args, err);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (read_results(out).rows.size() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return pid;
}

TEST_F(SweepCli, SigintMidSweepLeavesValidFinishedRowsAndResumes) {
  constexpr std::size_t runs = kLongRuns;
  const Strings sweep = long_sweep(dir("sigint"));
  const fs::path err = dir("sigint_stderr");
  const pid_t pid = start_and_wait_for_rows(sweep, dir("sigint"), err);
  ::kill(pid, SIGINT);
  const int code = wait_for(pid, std::chrono::seconds(120));
  const auto table = read_results(dir("sigint"));
  if (code == 0) GTEST_SKIP() << "the sweep finished before the signal (a faster machine)";
  EXPECT_EQ(code, 130) << read_file(err);
  EXPECT_NE(read_file(err).find("--resume"), std::string::npos);
  EXPECT_GE(table.rows.size(), 2u);
  EXPECT_LT(table.rows.size(), runs);
  for (const auto& row : table.rows) EXPECT_EQ(table.column(row, "status"), "ok");
  // The file ends with a whole line: nothing torn.
  const auto text = read_file(dir("sigint") / "results.csv");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto resumed = run_swarmbox(with(sweep, {"--resume"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(by_run(read_results(dir("sigint"))).size(), runs);
}

TEST_F(SweepCli, ASecondSweepIntoARunningSweepsFolderIsRefusedNamingItsPid) {
  // Before the lock, a second --resume rewrote results.csv under the running sweep, which went on
  // appending to the unlinked file and reported every run while a few rows were left on disk.
  const Strings sweep = long_sweep(dir("locked"));
  const fs::path err = dir("locked_stderr");
  const pid_t pid = start_and_wait_for_rows(sweep, dir("locked"), err);
  struct stat before {};
  ASSERT_EQ(::stat((dir("locked") / "results.csv").c_str(), &before), 0);
  const auto second = run_swarmbox(with(sweep, {"--resume"}));
  EXPECT_EQ(second.exit_code, 2) << second.err;
  // The refusal is its last line (a warning about the scenario itself may come before it).
  const std::string refusal = dir("locked").string() + ": in use by another swarmbox (pid " +
                              std::to_string(pid) +
                              "); wait for it to finish, or choose another output folder\n";
  ASSERT_GE(second.err.size(), refusal.size()) << second.err;
  EXPECT_EQ(second.err.substr(second.err.size() - refusal.size()), refusal) << second.err;
  EXPECT_EQ(std::count(second.err.begin(), second.err.end(), '\n') -
                (second.err.find("warning:") != std::string::npos ? 1 : 0),
            1)
      << second.err;
  const auto merge =
      run_swarmbox({"sweep", "--merge", dir("s1").string(), "-o", dir("locked").string(), "-q"});
  EXPECT_EQ(merge.exit_code, 2) << merge.err;
  struct stat after {};
  ASSERT_EQ(::stat((dir("locked") / "results.csv").c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino) << "results.csv was replaced under the running sweep";
  ::kill(pid, SIGINT);
  const int code = wait_for(pid, std::chrono::seconds(120));
  if (code == 0) GTEST_SKIP() << "the sweep finished first (a faster machine)";
  EXPECT_EQ(code, 130) << read_file(err);
  // What the first sweep counted is what is on disk, and its lock went with it.
  const std::string said = read_file(err);
  const auto at = said.find("interrupted after ");
  ASSERT_NE(at, std::string::npos) << said;
  EXPECT_EQ(std::stoul(said.substr(at + 18)), read_results(dir("locked")).rows.size()) << said;
  EXPECT_FALSE(fs::exists(dir("locked") / ".swarmbox.lock"));
  const auto merged = run_swarmbox(
      {"sweep", "--merge", dir("locked").string(), "-o", dir("locked_merged").string(), "-q"});
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
}

TEST_F(SweepCli, AnUnwritableFolderIsARuntimeFailureWithTheOsReason) {
  // It was "internal error: filesystem error", or exit 2 (bad input), for a runtime failure.
  for (const std::string out : {"/sys/swarmbox_sweep_cli", "/proc/swarmbox_sweep_cli/sub"}) {
    const auto result = run_swarmbox({"sweep", "paper/fig3", "--set", "physics=kinematic",
                                      "--param", "controller.c=4", "-q", "-o", out});
    EXPECT_EQ(result.exit_code, 1) << result.err;
    EXPECT_EQ(
        result.err.rfind("swarmbox: sweep failed: cannot create output folder " + out + ": ", 0),
        0u)
        << result.err;
    EXPECT_EQ(result.err.find("internal error"), std::string::npos) << result.err;
  }
}

TEST_F(SweepCli, AFullDiskIsARuntimeFailureNamingResultsCsv) {
  // A disk-write failure is exit code 1, as in `run` (sweeps said 2, "bad input", before).
  const Strings sweep = long_sweep(dir("full"));
  const fs::path err = dir("full_stderr");
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // the child keeps ignoring it
  const pid_t pid = start_and_wait_for_rows(sweep, dir("full"), err);
  std::signal(SIGXFSZ, previous);
  // From now on the disk is full for the sweep: results.csv cannot grow (EFBIG).
  rlimit full{static_cast<rlim_t>(fs::file_size(dir("full") / "results.csv")), RLIM_INFINITY};
  ASSERT_EQ(::prlimit(pid, RLIMIT_FSIZE, &full, nullptr), 0);
  const int code = wait_for(pid, std::chrono::seconds(120));
  if (code == 0) GTEST_SKIP() << "the sweep finished before the disk filled (a faster machine)";
  EXPECT_EQ(code, 1) << read_file(err);
  // (after the warning that fig3's 20 seeds are 20 identical runs)
  const std::string failure = "swarmbox: sweep failed: cannot write " +
                              (dir("full") / "results.csv").string() + ": File too large\n";
  const std::string text = read_file(err);
  EXPECT_TRUE(text.size() >= failure.size() &&
              text.compare(text.size() - failure.size(), failure.size(), failure) == 0 &&
              text.find('\n') >= text.size() - failure.size() - 1)
      << text;
  Strings names;
  for (const auto& entry : fs::directory_iterator(dir("full")))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (Strings{"results.csv", "sweep.json"}));  // no temporary file
  const auto table = read_results(dir("full"));
  EXPECT_GE(table.rows.size(), 2u);
  EXPECT_LT(table.rows.size(), kLongRuns);
  // What was written is whole rows (a torn one is dropped): --resume finishes the sweep.
  const auto resumed = run_swarmbox(with(sweep, {"--resume"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(by_run(read_results(dir("full"))).size(), kLongRuns);
}

TEST_F(SweepCli, SaveRunsKeepsEachRunsOutputsUnderItsId) {
  const auto result =
      run_swarmbox({"sweep", "paper/fig3", "--set", "physics=kinematic", "--param",
                    "controller.c=4,8", "--save-runs", "-q", "-o", dir("saved").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* id : {"r0000", "r0001"})
    for (const char* file : {"summary.json", "trajectory.csv", "scenario.yaml"})
      EXPECT_TRUE(fs::exists(dir("saved") / "runs" / id / file)) << id << "/" << file;
  // The replay command of each run is in sweep.json.
  EXPECT_NE(
      read_file(dir("saved") / "sweep.json")
          .find(
              "swarmbox run paper/fig3 --set physics=kinematic --set controller.c=8 --set seed=1"),
      std::string::npos);
}

TEST_F(SweepCli, TwoNumericKeysWriteAHeatmapPngPerPlottedMetric) {
  const auto result = run_swarmbox({"sweep", "paper/fig3", "--set", "physics=kinematic", "--set",
                                    "duration=10", "--param", "controller.c=4,8", "--param",
                                    "controller.u_d=0.25,0.5", "-q", "-o", dir("plots").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"plot_formation_error.png", "plot_convergence_time.png"}) {
    const std::string png = read_file(dir("plots") / file);
    ASSERT_GE(png.size(), 8u) << file;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << file;
  }
  // -j 2 compresses one PNG while drawing the next; -j 1 draws and writes in turn: same files.
  for (const char* jobs : {"1", "2"}) {
    const std::string out = dir(std::string("plots_j") + jobs).string();
    const auto again = run_swarmbox({"sweep", "paper/fig3", "--set", "physics=kinematic", "--set",
                                     "duration=10", "--param", "controller.c=4,8", "--param",
                                     "controller.u_d=0.25,0.5", "-j", jobs, "-q", "-o", out});
    ASSERT_EQ(again.exit_code, 0) << again.err;
    for (const char* file : {"plot_formation_error.png", "plot_convergence_time.png"})
      EXPECT_EQ(read_file(fs::path(out) / file), read_file(dir("plots") / file))
          << "-j " << jobs << ": " << file;
  }
  // --plot replaces the default list.
  const auto one = run_swarmbox({"sweep", "paper/fig3", "--set", "physics=kinematic", "--set",
                                 "duration=10", "--param", "controller.c=4,8", "--plot",
                                 "min_separation", "-q", "-o", dir("line_plot").string()});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir("line_plot") / "plot_min_separation.png"));
  EXPECT_FALSE(fs::exists(dir("line_plot") / "plot_formation_error.png"));
}

TEST_F(SweepCli, ANonNumericKeyGetsNoPlotAndANoteSayingWhy) {
  const auto result = run_swarmbox({"sweep", "paper/fig3", "--set", "duration=10", "--param",
                                    "physics=kinematic", "-q", "-o", dir("no_plot").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("no plots: physics takes the non-numeric value \"kinematic\""),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(dir("no_plot") / "plot_formation_error.png"));
}

TEST_F(SweepCli, SeedsOfAScenarioWithNothingRandomGetAWarning) {
  const std::string warning = "nothing in this scenario is random";
  const auto fixed =
      run_swarmbox({"sweep", "paper/fig3", "--set", "duration=2", "--param", "controller.u_d=0.5",
                    "--seeds", "2", "-q", "-o", dir("seeds_fixed").string()});
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  EXPECT_NE(fixed.err.find(warning + " (no random_disk layout, no generated obstacles, no noise, "
                                     "no comm.dropout, no ray "
                                     "noise with avoidance), so its 2 seeds give 2 identical runs"),
            std::string::npos)
      << fixed.err;
  // One grid point with noise is enough for the seeds to matter; one seed needs no warning.
  const auto noisy = run_swarmbox({"sweep", "paper/fig3", "--set", "duration=2", "--param",
                                   "noise.range_std=0,0.1", "--seeds", "2", "-q", "-o",
                                   dir("seeds_noisy").string()});
  ASSERT_EQ(noisy.exit_code, 0) << noisy.err;
  EXPECT_EQ(noisy.err.find(warning), std::string::npos) << noisy.err;
  const auto one = run_swarmbox({"sweep", "paper/fig3", "--set", "duration=2", "--param",
                                 "controller.u_d=0.5", "-q", "-o", dir("seeds_one").string()});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.err.find(warning), std::string::npos) << one.err;
}

TEST_F(SweepCli, NoisyRunsDoNotDependOnJobsButOnTheirSeed) {
  // Every noise and comm setting at once, on both backends: the draws are pure functions of
  // (seed, robot, purpose, counter), so the worker count cannot change a row, and seeds differ.
  const Strings noisy{"sweep",   "paper/fig3",
                      "--set",   "duration=5",
                      "--set",   "noise.range_std=0.05",
                      "--set",   "noise.bearing_std=0.02",
                      "--set",   "noise.heading_std=0.01",
                      "--set",   "noise.wheel_std=0.05",
                      "--set",   "comm.dropout=0.3",
                      "--set",   "comm.delay=0.1",
                      "--param", "physics=kinematic,box2d",
                      "--seeds", "3",
                      "-q"};
  ASSERT_EQ(run_swarmbox(with(noisy, {"-j", "1", "-o", dir("noisy_j1").string()})).exit_code, 0);
  ASSERT_EQ(run_swarmbox(with(noisy, {"-j", "2", "-o", dir("noisy_j2").string()})).exit_code, 0);
  const auto one = by_run(read_results(dir("noisy_j1")));
  ASSERT_EQ(one.size(), 6u);
  EXPECT_EQ(one, by_run(read_results(dir("noisy_j2"))));
  const auto table = read_results(dir("noisy_j1"));
  std::map<std::string, std::set<std::string>> errors;  // physics -> final errors over seeds
  for (const auto& row : table.rows)
    errors[table.column(row, "physics")].insert(table.column(row, "formation_error"));
  EXPECT_EQ(errors["kinematic"].size(), 3u);
  EXPECT_EQ(errors["box2d"].size(), 3u);
}

TEST_F(SweepCli, SummaryPassFractionsAreTheShareOfConvergedAndContactFreeOkRuns) {
  // Five robots from a random disk close a ring formation; over 8 seeds some runs leave a robot
  // pair closer than 2 x 0.1 m (a contact) and a short run does not always converge. duration=-1
  // is an invalid value: that point's runs are error rows, which count for no fraction.
  const fs::path scenario = temp_root() / "pass_fractions.yaml";
  std::ofstream(scenario) << "name: pass-fractions\nduration: 8\ndt: 0.02\nseed: 1\n"
                             "physics: kinematic\nrobots:\n  model: {radius: 0.1}\n"
                             "  generate: {count: 5, layout: random_disk, radius: 3, "
                             "min_spacing: 0.9}\ngraph: ring\ncontroller: {law: formation, c: 6}\n";
  const auto result = run_swarmbox({"sweep", scenario.string(), "--param", "duration=4,8,-1",
                                    "--seeds", "8", "-j", "2", "-o", dir("fractions").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;

  // The fractions, computed here from results.csv.
  const auto results = read_results(dir("fractions"));
  ASSERT_EQ(results.rows.size(), 24u);
  struct Counts {
    int ok = 0, converged = 0, contact_free = 0, passed = 0;
  };
  std::map<std::string, Counts> counts;  // duration -> counts
  for (const auto& row : results.rows) {
    Counts& c = counts[results.column(row, "duration")];
    if (results.column(row, "status") != "ok") continue;
    ++c.ok;
    const bool converged = results.column(row, "converged") == "1";
    const bool contact_free = std::stod(results.column(row, "robot_contacts")) == 0.0 &&
                              std::stod(results.column(row, "obstacle_contacts")) == 0.0;
    c.converged += converged;
    c.contact_free += contact_free;
    c.passed += converged && contact_free;
  }
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts["-1"].ok, 0);
  // The sweep is only a test of the fractions if they are not all 0 or 1.
  EXPECT_LT(counts["4"].passed, counts["4"].ok);
  EXPECT_GT(counts["4"].passed, 0);
  EXPECT_LT(counts["4"].converged, counts["4"].ok);
  EXPECT_LT(counts["8"].contact_free, counts["8"].ok);

  const Table summary = read_table(dir("fractions") / "sweep_summary.csv");
  ASSERT_EQ(summary.rows.size(), 3u);
  for (const auto& row : summary.rows) {
    const std::string duration = summary.column(row, "duration");
    const Counts& c = counts[duration];
    EXPECT_EQ(summary.column(row, "runs"), "8");
    EXPECT_EQ(summary.column(row, "failed"), std::to_string(8 - c.ok));
    const std::pair<const char*, int> columns[] = {{"converged_fraction", c.converged},
                                                   {"contact_free_fraction", c.contact_free},
                                                   {"passed_fraction", c.passed}};
    for (const auto& [name, count] : columns) {
      const std::string cell = summary.column(row, name);
      if (c.ok == 0) {
        EXPECT_EQ(cell, "") << duration << " " << name;
      } else {
        ASSERT_FALSE(cell.empty() || cell[0] == '<') << duration << " " << name << ": " << cell;
        EXPECT_DOUBLE_EQ(std::stod(cell), static_cast<double>(count) / c.ok)
            << duration << " " << name;
      }
    }
  }

  // The same fractions at the end of the sweep, as a table of the three points.
  auto shown = [](int count, int ok) {
    std::ostringstream text;
    text << std::round(1000.0 * count / ok) / 1000.0;
    return text.str();
  };
  EXPECT_NE(result.err.find("pass fractions over each point's ok runs"), std::string::npos)
      << result.err;
  const Counts& four = counts["4"];
  const std::string line = "\n4         8   " + shown(four.converged, 8);
  EXPECT_NE(result.err.find(line), std::string::npos) << result.err << "\nwanted:" << line;
  EXPECT_NE(result.err.find("\n-1        0   -"), std::string::npos) << result.err;
}

// min_clearance is a results.csv column: each run's own summary.json value with mixed robots
// (here the group-1 radius is swept, so the gaps differ by the radii), an empty cell with one
// model; sweep_summary.csv averages it like every metric.
TEST_F(SweepCli, MinClearanceIsAResultsColumnEqualToEachRunsSummary) {
  const fs::path file = dir("mixed.yaml");
  std::ofstream(file) << "physics: kinematic\nduration: 0.5\ncontroller: {law: rendezvous}\n"
                         "robots:\n  groups:\n    - {model: {radius: 0.1}, poses: [[0, 0, 0]]}\n"
                         "    - {model: {radius: 0.3, wheel_base: 0.5}, poses: [[2, 0, 0]]}\n";
  const auto result =
      run_swarmbox({"sweep", file.string(), "--param", "robots.groups.1.model.radius=0.2,0.4",
                    "--save-runs", "--plot", "min_clearance", "-q", "-o", dir("mixed").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(dir("mixed") / "plot_min_clearance.png"));
  const auto table = read_results(dir("mixed"));
  ASSERT_EQ(table.rows.size(), 2u);
  // The column sits after the last summary.json metric, before wall_seconds.
  const auto at = std::find(table.header.begin(), table.header.end(), "min_clearance");
  ASSERT_NE(at, table.header.end());
  EXPECT_EQ(*(at - 1), "skid_events");
  EXPECT_EQ(*(at + 1), "wall_seconds");
  std::map<std::string, double> gap;
  for (const auto& row : table.rows) {
    const std::string cell = table.column(row, "min_clearance");
    ASSERT_FALSE(cell.empty());
    const std::string json = read_file(dir("mixed") / "runs" / row[0] / "summary.json");
    const std::string key = "\"min_clearance\": ";
    const auto from = json.find(key);
    ASSERT_NE(from, std::string::npos) << json;
    EXPECT_EQ(std::stod(cell), std::stod(json.substr(from + key.size()))) << row[0];
    gap[table.column(row, "robots.groups.1.model.radius")] = std::stod(cell);
  }
  ASSERT_EQ(gap.size(), 2u);
  EXPECT_LT(gap["0.4"], gap["0.2"]);  // a larger robot leaves a smaller gap
  EXPECT_LT(gap["0.2"], 2.0 - 0.1 - 0.2 + 1e-9);
  const Table summary = read_table(dir("mixed") / "sweep_summary.csv");
  ASSERT_EQ(summary.rows.size(), 2u);
  for (const auto& row : summary.rows) {
    const std::string mean = summary.column(row, "min_clearance_mean");
    ASSERT_FALSE(mean.empty() || mean[0] == '<') << mean;
    EXPECT_EQ(std::stod(mean), gap[summary.column(row, "robots.groups.1.model.radius")]);
  }
  // One model: the column is there, empty.
  const auto plain = run_swarmbox({"sweep", "paper/fig3", "--set", "duration=1", "--param",
                                   "controller.u_d=0.5", "-q", "-o", dir("plain").string()});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto one = read_results(dir("plain"));
  ASSERT_EQ(one.rows.size(), 1u);
  EXPECT_EQ(one.column(one.rows[0], "min_clearance"), "");
}
