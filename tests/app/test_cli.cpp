// End-to-end tests of the real `swarmbox` binary: run's outputs, determinism, the shipped
// scenarios' outcomes, check, render, list and --help.
#include <gtest/gtest.h>
#include <pty.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "tests/app/cli_harness.hpp"

namespace swarmbox::test {
namespace {

const fs::path kScenarios = SWARMBOX_SCENARIO_DIR;

/// `run` with -q into `dir` (relative to `cwd`); fails the test if the run fails.
CliResult run_ok(const fs::path& cwd, std::vector<std::string> args) {
  args.insert(args.begin(), "run");
  const CliResult result = run_cli(args, cwd);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return result;
}

std::string summary_of(const fs::path& dir) {
  return read_text(dir / "summary.json");
}

double metric(const std::string& summary, const std::string& key) {
  const auto value = json_number(summary, key);
  EXPECT_TRUE(value.has_value()) << key << " missing or not a number in\n" << summary;
  return value.value_or(std::nan(""));
}

// ---------------------------------------------------------------- run: what it writes

TEST(CliRun, WritesEveryOutputWithTheDesignedContents) {
  TempFolder folder("run_outputs");
  const CliResult result = run_ok(folder.path(), {"paper/fig3", "-o", "o"});
  const fs::path dir = folder.path() / "o";
  EXPECT_NE(result.out.find("wrote o/"), std::string::npos) << result.out;

  const std::string csv = read_text(dir / "trajectory.csv");
  EXPECT_EQ(csv.rfind("t,robot,x,y,theta,u,omega,mode", 0), 0u) << csv.substr(0, 80);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_TRUE(header.size() == 30 || header[30] == ',') << header;  // extras may follow
  // One row per robot per sample, from t = 0 to the end of the 40 s run.
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_GT(rows, 4 * 100);
  EXPECT_EQ(rows % 4, 0);
  EXPECT_NE(csv.find("\n0.000000,3,"), std::string::npos);
  const std::size_t last = csv.rfind('\n', csv.size() - 2);
  EXPECT_EQ(csv.compare(last + 1, 12, "40.000000,3,"), 0) << csv.substr(last + 1);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);

