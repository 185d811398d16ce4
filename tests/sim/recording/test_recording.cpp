#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "sim/base/errors.hpp"
#include "sim/recording/recording.hpp"
#include "sim/recording/recording_sink.hpp"
#include "tests/temp_folder.hpp"

namespace swarmbox {
namespace {

Recording two_robots() {
  Recording r;
  r.robot_count = 2;
  r.time = {0.0, 0.05};
  r.samples = {{1.0, 2.0, 0.5, 0.0, 0.0, Mode::formation, 0, 0, 0},
               {-1.0, -2.0, -0.5, 0.0, 0.0, Mode::formation, 0, 0, 0},
               {1.1, 2.0, 0.5, 1.0, 0.1, Mode::avoid, 1.0, 0.1, 0.001},
               {-1.1, -2.0, -0.5, -1e-12, 0.0, Mode::formation, 1.0, 0.0, 0.0}};
  return r;
}

/// ctest runs these tests two at a time, and several write a file of the same name (they share
/// on_grid_recording): in a shared /tmp name one test truncated the file another was reading
/// (CI saw "swarmbox_grid.csv:1: empty file"), so each process writes in a folder of its own:
/// `name` inside it.
std::filesystem::path temp_path(const std::string& name) {
  static const test::TempFolder folder("recording");
  return folder.path() / name;
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

TEST(TrajectoryCsv, HasTheDesignHeaderAndRoundTrips) {
  std::ostringstream out;
  write_trajectory_csv(two_robots(), out);
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, text.find('\n')), "t,robot,x,y,theta,u,omega,mode,u_cmd,omega_cmd,slip");
  EXPECT_NE(text.find("0.050000,0,1.100000,2.000000,0.500000,1.000000,0.100000,avoid"),
            std::string::npos);
  EXPECT_EQ(text.find("-0.000000"), std::string::npos);  // no negative zero
  const Recording back = read_trajectory_csv(write_temp("swarmbox_rt.csv", text).string());
  ASSERT_EQ(back.robot_count, 2);
  ASSERT_EQ(back.sample_count(), 2);
  EXPECT_EQ(back.at(1, 0).mode, Mode::avoid);
  EXPECT_DOUBLE_EQ(back.at(1, 1).x, -1.1);
  EXPECT_DOUBLE_EQ(back.at(1, 0).slip, 0.001);
}

TEST(TrajectoryCsv, BadFilesNameTheLine) {
  const auto path = write_temp(
      "swarmbox_bad.csv",
      "t,robot,x,y,theta,u,omega,mode\n0,0,1,2,3,0,0,formation\n0,1,x,2,3,0,0,formation\n");
  try {
    read_trajectory_csv(path.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("swarmbox_bad.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_trajectory_csv("/nonexistent/trajectory.csv"), InputError);
  EXPECT_THROW(read_trajectory_csv(write_temp("swarmbox_empty.csv", "").string()), InputError);
}

/// The message of the InputError reading `text` as a trajectory.csv throws ("" if none).
std::string refusal_of(const std::string& text) {
  try {
    read_trajectory_csv(write_temp("swarmbox_refused.csv", text).string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryCsv, TimeMustStartNonNegativeAndIncrease) {
  const std::string header = "t,robot,x,y,theta,u,omega,mode\n";
  const std::string row = ",0,1,2,3,0,0,formation\n";
  const std::string at = temp_path("swarmbox_refused.csv").string();
  EXPECT_EQ(refusal_of(header + "-0.5" + row), at + ":2: t = -0.5 is negative");
  EXPECT_EQ(refusal_of(header + "0" + row + "0.1" + row + "0.05" + row),
            at + ":4: t = 0.05 does not increase (the sample before is at t = "
                 "0.1)");
  EXPECT_EQ(refusal_of(header + "0" + row + "0" + row),
            at + ":3: t = 0 does not increase (the sample before is at t = 0)");
  EXPECT_EQ(refusal_of(header + "0,0.5,1,2,3,0,0,formation\n"),
            at + ":2: robot must be a whole number from 0, got 0.5");
  EXPECT_EQ(refusal_of(header + "0" + row + "0.1" + row), "");
}

TEST(TrajectoryCsv, CrlfLineEndsReadLikeLf) {
  std::ostringstream lf;
  write_trajectory_csv(two_robots(), lf);
  std::string crlf;
  for (const char c : lf.str()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Recording a = read_trajectory_csv(write_temp("swarmbox_lf.csv", lf.str()).string());
  const Recording b = read_trajectory_csv(write_temp("swarmbox_crlf.csv", crlf).string());
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) EXPECT_EQ(a.samples[k].x, b.samples[k].x);
}

TEST(TrajectoryCsv, MessagesShowInputBoundedAndEscaped) {
  // A 1 MB header came back whole; a NUL or a NEL (U+0085) inside a number was echoed raw.
  const std::string message = refusal_of(std::string(1'000'000, 'h') + "\n");
  EXPECT_LT(message.size(), 300u) << message.substr(0, 300);
  EXPECT_NE(message.find("(1000000 bytes)"), std::string::npos) << message.substr(0, 300);
  EXPECT_NE(refusal_of("t,robot,x,y,theta,u,omega,mode\n0,0,1\xc2\x85,2,3,0,0,formation\n")
                .find("got \"1\\xc2\\x85\""),
            std::string::npos);
}

// ---------------------------------------------------------------- trajectory.h5

/// Three robots, three samples, on the CSV's 1e-6 grid (as read back from trajectory.csv), with
/// a time-varying graph's edges.
Recording on_grid_recording() {
  std::ostringstream out;
  Recording r;
  r.robot_count = 3;
  r.time = {0.0, 0.05, 0.1};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i)
      r.samples.push_back({0.123457 * i - 7.5 * k, 1e-6 * k, 3.141593 * i, 0.5, -0.25 * k,
                           (i + k) % 2 ? Mode::avoid : Mode::formation, 1.000001, -0.000001, 0.0});
  write_trajectory_csv(r, out);
  Recording back = read_trajectory_csv(write_temp("swarmbox_grid.csv", out.str()).string());
  back.formation_error = {1.0 / 3.0, 0.2, 1e-9};  // full doubles: kept as they are
  back.edge_offsets = {0, 2, 3, 6};
  back.edges = {{0, 1}, {1, 2}, {2, 0}, {0, 2}, {1, 0}, {2, 1}};
  return back;
}

void expect_same(const Recording& a, const Recording& b) {
  ASSERT_EQ(a.robot_count, b.robot_count);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.formation_error, b.formation_error);
  EXPECT_EQ(a.robot_ids, b.robot_ids);
  EXPECT_EQ(a.edge_offsets, b.edge_offsets);
  EXPECT_EQ(a.edges, b.edges);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t e = 0; e < a.samples.size(); ++e) {
    const RobotSample &p = a.samples[e], &q = b.samples[e];
    EXPECT_EQ(p.x, q.x) << e;
    EXPECT_EQ(p.y, q.y) << e;
    EXPECT_EQ(p.theta, q.theta) << e;
    EXPECT_EQ(p.u, q.u) << e;
    EXPECT_EQ(p.omega, q.omega) << e;
    EXPECT_EQ(p.mode, q.mode) << e;
    EXPECT_EQ(p.u_cmd, q.u_cmd) << e;
    EXPECT_EQ(p.omega_cmd, q.omega_cmd) << e;
    EXPECT_EQ(p.slip, q.slip) << e;
  }
}

RecordingHeader header_for(const Recording& r) {
  RecordingHeader header;
  header.scenario = "grid";
  header.scenario_robots = r.robot_count;
  header.edges = r.has_edges();
  header.graph = "k_nearest";
  return header;
}

TEST(TrajectoryHdf5, RoundTripsARecordingExactly) {
  const Recording r = on_grid_recording();
  const std::string path = temp_path("swarmbox_rt.h5").string();
  std::filesystem::remove(path);  // of an earlier run of this test
  {
    const auto sink = open_hdf5_sink(path, header_for(r));
    EXPECT_FALSE(std::filesystem::exists(path));  // only the .partial until finish()
    write_recording(*sink, r);
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  RecordingHeader header;
  const Recording back = read_trajectory_hdf5(path, &header);
  expect_same(r, back);
  EXPECT_EQ(header.scenario, "grid");
  EXPECT_EQ(header.graph, "k_nearest");
  EXPECT_EQ(header.scenario_robots, 3);
  // The same Recording from the CSV of the same run: the h5 values sit on its 1e-6 grid.
  std::ostringstream csv;
  write_trajectory_csv(back, csv);
  Recording from_csv = read_trajectory_csv(write_temp("swarmbox_rt2.csv", csv.str()).string());
  from_csv.formation_error = back.formation_error;
  from_csv.edge_offsets = back.edge_offsets;
  from_csv.edges = back.edges;
  expect_same(from_csv, back);
  EXPECT_EQ(read_recording(path).samples.size(), 9u);
}

TEST(TrajectoryHdf5, OffGridValuesLandOnTheCsvGrid) {
  Recording r = on_grid_recording();
  r.samples[4].x = 0.1234565000001;  // just above a half: rounds up, as the CSV's text does
  r.samples[5].y = -2.0000004999;
  const std::string path = temp_path("swarmbox_grid.h5").string();
  write_recording(*open_hdf5_sink(path, header_for(r)), r);
  const Recording back = read_trajectory_hdf5(path);
  EXPECT_EQ(back.samples[4].x, 0.123457);
  EXPECT_EQ(back.samples[5].y, -2.0);
}

TEST(TrajectoryHdf5, BeyondSixteenFloat32KeepsHalfAStep) {
  // Schema 2 stores float32: exact on the CSV's grid below 16 (half a float32 step < 5e-7);
  // beyond, within half a float32 step of it (3.8e-6 at 64-128 m), and exactly the CSV's value
  // when the simulator's own value was a float32 (box2d's positions).
  Recording r = on_grid_recording();
  r.samples[0].x = 100.123457;
  r.samples[1].x = -90.123457;
  r.samples[2].x = static_cast<double>(90.902992f);  // as box2d keeps it
  r.samples[3].omega_cmd = 34.654321;
  const std::string path = temp_path("swarmbox_f32.h5").string();
  write_recording(*open_hdf5_sink(path, header_for(r)), r);
  const Recording back = read_trajectory_hdf5(path);
  EXPECT_NEAR(back.samples[0].x, 100.123457, 3.9e-6);
  EXPECT_NE(back.samples[0].x, 100.123457);  // not the CSV's: float32 cannot hold it
  EXPECT_NEAR(back.samples[1].x, -90.123457, 3.9e-6);
  std::ostringstream csv;
  write_trajectory_csv(r, csv);
  const Recording from_csv =
      read_trajectory_csv(write_temp("swarmbox_f32.csv", csv.str()).string());
  EXPECT_EQ(back.samples[2].x, from_csv.samples[2].x);
  EXPECT_NEAR(back.samples[3].omega_cmd, 34.654321, 1.9e-6);
  for (std::size_t e = 4; e < r.samples.size(); ++e) EXPECT_EQ(back.samples[e].x, r.samples[e].x);
}

TEST(TrajectoryHdf5, ManyBlocksAndAPartialLastOneComeBackInOrder) {
  // 16 robots: 4096 samples a block (the most); 9000 samples = two whole blocks and a part.
  Recording r;
  r.robot_count = 16;
  const int samples = 9000;
  for (int k = 0; k < samples; ++k) {
    r.time.push_back(k / 100.0);  // on the 1e-6 grid, as the reader gives it back
    r.formation_error.push_back(1.0 / (k + 1));
    for (int i = 0; i < r.robot_count; ++i)
      r.samples.push_back({i * 0.01 + k * 1e-6, -i * 0.02, (k % 7) * 0.5, 0.25, -0.125 * (i % 3),
                           (i + k) % 5 ? Mode::formation : Mode::avoid, 0.5, -0.5, 0.0});
  }
  RecordingHeader header = header_for(r);
  header.edges = false;
  const std::string path = temp_path("swarmbox_blocks.h5").string();
  write_recording(*open_hdf5_sink(path, header), r);
  const Recording back = read_trajectory_hdf5(path);
  ASSERT_EQ(back.sample_count(), samples);
  for (std::size_t e = 0; e < r.samples.size(); e += 97) {
    EXPECT_NEAR(back.samples[e].x, r.samples[e].x, 1e-6) << e;
    EXPECT_NEAR(back.samples[e].y, r.samples[e].y, 1e-12) << e;
    EXPECT_EQ(back.samples[e].theta, r.samples[e].theta) << e;
    EXPECT_EQ(back.samples[e].mode, r.samples[e].mode) << e;
    EXPECT_EQ(back.samples[e].omega, r.samples[e].omega) << e;
  }
  EXPECT_EQ(back.time, r.time);
}

TEST(TrajectoryHdf5, ASubsetKeepsItsRobotNumbers) {
  Recording r = on_grid_recording();
  r.robot_ids = {1, 5, 9};
  RecordingHeader header = header_for(r);
  header.scenario_robots = 10;
  header.robot_ids = r.robot_ids;
  const std::string path = temp_path("swarmbox_sub.h5").string();
  write_recording(*open_hdf5_sink(path, header), r);
  const Recording back = read_trajectory_hdf5(path);
  EXPECT_EQ(back.robot_ids, (std::vector<int>{1, 5, 9}));
  EXPECT_EQ(back.robot_id(2), 9);
  expect_same(r, back);
}

TEST(TrajectoryHdf5, AnUnfinishedSinkLeavesNoFile) {
  const Recording r = on_grid_recording();
  const std::string path = temp_path("swarmbox_cut.h5").string();
  std::filesystem::remove(path);
  {
    const auto sink = open_hdf5_sink(path, header_for(r));
    sink->append(0.0, std::span<const RobotSample>(r.samples).subspan(0, 3), r.edges_of(0));
    // destroyed without finish(): as when the run fails
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  {
    const auto csv = open_csv_sink(path + ".csv");
    csv->append(0.0, std::span<const RobotSample>(r.samples).subspan(0, 3), {});
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".csv"));
  EXPECT_FALSE(std::filesystem::exists(path + ".csv.partial"));
}

TEST(TrajectoryHdf5, TheStreamedCsvHasTheBytesOfTheWholeOne) {
  const Recording r = on_grid_recording();
  const std::string path = temp_path("swarmbox_stream.csv").string();
  write_recording(*open_csv_sink(path), r);
  std::ostringstream whole;
  write_trajectory_csv(r, whole);
  std::ifstream in(path, std::ios::binary);
  const std::string streamed((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  EXPECT_EQ(streamed, whole.str());
}

TEST(TrajectoryHdf5, DamagedFilesAreInputErrorsNamingTheFile) {
  const Recording r = on_grid_recording();
  const std::string path = temp_path("swarmbox_bad.h5").string();
  write_recording(*open_hdf5_sink(path, header_for(r)), r);
  std::ifstream in(path, std::ios::binary);
  const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::size_t keep : {whole.size() - 100, whole.size() / 2, std::size_t{8}}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << whole.substr(0, keep);
    try {
      read_trajectory_hdf5(path);
      ADD_FAILURE() << "no error at " << keep;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << "t,robot\n";
  EXPECT_THROW(read_trajectory_hdf5(path), InputError);
  EXPECT_THROW(read_trajectory_hdf5("/nonexistent/trajectory.h5"), InputError);
}

}  // namespace
}  // namespace swarmbox
