// End-to-end: every malformed input to the real binary exits with code 2, prints one line on
// stderr naming the file (and for file errors the line), and writes nothing to the output folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "tests/app/cli_harness.hpp"
#include "tests/file_size_limit.hpp"

namespace swarmbox::test {
namespace {

// Line numbers below refer to this file.
const std::string kValid =
    "name: t\n"             // 1
    "duration: 1.0\n"       // 2
    "dt: 0.01\n"            // 3
    "physics: kinematic\n"  // 4
    "robots:\n"             // 5
    "  poses:\n"            // 6
    "    - [0, 0, 0]\n"     // 7
    "    - [3, 0, 0]\n"     // 8
    "    - [0, 3, 0]\n"     // 9
    "graph: ring\n"         // 10
    "controller:\n"         // 11
    "  law: formation\n"    // 12
    "  c: 4.0\n";           // 13

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string random_bytes() {
  std::mt19937 generator(7);
  std::string bytes = std::string("\x00\xff\xfe", 3);
  for (int k = 0; k < 300; ++k) bytes += static_cast<char>(generator() & 0xff);
  return bytes;
}

struct BadInput {
  std::string label;
  std::string file_text;           ///< written to bad.yaml unless empty and !write_file
  bool write_file = true;          ///< false: the case sets up its own inputs
  std::vector<std::string> args;   ///< the binary's arguments ("-o out" is added for run)
  std::vector<std::string> needs;  ///< substrings of the one stderr line
  std::string line_pattern;        ///< regex the stderr line must match, e.g. bad.yaml:13:\d+:
};

std::ostream& operator<<(std::ostream& os, const BadInput& c) {
  return os << c.label;
}

std::vector<BadInput> bad_inputs() {
  const std::vector<std::string> run = {"run", "bad.yaml"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = run;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  return {
      {"yaml_syntax_error",
       replaced("    - [0, 0, 0]\n", "    - [0, 0, 0\n"),
       true,
       run,
       {"YAML syntax error"},
       R"(^bad\.yaml:\d+:\d+: )"},
      {"unknown_key_with_suggestion",
       replaced("  c: 4.0", "  cc: 4.0"),
       true,
       run,
       {"controller.cc", "unknown key", "did you mean `c`"},
       R"(^bad\.yaml:13:3: )"},
      {"wrong_type",
       replaced("  c: 4.0", "  c: eight"),
       true,
       run,
       {"controller.c", "expected a number", "eight"},
       R"(^bad\.yaml:13:6: )"},
      {"unknown_law",
       replaced("law: formation", "law: flocking"),
       true,
       run,
       {"controller.law", "flocking", "rendezvous"},
       R"(^bad\.yaml:12:\d+: )"},
      {"missing_robots",
       replaced("robots:\n  poses:\n    - [0, 0, 0]\n    - [3, 0, 0]\n    - [0, 3, 0]\n", ""),
       true,
       run,
       {"robots", "missing"},
       R"(^bad\.yaml:1:\d+: )"},
      {"negative_dt",
       replaced("dt: 0.01", "dt: -0.01"),
       true,
       run,
       {"dt", "-0.01"},
       R"(^bad\.yaml:3:\d+: )"},
      {"zero_dt", replaced("dt: 0.01", "dt: 0"), true, run, {"dt", "> 0"}, R"(^bad\.yaml:3:\d+: )"},
      {"nan",
       replaced("  c: 4.0", "  c: .nan"),
       true,
       run,
       {"controller.c", "finite"},
       R"(^bad\.yaml:13:\d+: )"},
      {"infinity",
       replaced("dt: 0.01", "dt: .inf"),
       true,
       run,
       {"dt", "finite"},
       R"(^bad\.yaml:3:\d+: )"},
      {"edge_names_missing_robot",
       replaced("graph: ring", "graph: {edges: [[0, 1], [1, 7]]}"),
       true,
       run,
       {"graph.edges", "robot 7", "3 robots"},
       R"(^bad\.yaml:10:\d+: )"},
      {"pose_with_two_numbers",
       replaced("    - [3, 0, 0]", "    - [3, 0]"),
       true,
       run,
       {"robots.poses.1", "2 numbers"},
       R"(^bad\.yaml:8:\d+: )"},
      {"duplicate_key",
       kValid + "dt: 0.02\n",
       true,
       run,
       {"dt", "duplicate"},
       R"(^bad\.yaml:14:\d+: )"},
      {"tab_indentation",
       replaced("  law: formation", "\tlaw: formation"),
       true,
       run,
       {"tab"},
       R"(^bad\.yaml:12:\d+: )"},
      {"top_level_list", "- 1\n- 2\n", true, run, {"expected a map"}, R"(^bad\.yaml:1:\d+: )"},
      {"absurd_step_count",
       replaced("duration: 1.0", "duration: 1e7"),
       true,
       run,
       {"steps"},
       R"(^bad\.yaml:\d+:\d+: )"},
      {"deeply_nested",
       "name: " + std::string(100000, '[') + std::string(100000, ']') + "\n",
       true,
       run,
       {"YAML syntax error"},
       R"(^bad\.yaml:1:\d+: )"},
      {"empty_file", "", true, run, {"empty"}, R"(^bad\.yaml:1:\d+: )"},
      {"binary_file", random_bytes(), true, run, {"text file"}, R"(^bad\.yaml:1:\d+: )"},
      {"missing_file", "", false, {"run", "nope.yaml"}, {"nope.yaml", "no such file"}, ""},
      {"directory_instead_of_file", "", false, {"run", "adir.yaml"}, {"adir.yaml", "folder"}, ""},
      {"unknown_shipped_name",
       "",
       false,
       {"run", "paper/fig99"},
       {"paper/fig99", "paper/fig2", "swarmbox list"},
       ""},
      {"set_without_equals",
       kValid,
       true,
       with({"--set", "controller.c"}),
       {"--set controller.c", "'='"},
       ""},
      {"set_empty_path", kValid, true, with({"--set", "=3"}), {"--set =3", "empty key path"}, ""},
      {"set_unknown_path",
       kValid,
       true,
       with({"--set", "controller.zz=3"}),
       {"--set controller.zz=3", "unknown key"},
       ""},
      {"set_bad_value",
       kValid,
       true,
       with({"--set", "controller.c=abc"}),
       {"--set controller.c=abc", "expected a number"},
       ""},
      {"set_nan", kValid, true, with({"--set", "dt=nan"}), {"--set dt=nan", "finite"}, ""},
      {"set_index_out_of_range",
       kValid,
       true,
       with({"--set", "robots.poses.5.0=1"}),
       {"robots.poses.5", "0 to 3 (3 appends"},
       ""},
      {"bad_flag", kValid, true, with({"--bogus"}), {"--bogus", "swarmbox run --help"}, ""},
      {"plots_without_png",
       kValid,
       true,
       with({"--plots", "--no-png"}),
       {"--plots", "--no-png"},
       ""},
      {"bad_physics", kValid, true, with({"--physics", "foo"}), {"--physics", "foo"}, ""},
      {"two_scenarios_for_run", kValid, true, with({"other.yaml"}), {"other.yaml"}, ""},
      // A start overlap is found by the loader, at the pose: the override that moved it ...
      {"overlap_on_box2d",
       kValid,
       true,
       with({"--physics", "box2d", "--set", "robots.poses.1.0=0.1"}),
       {"robots 0 and 1 overlap"},
       R"(^--set robots\.poses\.1\.0=0\.1: robots\.poses\.1: robots 0 and 1 overlap at the )"
       R"(start \(distance 0\.10 m < 0\.40 m\)$)"},
      {"check_overlap_on_box2d",
       kValid,
       true,
       {"check", "bad.yaml", "--physics", "box2d", "--set", "robots.poses.1.0=0.1"},
       {"robots 0 and 1 overlap"},
       R"(^--set robots\.poses\.1\.0=0\.1: robots\.poses\.1: robots 0 and 1 overlap)"},
      // ... or the file's line of the first robot of the pair.
      {"overlap_in_file_on_box2d",
       replaced("    - [3, 0, 0]", "    - [0.3, 0, 0]"),
       true,
       with({"--set", "physics=box2d"}),
       {"robots 0 and 1 overlap"},
       R"(^bad\.yaml:7:7: robots\.poses\.0: robots 0 and 1 overlap at the start )"},
      {"check_overlap_in_file_on_box2d",
       replaced("    - [3, 0, 0]", "    - [0.3, 0, 0]"),
       true,
       {"check", "bad.yaml", "--physics", "box2d"},
       {"robots 0 and 1 overlap"},
       R"(^bad\.yaml:7:7: robots\.poses\.0: robots 0 and 1 overlap at the start )"},
      {"obstacle_the_world_cannot_build",
       kValid + "obstacles:\n  - {polygon: [[10, 10], [11, 10], [11, 10.003], [10, 11]]}\n",
       true,
       {"check", "bad.yaml"},
       {"shorter than 0.005 m"},
       R"(^bad\.yaml:15:15: obstacles\.0\.polygon: expected a polygon with no edge shorter )"
       R"(than 0\.005 m )"},
      {"check_invalid_file",
       replaced("  c: 4.0", "  c: eight"),
       true,
       {"check", "bad.yaml"},
       {"controller.c"},
       R"(^bad\.yaml:13:6: )"},
      {"check_with_bad_set",
       kValid,
       true,
       {"check", "bad.yaml", "--set", "controller.c=-1"},
       {"--set controller.c=-1", "controller.c"},
       ""},
      {"check_without_file", "", false, {"check"}, {"SCENARIO", "swarmbox check --help"}, ""},
      {"render_missing_folder", "", false, {"render", "nope"}, {"nope", "run folder"}, ""},
      {"render_empty_folder",
       "",
       false,
       {"render", "emptyrun"},
       {"emptyrun", "trajectory.csv"},
       ""},
      {"render_bad_width", "", false, {"render", "emptyrun", "--width", "5"}, {"--width"}, ""},
      {"render_bad_extension",
       "",
       false,
       {"render", "emptyrun", "-o", "map.bmp"},
       {"map.bmp", "unknown image format '.bmp'", ".png or .jpg"},
       ""},
      {"render_bad_view",
       "",
       false,
       {"render", "emptyrun", "--view", "0,0,5"},
       {"--view 0,0,5", "4 numbers"},
       ""},
      {"render_empty_view",
       "",
       false,
       {"render", "emptyrun", "--view", "0,0,5,-1"},
       {"--view", "y1 > y0"},
       ""},
      // Typos on the command line are corrected the way the loader corrects keys.
      {"option_typo",
       kValid,
       true,
       with({"--plot"}),
       {"unknown option --plot", "did you mean --plots?", "swarmbox run --help"},
       "^swarmbox: run: "},
      {"option_typo_with_value",
       kValid,
       true,
       with({"--physic", "box2d"}),
       {"unknown option --physic", "did you mean --physics?"},
       "^swarmbox: run: "},
      {"shipped_name_typo",
       "",
       false,
       {"run", "paper/fig33"},
       {"paper/fig33", "did you mean paper/fig3?"},
       ""},
      {"sweep_plot_typo",
       kValid,
       true,
       {"sweep", "bad.yaml", "--plot", "formation_eror", "-o", "out"},
       {"--plot formation_eror: not a metric, did you mean formation_error?"},
       ""},
      {"sweep_param_key_typo",
       kValid,
       true,
       {"sweep", "bad.yaml", "--param", "controler.c=4,8", "-o", "out"},
       {"--param controler.c=4,8: controler: unknown key", "did you mean `controller`?"},
       "^--param "},
      {"command_typo", "", false, {"rn"}, {"unknown command `rn`", "did you mean `run`?"}, ""},
      // A duplicate key is the file's mistake, even when a --set gives the same key.
      {"duplicate_key_with_set",
       kValid + "duration: 2.0\n",
       true,
       with({"--set", "duration=1"}),
       {"duration: duplicate key (first given on line 2)"},
       R"(^bad\.yaml:14:1: duration: duplicate key)"},
      // Names: bounded (the folder name must fit), and what they echo bounded too.
      {"name_too_long",
       replaced("name: t", "name: " + std::string(300, 'a')),
       true,
       run,
       {"expected a name of at most 64 bytes", "got 300 bytes", "... (300 bytes)"},
       R"(^bad\.yaml:1:7: name: )"},
      {"check_name_too_long",
       replaced("name: t", "name: " + std::string(300, 'a')),
       true,
       {"check", "bad.yaml"},
       {"at most 64 bytes"},
       R"(^bad\.yaml:1:7: name: )"},
      // Input echoed in a message is escaped: a NEL (U+0085) inside a number is not a number.
      {"next_line_inside_a_number",
       replaced("  c: 4.0", "  c: \"4\xc2\x85.0\""),
       true,
       run,
       {"got \"4\\xc2\\x85.0\""},
       R"(^bad\.yaml:13:)"},
      {"no_command", "", false, {}, {"command", "swarmbox --help"}, ""},
      {"unknown_command", "", false, {"bogus"}, {"bogus", "run, check"}, ""},
  };
}

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsTwoWithOneLineAndWritesNothing) {
  const BadInput& c = GetParam();
  TempFolder folder(c.label);
  if (c.write_file) write_text(folder.path() / "bad.yaml", c.file_text);
  fs::create_directories(folder.path() / "adir.yaml");
  fs::create_directories(folder.path() / "emptyrun");
  std::vector<std::string> args = c.args;
  const bool is_run = !args.empty() && args[0] == "run";
  if (is_run) args.insert(args.begin() + 1, {"-o", "out"});

  const CliResult result = run_cli(args, folder.path());

  EXPECT_EQ(result.exit_code, 2) << result.err;
  const std::vector<std::string> lines = result.err_lines();
  ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << result.err;
  for (const std::string& needed : c.needs)
    EXPECT_NE(lines[0].find(needed), std::string::npos)
        << "expected \"" << needed << "\" in: " << lines[0];
  if (!c.line_pattern.empty()) {
    EXPECT_TRUE(std::regex_search(lines[0], std::regex(c.line_pattern)))
        << "expected " << c.line_pattern << " in: " << lines[0];
  }
  EXPECT_TRUE(result.out.empty()) << result.out;
  // Nothing written: neither the -o folder nor the default out/ exists afterwards.
  EXPECT_FALSE(fs::exists(folder.path() / "out")) << "output written for bad input";
  EXPECT_TRUE(fs::is_empty(folder.path() / "emptyrun"));
}

INSTANTIATE_TEST_SUITE_P(Cli, CliBadInput, ::testing::ValuesIn(bad_inputs()),
                         [](const auto& info) { return info.param.label; });

TEST(CliBadInput, ManyProblemsOfOneFileAreReportedTogetherEachWithItsLine) {
  TempFolder folder("many");
  std::string text = replaced("dt: 0.01", "dt: -1");
  text.replace(text.find("  c: 4.0"), 8, "  c: eight");
  write_text(folder.path() / "bad.yaml", text);
  const CliResult result = run_cli({"run", "bad.yaml", "-o", "out"}, folder.path());
  EXPECT_EQ(result.exit_code, 2);
  const std::vector<std::string> lines = result.err_lines();
  ASSERT_EQ(lines.size(), 2u) << result.err;
  EXPECT_EQ(lines[0].rfind("bad.yaml:3:", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("bad.yaml:13:", 0), 0u) << lines[1];
  EXPECT_FALSE(fs::exists(folder.path() / "out"));
}

TEST(CliBadInput, CheckReportsTheValidFilesAndStillExitsTwo) {
  TempFolder folder("check_mixed");
  write_text(folder.path() / "good.yaml", kValid);
  write_text(folder.path() / "bad.yaml", replaced("  c: 4.0", "  c: eight"));
  const CliResult result = run_cli({"check", "good.yaml", "bad.yaml"}, folder.path());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.out.find("good.yaml: ok"), std::string::npos) << result.out;
  ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
  EXPECT_EQ(result.err_lines()[0].rfind("bad.yaml:13:6:", 0), 0u) << result.err;
}

TEST(CliBadInput, ARunThatBlowsUpIsARuntimeFailureAndWritesNothing) {
  // c = 1e12 makes exp(c - |d|^2) overflow: the run stops with exit code 1, not a NaN file.
  TempFolder folder("blowup");
  write_text(folder.path() / "s.yaml", kValid);
  const CliResult result =
      run_cli({"run", "s.yaml", "-o", "out", "--set", "controller.c=1e12"}, folder.path());
  EXPECT_EQ(result.exit_code, 1) << result.err;
  ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
  EXPECT_EQ(result.err.rfind("swarmbox: run failed: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("non-finite"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(folder.path() / "out"));
}

/// Everything in `dir`, by name.
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CliBadInput, AFullDiskIsARuntimeFailureNamingTheFileAndLeavesNoTemporaryFile) {
  TempFolder folder("disk_full");
  write_text(folder.path() / "s.yaml", kValid);
  CliResult result;
  {
    const FileSizeLimit limit(4096);  // trajectory.csv of kValid is larger
    result = run_cli({"run", "s.yaml", "-o", "out", "--no-png"}, folder.path());
  }
  EXPECT_EQ(result.exit_code, 1) << result.err;
  ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
  EXPECT_EQ(result.err_lines()[0],
            "swarmbox: run failed: cannot write out/trajectory.csv: File too large");
  // No file, and not even the folder the run made for them (nor its lock file).
  EXPECT_FALSE(fs::exists(folder.path() / "out"));
}

TEST(CliBadInput, AnOutputFileThatCannotBeReplacedIsARuntimeFailure) {
  TempFolder folder("output_is_folder");
  write_text(folder.path() / "s.yaml", kValid);
  fs::create_directories(folder.path() / "out" / "summary.json");
  const CliResult result = run_cli({"run", "s.yaml", "-o", "out", "--no-png"}, folder.path());
  EXPECT_EQ(result.exit_code, 1) << result.err;
  ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
  EXPECT_EQ(result.err_lines()[0],
            "swarmbox: run failed: cannot write out/summary.json: Is a directory");
  // trajectory.csv was written before; summary.json's temporary file is gone.
  EXPECT_EQ(names_in(folder.path() / "out"),
            (std::vector<std::string>{"summary.json", "trajectory.csv"}));
}

TEST(CliBadInput, AnOutputPathThroughAFileIsBadInputFoundBeforeTheRun) {
  TempFolder folder("out_is_file");
  write_text(folder.path() / "s.yaml", kValid);
  write_text(folder.path() / "taken", "x");
  for (const char* output : {"taken", "taken/sub"}) {
    const CliResult result = run_cli({"run", "s.yaml", "-o", output, "--no-png"}, folder.path());
    EXPECT_EQ(result.exit_code, 2) << output << ": " << result.err;
    ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
    EXPECT_NE(result.err.find(output), std::string::npos) << result.err;
    EXPECT_EQ(read_text(folder.path() / "taken"), "x");
  }
}

TEST(CliBadInput, BadInputLeavesAnExistingOutputFolderUntouched) {
  TempFolder folder("existing_out");
  write_text(folder.path() / "s.yaml", kValid);
  ASSERT_EQ(run_cli({"run", "s.yaml", "-o", "o", "--no-png", "-q"}, folder.path()).exit_code, 0);
  const std::string csv = read_text(folder.path() / "o" / "trajectory.csv");
  const std::string summary = read_text(folder.path() / "o" / "summary.json");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "s.yaml", "-o", "o", "--set", "dt=0"},
        std::vector<std::string>{"run", "s.yaml", "-o", "o", "--set", "controller.c=1e12"}}) {
    const CliResult result = run_cli(args, folder.path());
    EXPECT_NE(result.exit_code, 0);
    EXPECT_EQ(read_text(folder.path() / "o" / "trajectory.csv"), csv);
    EXPECT_EQ(read_text(folder.path() / "o" / "summary.json"), summary);
    EXPECT_FALSE(fs::exists(folder.path() / "o" / "trajectory.png"));
  }
}

