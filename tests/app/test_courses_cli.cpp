// The shipped obstacle courses (scenarios/courses/) and generated obstacle fields through the
// real binary: `check` reports and prints the expanded field, a run folder's scenario.yaml holds
// it and replays it, and a sweep's fields depend on the seed but not on -j.
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/cli_harness.hpp"

namespace swarmbox::test {
namespace {

const std::vector<std::string> kCourses = {"courses/fig3-course", "courses/ring12-course",
                                           "courses/corridor-arena"};

/// The obstacle lines ("  - {circle: ...}") of a resolved scenario.yaml.
std::vector<std::string> obstacle_lines(const std::string& yaml) {
  std::vector<std::string> lines;
  std::istringstream in(yaml);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("obstacles:", 0) == 0) {
      inside = true;
      continue;
    }
    if (inside && !line.empty() && line[0] != ' ') break;
    if (inside && line.rfind("  - {", 0) == 0) lines.push_back(line);
  }
  return lines;
}

TEST(CliCourses, ShippedCoursesCheckAndPrintTheirExpandedFields) {
  TempFolder folder("courses_check");
  std::vector<std::string> args = {"check", "--print"};
  args.insert(args.end(), kCourses.begin(), kCourses.end());
  const CliResult result = run_cli(args, folder.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("fig3-course.yaml: ok"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("obstacles.0.generate: 4 obstacles"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("obstacles.0.generate: 6 obstacles"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("# The next 4 came from obstacles.0.generate: {count: 4"),
            std::string::npos)
      << result.out;
  EXPECT_TRUE(fs::is_empty(folder.path())) << "check must write nothing";
  // Another seed, another field.
  const CliResult other =
      run_cli({"check", "--print", "courses/fig3-course", "--set", "seed=2"}, folder.path());
  ASSERT_EQ(other.exit_code, 0) << other.err;
  const CliResult same = run_cli({"check", "--print", "courses/fig3-course"}, folder.path());
  ASSERT_EQ(same.exit_code, 0) << same.err;
  const auto first = obstacle_lines(same.out);
  EXPECT_EQ(first.size(), 4u) << same.out;
  EXPECT_NE(first, obstacle_lines(other.out));
}

TEST(CliCourses, ARunFolderReplaysItsGeneratedField) {
  TempFolder folder("courses_replay");
  const std::vector<std::string> flags = {"--set", "duration=2", "--no-png", "-q"};
  std::vector<std::string> a = {"run", "courses/fig3-course", "-o", "a"};
  a.insert(a.end(), flags.begin(), flags.end());
  ASSERT_EQ(run_cli(a, folder.path()).exit_code, 0);
  // The written scenario has the obstacles, not the generator: another seed keeps them.
  std::vector<std::string> b = {"run", "a/scenario.yaml", "-o", "b", "--set", "seed=9"};
  b.insert(b.end(), flags.begin() + 2, flags.end());
  const CliResult replay = run_cli(b, folder.path());
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const std::string written = read_text(folder.path() / "a" / "scenario.yaml");
  EXPECT_EQ(obstacle_lines(written).size(), 4u) << written;
  EXPECT_EQ(obstacle_lines(written),
            obstacle_lines(read_text(folder.path() / "b" / "scenario.yaml")));
  EXPECT_EQ(read_text(folder.path() / "a" / "trajectory.csv"),
            read_text(folder.path() / "b" / "trajectory.csv"));
}

TEST(CliCourses, SweepFieldsDependOnTheSeedNotOnJobs) {
  TempFolder folder("courses_sweep");
  const std::vector<std::string> sweep = {"sweep", "courses/fig3-course", "--seeds",     "3",
                                          "--set", "duration=2",          "--save-runs", "-q"};
  for (const char* jobs : {"1", "2"}) {
    std::vector<std::string> args = sweep;
    args.insert(args.end(), {"-j", jobs, "-o", std::string("j") + jobs});
    const CliResult result = run_cli(args, folder.path(), 120);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    // No "nothing in this scenario is random" warning: the field draws on the seed.
    EXPECT_EQ(result.err.find("is random"), std::string::npos) << result.err;
  }
  std::set<std::vector<std::string>> fields;
  for (const char* run : {"r0000", "r0001", "r0002"}) {
    const auto one = read_text(folder.path() / "j1" / "runs" / run / "scenario.yaml");
    const auto two = read_text(folder.path() / "j2" / "runs" / run / "scenario.yaml");
    EXPECT_EQ(obstacle_lines(one).size(), 4u) << run;
    EXPECT_EQ(obstacle_lines(one), obstacle_lines(two)) << run;
    EXPECT_EQ(read_text(folder.path() / "j1" / "runs" / run / "trajectory.csv"),
              read_text(folder.path() / "j2" / "runs" / run / "trajectory.csv"))
        << run;
    fields.insert(obstacle_lines(one));
  }
  EXPECT_EQ(fields.size(), 3u);
}

// Every scenario the repository ships (scenarios/, bench/) still loads: a default that changed
// under a shipped file (bench/swarm10k.yaml kept r_detection after cbf became the default
// strategy) must fail here, not in a user's first command.
TEST(CliCourses, EveryShippedScenarioFilePassesCheck) {
  TempFolder folder("shipped_check");
  std::vector<std::string> args = {"check"};
  const fs::path root = SWARMBOX_SOURCE_DIR;
  std::size_t files = 0;
  for (const char* dir : {"scenarios", "bench"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      if (entry.path().extension() != ".yaml") continue;
      args.push_back(entry.path().string());
      ++files;
    }
  }
  ASSERT_GE(files, 9u);
  const CliResult result = run_cli(args, folder.path());
  EXPECT_EQ(result.exit_code, 0) << result.err << result.out;
  EXPECT_TRUE(fs::is_empty(folder.path())) << "check must write nothing";
}

TEST(CliCourses, AnImpossibleFieldIsBadInputNamingTheKey) {
  TempFolder folder("courses_bad");
  const CliResult result = run_cli({"run", "courses/fig3-course", "--set",
                                    "obstacles.0.generate.count=60", "-o", "o", "--no-png", "-q"},
                                   folder.path());
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("obstacles.0.generate: could not place 60 obstacles of 0.4 to 2.5 m"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(folder.path() / "o"));
}

}  // namespace
}  // namespace swarmbox::test
