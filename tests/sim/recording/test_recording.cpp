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

}  // namespace
}  // namespace swarmbox