TEST(CliBadInput, RenderOfACorruptedRunNamesTheFileAndLine) {
  TempFolder folder("render_corrupt");
  write_text(folder.path() / "s.yaml", kValid);
  ASSERT_EQ(run_cli({"run", "s.yaml", "-o", "o", "--no-png", "-q"}, folder.path()).exit_code, 0);
  const fs::path csv = folder.path() / "o" / "trajectory.csv";
  const std::string text = read_text(csv);
  // Cut the file in the middle of its 6th line.
  std::size_t at = 0;
  for (int k = 0; k < 5; ++k) at = text.find('\n', at) + 1;
  write_text(csv, text.substr(0, at + 3));
  CliResult result = run_cli({"render", "o"}, folder.path());
  EXPECT_EQ(result.exit_code, 2) << result.err;
  ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
  EXPECT_NE(result.err.find("o/trajectory.csv:6:"), std::string::npos) << result.err;

  write_text(csv, text);
  write_text(folder.path() / "o" / "scenario.yaml",
             read_text(folder.path() / "o" / "scenario.yaml") + "garbage: 1\n");
  result = run_cli({"render", "o"}, folder.path());
  EXPECT_EQ(result.exit_code, 2) << result.err;
  ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
  EXPECT_NE(result.err.find("o/scenario.yaml:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("garbage"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(folder.path() / "o" / "trajectory.png"));
}

TEST(CliBadInput, RenderFailureIsReportedAsARenderFailure) {
  TempFolder folder("render_fail");
  write_text(folder.path() / "s.yaml", kValid);
  ASSERT_EQ(run_cli({"run", "s.yaml", "-o", "o", "--no-png", "-q"}, folder.path()).exit_code, 0);
  const CliResult result = run_cli({"render", "o", "-o", "nodir/x.png"}, folder.path());
  EXPECT_EQ(result.exit_code, 1) << result.err;
  ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
  EXPECT_EQ(result.err.rfind("swarmbox: render failed: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("nodir"), std::string::npos) << result.err;
}

TEST(CliBadInput, APngThatCannotBeWrittenNamesTheFileAndLeavesNoTemporaryFile) {
  TempFolder folder("png_fail");
  write_text(folder.path() / "s.yaml", kValid);
  ASSERT_EQ(run_cli({"run", "s.yaml", "-o", "o", "--no-png", "-q"}, folder.path()).exit_code, 0);
  fs::create_directories(folder.path() / "o" / "taken.png");
  const CliResult result = run_cli({"render", "o", "-o", "o/taken.png"}, folder.path());
  EXPECT_EQ(result.exit_code, 1) << result.err;
  ASSERT_EQ(result.err_lines().size(), 1u) << result.err;
  EXPECT_EQ(result.err_lines()[0],
            "swarmbox: render failed: cannot write o/taken.png: Is a directory");
  EXPECT_EQ(
      names_in(folder.path() / "o"),
      (std::vector<std::string>{"scenario.yaml", "summary.json", "taken.png", "trajectory.csv"}));
}

TEST(CliBadInput, CheckOfSeveralFilesSaysWhichFileABadSetWasRejectedFor) {
  TempFolder folder("check_set_many");
  write_text(folder.path() / "a.yaml", kValid);
  write_text(folder.path() / "b.yaml", kValid);
  const CliResult result = run_cli({"check", "a.yaml", "b.yaml", "--set", "dt=0"}, folder.path());
  EXPECT_EQ(result.exit_code, 2);
  const std::vector<std::string> lines = result.err_lines();
  ASSERT_EQ(lines.size(), 2u) << result.err;
  EXPECT_EQ(lines[0].rfind("a.yaml: --set dt=0: dt:", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("b.yaml: --set dt=0: dt:", 0), 0u) << lines[1];
}

}  // namespace
}  // namespace swarmbox::test
