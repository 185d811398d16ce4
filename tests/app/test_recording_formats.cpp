// End-to-end tests of record.format: hdf5 (trajectory.h5), record.robots and the streamed
// recording: same metrics as trajectory.csv, the graph's edges recorded, render reads either.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/app/cli_harness.hpp"

namespace swarmbox::test {
namespace {

/// A short k-nearest run (time-varying graph), so that edges are recorded.
const char* const kKnearest =
    "name: knn\nduration: 2\ndt: 0.01\nphysics: kinematic\nseed: 3\n"
    "robots:\n  generate: {count: 12, layout: random_disk, radius: 3}\n"
    "graph: {k_nearest: 3}\ncontroller: {law: formation, c: 1}\nrecord: {every: 0.1}\n";

CliResult run_in(const fs::path& cwd, std::vector<std::string> args) {
  args.insert(args.begin(), "run");
  const CliResult result = run_cli(args, cwd);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return result;
}

TEST(RecordFormat, Hdf5GivesTheSameMetricsAndRemovesTheCsv) {
  TempFolder folder("h5_metrics");
  write_text(folder.path() / "knn.yaml", kKnearest);
  run_in(folder.path(), {"knn.yaml", "-o", "csv", "--no-png", "-q"});
  run_in(folder.path(), {"knn.yaml", "-o", "h5", "--no-png", "-q", "--set", "record.format=hdf5"});
  EXPECT_TRUE(fs::is_regular_file(folder.path() / "csv" / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(folder.path() / "csv" / "trajectory.h5"));
  EXPECT_TRUE(fs::is_regular_file(folder.path() / "h5" / "trajectory.h5"));
  EXPECT_FALSE(fs::exists(folder.path() / "h5" / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(folder.path() / "h5" / "trajectory.h5.partial"));
  EXPECT_EQ(without_timing(read_text(folder.path() / "csv" / "summary.json")),
            without_timing(read_text(folder.path() / "h5" / "summary.json")));
  // A csv run into the same folder replaces the h5 (render would read a stale one first).
  run_in(folder.path(), {"knn.yaml", "-o", "h5", "--no-png", "-q"});
  EXPECT_FALSE(fs::exists(folder.path() / "h5" / "trajectory.h5"));
}

TEST(RecordFormat, ASubsetKeepsTheMetricsOfAllRobots) {
  TempFolder folder("h5_subset");
  write_text(folder.path() / "knn.yaml", kKnearest);
  run_in(folder.path(), {"knn.yaml", "-o", "all", "--no-png", "-q"});
  run_in(folder.path(), {"knn.yaml", "-o", "some", "--no-png", "-q", "--set", "record.format=hdf5",
                         "--set", "record.robots=2:12:3"});
  EXPECT_EQ(without_timing(read_text(folder.path() / "all" / "summary.json")),
            without_timing(read_text(folder.path() / "some" / "summary.json")));
  const std::string yaml = read_text(folder.path() / "some" / "scenario.yaml");
  EXPECT_NE(yaml.find("  robots: [2, 5, 8, 11]\n"), std::string::npos) << yaml;
  // render draws the subset.
  const CliResult render = run_cli({"render", "some", "-q"}, folder.path());
  EXPECT_EQ(render.exit_code, 0) << render.err;
  EXPECT_TRUE(fs::is_regular_file(folder.path() / "some" / "trajectory.png"));
}

TEST(RecordFormat, RobotsNeedHdf5AndExistingRobots) {
  TempFolder folder("h5_bad_robots");
  write_text(folder.path() / "knn.yaml", kKnearest);
  const CliResult csv =
      run_cli({"run", "knn.yaml", "-o", "o", "--set", "record.robots=[1, 2]"}, folder.path());
  EXPECT_EQ(csv.exit_code, 2);
  EXPECT_NE(csv.err.find("record.robots needs record.format: hdf5"), std::string::npos) << csv.err;
  const CliResult beyond = run_cli({"run", "knn.yaml", "-o", "o", "--set", "record.format=hdf5",
                                    "--set", "record.robots=[1, 12]"},
                                   folder.path());
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.err.find("robot 12 does not exist"), std::string::npos) << beyond.err;
  const CliResult typo =
      run_cli({"run", "knn.yaml", "-o", "o", "--set", "record.format=hdf"}, folder.path());
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("hdf5"), std::string::npos) << typo.err;
  EXPECT_FALSE(fs::exists(folder.path() / "o" / "trajectory.csv"));
}

TEST(RecordFormat, RenderFromHdf5EqualsRenderFromCsv) {
  TempFolder folder("h5_render");
  write_text(folder.path() / "knn.yaml", kKnearest);
  run_in(folder.path(), {"knn.yaml", "-o", "csv", "--no-png", "-q"});
  run_in(folder.path(), {"knn.yaml", "-o", "h5", "--no-png", "-q", "--set", "record.format=hdf5"});
  for (const char* dir : {"csv", "h5"}) {
    const CliResult render =
        run_cli({"render", dir, "-q", "--html", std::string(dir) + "/replay.html"}, folder.path());
    ASSERT_EQ(render.exit_code, 0) << render.err;
    const CliResult still = run_cli({"render", dir, "-q"}, folder.path());
    ASSERT_EQ(still.exit_code, 0) << still.err;
  }
  // The trajectory map with the k-nearest edges at the end: drawn from the recorded edges for
  // trajectory.h5, recomputed from the poses for trajectory.csv; the same pixels.
  EXPECT_EQ(read_text(folder.path() / "csv" / "trajectory.png"),
            read_text(folder.path() / "h5" / "trajectory.png"));
  EXPECT_EQ(read_text(folder.path() / "csv" / "replay.html"),
            read_text(folder.path() / "h5" / "replay.html"));
}

TEST(RecordFormat, ADamagedHdf5IsRefusedInOneLine) {
  TempFolder folder("h5_damaged");
  write_text(folder.path() / "knn.yaml", kKnearest);
  run_in(folder.path(), {"knn.yaml", "-o", "o", "--no-png", "-q", "--set", "record.format=hdf5"});
  const fs::path file = folder.path() / "o" / "trajectory.h5";
  const std::string whole = read_text(file);
  for (const std::size_t keep : {whole.size() / 2, std::size_t{100}, std::size_t{0}}) {
    write_text(file, whole.substr(0, keep));
    const CliResult render = run_cli({"render", "o", "-q"}, folder.path());
    EXPECT_EQ(render.exit_code, 2) << keep << ": " << render.err;
    ASSERT_EQ(render.err_lines().size(), 1u) << render.err;
    EXPECT_NE(render.err.find("trajectory.h5: "), std::string::npos) << render.err;
  }
  // Garbage in the middle of the samples (the chunks), the header intact.
  std::string damaged = whole;
  for (std::size_t k = whole.size() / 3; k < whole.size() * 2 / 3; ++k) damaged[k] = '\x5a';
  write_text(file, damaged);
  const CliResult render = run_cli({"render", "o", "-q"}, folder.path());
  EXPECT_EQ(render.exit_code, 2) << render.err;
  EXPECT_EQ(render.err_lines().size(), 1u) << render.err;
}

}  // namespace
}  // namespace swarmbox::test