  const std::string summary = summary_of(dir);
  for (const char* key : {"scenario",
                          "physics",
                          "seed",
                          "robots",
                          "duration",
                          "dt",
                          "steps",
                          "wall_seconds",
                          "real_time_factor",
                          "metrics",
                          "formation_error",
                          "heading_error",
                          "converged",
                          "convergence_time",
                          "tolerance",
                          "min_separation",
                          "robot_contacts",
                          "obstacle_contacts",
                          "avoidance_switches",
                          "time_in_avoidance",
                          "centroid_speed"})
    EXPECT_TRUE(json_token(summary, key).has_value()) << key;
  EXPECT_EQ(summary.find("nan"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("inf"), std::string::npos) << summary;
  // Every metric of a converged fig3 has a value (a NaN written as null would hide here).
  EXPECT_EQ(summary.find("null"), std::string::npos) << summary;
  EXPECT_EQ(json_token(summary, "scenario"), "\"fig3-formation-travel\"");
  EXPECT_EQ(json_token(summary, "physics"), "\"kinematic\"");
  EXPECT_EQ(metric(summary, "robots"), 4);
  EXPECT_EQ(metric(summary, "steps"), 4000);
  EXPECT_EQ(metric(summary, "duration"), 40);

  EXPECT_TRUE(fs::is_regular_file(dir / "scenario.yaml"));
  const auto size = png_size(dir / "trajectory.png");
  ASSERT_TRUE(size.has_value()) << "trajectory.png is not a PNG";
  // 1200 x 900 cropped to the content: one side keeps its size, the other is no larger.
  EXPECT_LE(size->first, 1200u);
  EXPECT_LE(size->second, 900u);
  EXPECT_TRUE(size->first == 1200u || size->second == 900u) << size->first << "x" << size->second;
  EXPECT_FALSE(fs::exists(dir / "formation_error.png"));
}

TEST(CliRun, ResolvedScenarioReproducesTheRunByteForByte) {
  TempFolder folder("rerun");
  run_ok(folder.path(), {"paper/fig3", "-o", "a", "--no-png", "-q", "--set", "controller.c=6"});
  run_ok(folder.path(), {"a/scenario.yaml", "-o", "b", "--no-png", "-q"});
  const std::string first = read_text(folder.path() / "a" / "trajectory.csv");
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first, read_text(folder.path() / "b" / "trajectory.csv"));
  EXPECT_EQ(without_timing(summary_of(folder.path() / "a")),
            without_timing(summary_of(folder.path() / "b")));
  // The --set is in the resolved file: spacing sqrt(6), not sqrt(8).
  run_ok(folder.path(), {"paper/fig3", "-o", "c", "--no-png", "-q"});
  EXPECT_NE(first, read_text(folder.path() / "c" / "trajectory.csv"));
}

TEST(CliRun, NoPngWritesNoImageAndPlotsAddTheTimeSeries) {
  TempFolder folder("png_flags");
  run_ok(folder.path(), {"paper/fig2", "-o", "bare", "--no-png", "-q"});
  for (const auto& entry : fs::directory_iterator(folder.path() / "bare"))
    EXPECT_NE(entry.path().extension(), ".png") << entry.path();
  EXPECT_TRUE(fs::exists(folder.path() / "bare" / "trajectory.csv"));

  run_ok(folder.path(), {"paper/fig2", "-o", "plots", "--plots", "-q"});
  for (const char* png : {"trajectory.png", "formation_error.png", "headings.png"})
    EXPECT_TRUE(png_size(folder.path() / "plots" / png).has_value()) << png;
}

TEST(CliRun, QuietPrintsNothingAndTheDefaultPrintsASummary) {
  TempFolder folder("quiet");
  const CliResult quiet = run_ok(folder.path(), {"paper/fig2", "-o", "q", "--no-png", "-q"});
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(quiet.err, "");  // no progress bar either (stderr is not a TTY)
  const CliResult loud = run_ok(folder.path(), {"paper/fig2", "-o", "l", "--no-png"});
  EXPECT_NE(loud.out.find("formation_error"), std::string::npos) << loud.out;
  EXPECT_NE(loud.out.find("converged"), std::string::npos) << loud.out;
  EXPECT_EQ(loud.err, "");
}

/// Runs the binary with stderr on a pseudo-terminal (stdout to /dev/null); returns what it drew.
std::string stderr_on_a_terminal(const std::vector<std::string>& args, const fs::path& cwd) {
  int terminal = -1;
  const pid_t pid = forkpty(&terminal, nullptr, nullptr, nullptr);
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(127);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    alarm(60);
    std::string exe = SWARMBOX_EXE;
    std::vector<std::string> copies = args;
    std::vector<char*> argv = {exe.data()};
    for (std::string& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  std::string drawn;
  char buffer[4096];
  for (ssize_t n; (n = read(terminal, buffer, sizeof buffer)) > 0;) drawn.append(buffer, n);
  int status = 0;
  waitpid(pid, &status, 0);
  close(terminal);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << drawn;
  return drawn;
}

TEST(CliRun, ShowsAProgressBarOnATerminalExceptUnderQuiet) {
  TempFolder folder("progress");
  const std::string bar =
      stderr_on_a_terminal({"run", "paper/fig2", "-o", "a", "--no-png"}, folder.path());
  EXPECT_NE(bar.find("100.0%"), std::string::npos) << bar;
  EXPECT_NE(bar.find("fig2-rendezvous ["), std::string::npos) << bar;
  const std::string quiet =
      stderr_on_a_terminal({"run", "paper/fig2", "-o", "b", "--no-png", "-q"}, folder.path());
  EXPECT_EQ(quiet, "");
}

TEST(CliSweep, ShowsTheSameProgressBarAsRun) {
  TempFolder folder("sweep_progress");
  const std::string bar =
      stderr_on_a_terminal({"sweep", "paper/fig3", "--set", "physics=kinematic", "--set",
                            "duration=2", "--param", "controller.c=4,8", "-j", "1", "-o", "s"},
                           folder.path());
  EXPECT_NE(bar.find("sweep ["), std::string::npos) << bar;
  EXPECT_NE(bar.find("100.0%"), std::string::npos) << bar;
  EXPECT_NE(bar.find("2/2 runs, 0 failed"), std::string::npos) << bar;
  EXPECT_NE(bar.find("sweep: 2 runs (0 failed, 0 resumed)"), std::string::npos) << bar;
}

TEST(CliRun, DefaultOutputFolderIsOutSlashScenarioNameInTheWorkingFolder) {
  TempFolder folder("default_out");
  run_ok(folder.path(), {"paper/fig3", "--no-png", "-q"});
  EXPECT_TRUE(
      fs::is_regular_file(folder.path() / "out" / "fig3-formation-travel" / "trajectory.csv"));
}

TEST(CliRun, DefaultFoldersOfDifferentNamesNeverCollide) {
  // ' ', '~' and '*' all became out/_, and 'a b' and 'a|b' both out/a_b, so runs overwrote
  // each other; sweep folders were not sanitised at all.
  TempFolder folder("names");
  const std::vector<std::pair<std::string, std::string>> names = {
      {"a b", "a%20b"},
      {"a|b", "a%7Cb"},
      {"a_b", "a_b"},
      {"~", "%7E"},
      {"*", "%2A"},
      {".x", "%2Ex"},
      {"x;$(touch P)", "x%3B%24%28touch%20P%29"}};
  for (const auto& [name, folder_name] : names) {
    // In single quotes: a --set value is YAML, where ~ is null and * an alias.
    run_ok(folder.path(), {"paper/fig3", "--set", "name='" + name + "'", "--set", "duration=0.2",
                           "--no-png", "-q"});
    EXPECT_EQ(json_token(summary_of(folder.path() / "out" / folder_name), "scenario"),
              nlohmann::json(name).dump())
        << name;
  }
  EXPECT_FALSE(fs::exists(folder.path() / "P"));
  const CliResult sweep = run_cli({"sweep", "paper/fig3", "--set", "name=x;$(touch P)", "--set",
                                   "duration=0.2", "--param", "controller.c=4", "-q"},
                                  folder.path());
  EXPECT_EQ(sweep.exit_code, 0) << sweep.err;
  EXPECT_TRUE(fs::exists(folder.path() / "out" / "sweep-x%3B%24%28touch%20P%29" / "results.csv"));
  EXPECT_FALSE(fs::exists(folder.path() / "P"));
}

TEST(CliRun, AWholeNumberAngleWithoutUnitIsWarnedAsLikelyDegrees) {
  TempFolder folder("degrees");
  const CliResult result =
      run_ok(folder.path(), {"paper/fig3", "--set", "robots.poses.0.2=90", "--set", "duration=0.2",
                             "-o", "o", "--no-png", "-q"});
  EXPECT_NE(result.err.find("--set robots.poses.0.2=90: robots.poses.0.2: warning: an angle of "
                            "90 rad (more than a full turn) looks like degrees; write \"90deg\""),
            std::string::npos)
      << result.err;
  // Radians in range and degrees with their unit say nothing.
  for (const char* quiet : {"robots.poses.0.2=1.5", "robots.poses.0.2=90deg"})
    EXPECT_EQ(run_ok(folder.path(), {"paper/fig3", "--set", quiet, "--set", "duration=0.2", "-o",
                                     "o", "--no-png", "-q"})
                  .err,
              "")
        << quiet;
}

TEST(CliRun, AnOverBudgetRunIsRefusedBeforeItStartsUnlessAllowed) {
  // 2 robots, 1e6 s recorded every step: it reserved 16 GB and wrote CSV at 100 MB/s.
  TempFolder folder("budget");
  write_text(folder.path() / "big.yaml",
             "name: big\nduration: 1e6\ndt: 0.01\nphysics: kinematic\nrecord: {every: 0.01}\n"
             "robots:\n  poses: [[0, 0, 0], [3, 0, 0]]\ngraph: complete\n");
  const CliResult refused = run_cli({"run", "big.yaml", "-o", "out"}, folder.path());
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  ASSERT_FALSE(refused.err_lines().empty());
  for (const std::string& line : refused.err_lines())
    EXPECT_EQ(line.rfind("big.yaml: over the resource budget: ", 0), 0u) << line;
  // 1e8 samples x (2 robots x 72 B + 5 doubles of per-sample series).
  EXPECT_NE(refused.err.find("needs about 18.4 GB of memory for its recording (1e+08 samples"),
            std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("run with --no-png (streams it to disk)"), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("--allow-large"), std::string::npos);
  EXPECT_FALSE(fs::exists(folder.path() / "out"));
  // check says the same, and with --allow-large reports the estimate as ok.
  const CliResult check = run_cli({"check", "big.yaml"}, folder.path());
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_EQ(check.err, refused.err);
  const CliResult allowed = run_cli({"check", "big.yaml", "--allow-large"}, folder.path());
  EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
  EXPECT_NE(allowed.out.find("  budget: 2e+08 robot-steps, 1e+08 samples, recording 18.4 GB in "
                             "memory (streamed with --no-png: 4 GB), trajectory.csv about "
                             "20 GB (--allow-large: not limited)"),
            std::string::npos)
      << allowed.out;
  // A sweep is refused before its first run, naming the grid point.
  const CliResult sweep = run_cli(
      {"sweep", "big.yaml", "--param", "duration=1,1e6", "-o", "sweep", "-q"}, folder.path());
  EXPECT_EQ(sweep.exit_code, 2) << sweep.err;
  EXPECT_EQ(sweep.err.rfind("run r0001: big.yaml: over the resource budget", 0), 0u) << sweep.err;
  EXPECT_FALSE(fs::exists(folder.path() / "sweep"));
}

TEST(CliRun, AShippedNameWithoutItsFolderFindsTheOneItNames) {
  // `run fig3` said "no such file"; it is the one shipped fig3, paper/fig3.
  TempFolder folder("short_name");
  run_ok(folder.path(), {"fig3", "--set", "duration=0.2", "-o", "o", "--no-png", "-q"});
  EXPECT_EQ(json_token(summary_of(folder.path() / "o"), "scenario"), "\"fig3-formation-travel\"");
}

TEST(CliRun, PhysicsFlagOverridesTheFile) {
  TempFolder folder("physics_flag");
  run_ok(folder.path(), {"paper/fig3", "-o", "o", "--physics", "box2d", "--set", "duration=0.5",
                         "--no-png", "-q"});
  const std::string summary = summary_of(folder.path() / "o");
  EXPECT_EQ(json_token(summary, "physics"), "\"box2d\"");
  EXPECT_EQ(metric(summary, "steps"), 50);
  EXPECT_NE(read_text(folder.path() / "o" / "scenario.yaml").find("box2d"), std::string::npos);
}

TEST(CliRun, RunsAScenarioFileGivenByPath) {
  TempFolder folder("by_path");
  run_ok(folder.path(),
         {(kScenarios / "paper" / "fig2_rendezvous.yaml").string(), "-o", "o", "--no-png", "-q"});
  EXPECT_EQ(json_token(summary_of(folder.path() / "o"), "scenario"), "\"fig2-rendezvous\"");
}

// ---------------------------------------------------------------- determinism

std::vector<std::string> shipped_names() {
  return {"paper/fig2", "paper/fig3", "paper/fig5", "paper/fig7"};
}

TEST(CliDeterminism, TwoRunsOfEveryShippedScenarioGiveIdenticalBytes) {
  for (const std::string& name : shipped_names()) {
    SCOPED_TRACE(name);
    TempFolder folder("determinism");
    run_ok(folder.path(), {name, "-o", "a", "--no-png", "-q"});
    run_ok(folder.path(), {name, "-o", "b", "--no-png", "-q"});
    const std::string a = read_text(folder.path() / "a" / "trajectory.csv");
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == read_text(folder.path() / "b" / "trajectory.csv"));
    EXPECT_EQ(without_timing(summary_of(folder.path() / "a")),
              without_timing(summary_of(folder.path() / "b")));
    EXPECT_EQ(read_text(folder.path() / "a" / "scenario.yaml"),
              read_text(folder.path() / "b" / "scenario.yaml"));
  }
}

TEST(CliDeterminism, TwoBox2dRunsOfEveryShippedScenarioGiveIdenticalBytes) {
  for (const std::string& name : shipped_names()) {
    SCOPED_TRACE(name);
    TempFolder folder("determinism_box2d");
    const std::vector<std::string> flags = {"--physics",  "box2d",    "--set",
                                            "duration=3", "--no-png", "-q"};
    std::vector<std::string> a = {name, "-o", "a"}, b = {name, "-o", "b"};
    a.insert(a.end(), flags.begin(), flags.end());
    b.insert(b.end(), flags.begin(), flags.end());
    run_ok(folder.path(), a);
    run_ok(folder.path(), b);
    const std::string csv = read_text(folder.path() / "a" / "trajectory.csv");
    ASSERT_FALSE(csv.empty());
    EXPECT_TRUE(csv == read_text(folder.path() / "b" / "trajectory.csv"));
    EXPECT_EQ(without_timing(summary_of(folder.path() / "a")),
              without_timing(summary_of(folder.path() / "b")));
  }
}

// ---------------------------------------------------------------- shipped scenarios' outcomes

std::string run_shipped(const TempFolder& folder, const std::string& name) {
  run_ok(folder.path(), {name, "-o", "o", "--no-png", "-q"});
  const std::string summary = summary_of(folder.path() / "o");
  EXPECT_EQ(summary.find("nan"), std::string::npos) << summary;
  return summary;
}

TEST(CliShipped, Fig2RendezvousConverges) {
  TempFolder folder("fig2");
  const std::string s = run_shipped(folder, "paper/fig2");
  EXPECT_EQ(json_token(s, "physics"), "\"kinematic\"");
  EXPECT_EQ(json_token(s, "converged"), "true");
  EXPECT_LT(metric(s, "formation_error"), 0.01);
}

TEST(CliShipped, Fig3FormationTravelsAtUdAlongThetaD) {
  TempFolder folder("fig3");
  const std::string s = run_shipped(folder, "paper/fig3");
  EXPECT_EQ(json_token(s, "physics"), "\"kinematic\"");
  EXPECT_EQ(json_token(s, "converged"), "true");
  EXPECT_NEAR(metric(s, "centroid_speed"), 0.5, 0.005);
  EXPECT_LT(metric(s, "heading_error"), 0.005);
  EXPECT_LT(metric(s, "formation_error"), 0.005 * std::sqrt(8.0));
}

TEST(CliShipped, Fig5InvariantLawHoldsTheSensedDistances) {
  TempFolder folder("fig5");
  const std::string s = run_shipped(folder, "paper/fig5");
  EXPECT_EQ(json_token(s, "physics"), "\"kinematic\"");
  EXPECT_EQ(json_token(s, "converged"), "true");
  EXPECT_LT(metric(s, "formation_error"), 0.01);
  EXPECT_EQ(json_token(s, "heading_error"), "null");  // no heading reference for (13)
}

TEST(CliShipped, Fig7AvoidsTheObstaclesAndConverges) {
  TempFolder folder("fig7");
  const std::string s = run_shipped(folder, "paper/fig7");
  EXPECT_EQ(metric(s, "obstacle_contacts"), 0);
  EXPECT_EQ(json_token(s, "converged"), "true");
}

TEST(CliShipped, RunWithoutAScenarioRunsTheDefaultFig7) {
  TempFolder folder("default_scenario");
  const CliResult result =
      run_cli({"run", "-o", "o", "--no-png", "-q", "--set", "duration=1"}, folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(folder.path() / "o" / "trajectory.csv"));
}

// ---------------------------------------------------------------- check

TEST(CliCheck, ShippedFilesAreValidBalancedAndStronglyConnected) {
  TempFolder folder("check");
  std::vector<std::string> args = {"check"};
  for (const std::string& name : shipped_names()) args.push_back(name);
  const CliResult result = run_cli(args, folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  std::size_t oks = 0;
  for (std::size_t at = result.out.find(": ok:"); at != std::string::npos;
       at = result.out.find(": ok:", at + 1))
    ++oks;
  EXPECT_EQ(oks, shipped_names().size()) << result.out;
  EXPECT_NE(result.out.find("balanced yes, strongly connected yes"), std::string::npos)
      << result.out;
  EXPECT_TRUE(fs::is_empty(folder.path())) << "check must write nothing";
}

TEST(CliCheck, WarnsThatACompleteGraphOfFourCannotHoldOneSpacingButExitsZero) {
  TempFolder folder("check_infeasible");
  const CliResult result = run_cli(
      // The whole controller map: fig3's u_d and theta_d are not parameters of law (9).
      {"check", "paper/fig3", "--set", "graph=complete", "--set",
       "controller={law: formation, c: 8}"},
      folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("warning"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("complete graph of 4 robots"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("docs/reproduction.md #4"), std::string::npos) << result.err;
  EXPECT_NE(result.out.find("law formation"), std::string::npos) << "--set applied: " << result.out;
}

TEST(CliCheck, ReportsAGraphThatBreaksAssumptionOne) {
  TempFolder folder("check_unbalanced");
  // A directed path 0 <- 1 <- 2 <- 3: neither balanced nor strongly connected.
  const CliResult result = run_cli(
      {"check", "paper/fig3", "--set", "graph.edges=[[0, 1], [1, 2], [2, 3]]"}, folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("balanced no, strongly connected no"), std::string::npos) << result.out;
}

TEST(CliCheck, ReportsPerEdgeSpacingsThatBreakTheTriangleInequality) {
  TempFolder folder("check_triangle");
  const CliResult result =
      run_cli({"check", "paper/fig3", "--set", "controller={law: formation, c: 4}", "--set",
               "graph.edges=[[0, 1, 1], [1, 0, 1], [1, 2, 1], [2, 1, 1], [2, 0, 5], [0, 2, 5]]"},
              folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("warning: graph.edges: the spacings of robots 0, 1 and 2 (1, 5 and 1 "
                            "m) break the triangle inequality"),
            std::string::npos)
      << result.err;
  const CliResult fine =
      run_cli({"check", "paper/fig3", "--set", "controller={law: formation, c: 4}", "--set",
               "graph.edges=[[0, 1, 3], [1, 2, 4], [2, 0, 5]]"},
              folder.path());
  EXPECT_EQ(fine.err.find("triangle"), std::string::npos) << fine.err;
}

// ---------------------------------------------------------------- render and list

TEST(CliRender, RedrawsARunAtTheAskedSize) {
  TempFolder folder("render");
  run_ok(folder.path(), {"paper/fig2", "-o", "o", "--no-png", "-q"});
  ASSERT_FALSE(fs::exists(folder.path() / "o" / "trajectory.png"));
  CliResult result = run_cli({"render", "o", "--no-crop"}, folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  auto size = png_size(folder.path() / "o" / "trajectory.png");
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(*size, (std::pair{1200u, 900u}));

  result = run_cli({"render", "o", "-o", "small.png", "--width", "320", "--height", "200",
                    "--plots", "--no-crop"},
                   folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  size = png_size(folder.path() / "small.png");
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(*size, (std::pair{320u, 200u}));
  EXPECT_TRUE(png_size(folder.path() / "formation_error.png").has_value());
  EXPECT_TRUE(png_size(folder.path() / "headings.png").has_value());
}

TEST(CliRender, CropsToTheContentViewsABoxAndDrawsTheGraphAtChosenTimes) {
  TempFolder folder("render_frame");
  run_ok(folder.path(), {"paper/fig7", "-o", "o", "--no-png", "-q"});
  // By default the map is cropped: as wide as asked, no taller than asked.
  CliResult result = run_cli({"render", "o", "-o", "crop.png"}, folder.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto size = png_size(folder.path() / "crop.png");
  ASSERT_TRUE(size.has_value());
  EXPECT_LE(size->first, 1200u);
  EXPECT_LE(size->second, 900u);
  EXPECT_TRUE(size->first < 1200u || size->second < 900u) << size->first << "x" << size->second;
  // A very wide view makes a short picture.
  result = run_cli({"render", "o", "-o", "wide.png", "--view", "-20,0,20,5"}, folder.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  size = png_size(folder.path() / "wide.png");
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->first, 1200u);
  EXPECT_LT(size->second, 600u);
  result = run_cli({"render", "o", "-o", "edges.png", "--edges-at", "5,10"}, folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(png_size(folder.path() / "edges.png").has_value());
  // Four robots drawn as a density view: a different picture from the paths.
  result = run_cli({"render", "o", "-o", "density.png", "--density-above", "2"}, folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(read_text(folder.path() / "density.png"), read_text(folder.path() / "crop.png"));
  // A time outside the run is bad input: exit 2, one line, nothing written.
  result = run_cli({"render", "o", "-o", "late.png", "--edges-at", "1e6"}, folder.path());
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("--edges-at 1e+06 s is outside the run"), std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(folder.path() / "late.png"));
}

TEST(CliRender, AJpgNameWritesAJpeg) {
  TempFolder folder("render_jpeg");
  run_ok(folder.path(), {"paper/fig2", "-o", "o", "--no-png", "-q"});
  const CliResult result = run_cli({"render", "o", "-o", "fig2.jpg"}, folder.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string bytes = read_text(folder.path() / "fig2.jpg");
  ASSERT_GE(bytes.size(), 3u);
  EXPECT_EQ(bytes.substr(0, 3), std::string("\xFF\xD8\xFF"));  // JPEG, not PNG bytes
}

TEST(CliList, ListsTheShippedNames) {
  TempFolder folder("list");
  const CliResult result = run_cli({"list"}, folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const std::string& name : shipped_names())
    EXPECT_NE(result.out.find(name + " "), std::string::npos) << name << " in\n" << result.out;
}

TEST(CliList, ShippedScenariosComeFromSwarmboxScenariosWhenSet) {
  TempFolder folder("list_env");
  fs::create_directories(folder.path() / "lib" / "mine");
  write_text(folder.path() / "lib" / "mine" / "demo_rendezvous.yaml",
             "# My demo.\n" + read_text(kScenarios / "paper" / "fig2_rendezvous.yaml"));
  const std::string lib = (folder.path() / "lib").string();
  CliResult result = run_cli({"list"}, folder.path(), 60, lib);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("mine/demo"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("My demo."), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find("paper/fig2"), std::string::npos) << result.out;
  result = run_cli({"run", "mine/demo", "-o", "o", "--no-png", "-q"}, folder.path(), 60, lib);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(folder.path() / "o" / "trajectory.csv"));
}

// ---------------------------------------------------------------- --help

TEST(CliHelp, EverySubcommandExplainsItsOptions) {
  TempFolder folder("help");
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"", {"run", "check", "render", "list", "Exit codes"}},
      {"run",
       {"SCENARIO", "--output", "--set", "--physics", "kinematic", "box2d", "--no-png", "--plots",
        "--quiet", "Exit codes"}},
      {"check", {"SCENARIO", "--set", "--physics"}},
      {"render", {"RUN_DIR", "--output", "--width", "--height", "--plots"}},
      {"list", {"shipped"}},
  };
  for (const auto& [command, words] : expected) {
    SCOPED_TRACE(command);
    std::vector<std::string> args;
    if (!command.empty()) args.push_back(command);
    args.push_back("--help");
    const CliResult result = run_cli(args, folder.path());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    for (const std::string& word : words)
      EXPECT_NE(result.out.find(word), std::string::npos) << word << " in\n" << result.out;
  }
}

}  // namespace
}  // namespace swarmbox::test
