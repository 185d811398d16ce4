#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "sim/run/formation_metrics.hpp"

namespace swarmbox {
namespace {

TEST(GroupDiameter, MatchesBruteForce) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 5.0);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < 300; ++i) p.emplace_back(g(rng), g(rng));
  double brute = 0.0;
  for (const auto& a : p)
    for (const auto& b : p) brute = std::max(brute, (a - b).norm());
  EXPECT_NEAR(group_diameter(p), brute, 1e-12);
  EXPECT_EQ(group_diameter(std::vector<Eigen::Vector2d>{{1, 1}, {1, 1}}), 0.0);
  EXPECT_NEAR(group_diameter(std::vector<Eigen::Vector2d>{{0, 0}, {1, 0}, {2, 0}}), 2.0, 1e-12);
}

TEST(ConvergenceTime, IsTheStartOfTheFinalStretchWithinTolerance) {
  const std::vector<double> t{0, 1, 2, 3, 4};
  EXPECT_EQ(convergence_time(t, std::vector<double>{5, 0.01, 3, 0.02, 0.01}, 0.05), 3.0);
  EXPECT_EQ(convergence_time(t, std::vector<double>{5, 4, 3, 2, 1}, 0.05), std::nullopt);
  EXPECT_EQ(convergence_time(t, std::vector<double>{0, 0, 0, 0, 0}, 0.05), 0.0);
}

TEST(HeadingError, WrapsAgainstTheLawsReference) {
  Scenario s;
  s.controller.set_law("formation_travel");
  s.controller.parameters.set("theta_d", std::numbers::pi / 4);
  const std::vector<double> headings{std::numbers::pi / 4 + 2 * std::numbers::pi, 0.0};
  EXPECT_NEAR(*heading_error(s, headings), std::numbers::pi / 4, 1e-12);
  s.controller.set_law("invariant");
  EXPECT_FALSE(heading_error(s, headings).has_value());
}

TEST(FormationError, UsesEachEdgesOwnSpacing) {
  Scenario s;
  s.poses = {{0, 0, 0}, {3, 0, 0}, {3, 2, 0}};
  s.controller.set_law("formation");
  s.controller.c = 4.0;
  s.graph.kind = GraphKind::edges;
  s.graph.edges = {{0, 1, 3.0}, {1, 2}};
  const CommunicationGraph graph(s);
  const std::vector<Eigen::Vector2d> p{{0, 0}, {3, 0}, {3, 2.5}};
  EXPECT_NEAR(formation_error(s, graph, p, {}), 0.5, 1e-12);  // edge 1-2 is 2.5 m, wants 2 m
  EXPECT_NEAR(default_tolerance(s), 0.1, 1e-12);              // 5 % of the smallest spacing (2 m)
}

}  // namespace
}  // namespace swarmbox
