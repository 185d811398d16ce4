#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "sim/base/errors.hpp"
#include "sim/recording/recording.hpp"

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

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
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
  const std::string at = (std::filesystem::temp_directory_path() / "swarmbox_refused.csv").string();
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

}  // namespace
}  // namespace swarmbox
