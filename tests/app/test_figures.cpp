// app/figures.cpp: the title of a run's figures names the avoidance strategy that ran.
#include <string>

#include <gtest/gtest.h>

#include "app/figures.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox::test {
namespace {

std::string title_of(const std::string& avoidance) {
  const std::string text =
      "name: t\nduration: 1\nrobots:\n  poses: [[0, 0, 0], [2, 0, 0]]\ngraph: complete\n"
      "controller: {law: rendezvous}\n" +
      avoidance;
  return app::render_scene_of(load_scenario_text(text, "t.yaml"), Metrics{}).title;
}

TEST(FigureTitle, NamesTheAvoidanceStrategyThatRan) {
  EXPECT_EQ(title_of(""), "t \xe2\x80\x94 rendezvous (6), box2d");
  EXPECT_EQ(title_of("avoidance: {}\n"), "t \xe2\x80\x94 rendezvous (6), box2d, cbf avoidance");
  EXPECT_EQ(title_of("avoidance: {strategy: paper}\n"),
            "t \xe2\x80\x94 rendezvous (6), box2d, avoidance (14)");
}

}  // namespace
}  // namespace swarmbox::test
