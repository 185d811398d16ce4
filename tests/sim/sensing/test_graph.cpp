// The communication graph: the paper's g_ij semantics, the time-varying graphs against brute
// force, and Assumption 1 as `check` reports it.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "sim/base/errors.hpp"
#include "sim/base/worker_pool.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/sensing/graph.hpp"

namespace swarmbox {
namespace {

Scenario robots(int n) {
  Scenario s;
  for (int i = 0; i < n; ++i) s.poses.push_back({static_cast<double>(i), 0.0, 0.0});
  return s;
}

std::vector<int> row(const CommunicationGraph& g, int i) {
  const auto r = g.neighbours(i);
  return {r.begin(), r.end()};
}

TEST(Graph, RingMeansRobotIHearsTheNextOne) {
  Scenario s = robots(4);
  s.graph.kind = GraphKind::ring;
  const CommunicationGraph g(s);
  EXPECT_EQ(row(g, 0), std::vector<int>{1});
  EXPECT_EQ(row(g, 3), std::vector<int>{0});
  const GraphReport report = analyse_graph(s);
  EXPECT_TRUE(report.balanced);
  EXPECT_TRUE(report.strongly_connected);
}

TEST(Graph, CompleteHearsEveryOther) {
  Scenario s = robots(4);
  s.graph.kind = GraphKind::complete;
  const CommunicationGraph g(s);
  EXPECT_EQ(row(g, 2), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(g.edge_count(), 12u);
}

TEST(Graph, ExplicitEdgesWithSpacingsAndUndirected) {
  Scenario s = robots(3);
  s.controller.c = 4.0;
  s.graph.kind = GraphKind::edges;
  s.graph.edges = {{0, 1, 3.0}, {1, 2}};
  const CommunicationGraph directed(s);
  EXPECT_EQ(row(directed, 0), std::vector<int>{1});
  EXPECT_EQ(row(directed, 2), std::vector<int>{});
  EXPECT_DOUBLE_EQ(directed.edge_c(0)[0], 9.0);  // spacing 3 m -> c = 9 m^2
  EXPECT_DOUBLE_EQ(directed.edge_c(1)[0], 4.0);
  const GraphReport report = analyse_graph(s);
  EXPECT_FALSE(report.balanced);
  EXPECT_FALSE(report.strongly_connected);
  EXPECT_TRUE(report.weakly_connected);
  s.graph.undirected = true;
  const CommunicationGraph both(s);
  EXPECT_EQ(row(both, 1), (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(both.edge_c(1)[0], 9.0);  // the reverse edge keeps its spacing
  EXPECT_TRUE(analyse_graph(s).strongly_connected);
  EXPECT_TRUE(analyse_graph(s).balanced);
}

TEST(Graph, EdgeNamingAMissingRobotIsAnInputError) {
  Scenario s = robots(3);
  s.graph.kind = GraphKind::edges;
  s.graph.edges = {{0, 5}};
  EXPECT_THROW(CommunicationGraph{s}, InputError);
}

std::vector<Eigen::Vector2d> random_points(int n, unsigned seed, double spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng));
  p.emplace_back(spread * 40, spread * 40);  // a far outlier must not break the grid
  return p;
}

TEST(SpatialGrid, NearestMatchesBruteForce) {
  const auto points = random_points(2000, 7, 30.0);
  SpatialGrid grid;
  grid.build(points);
  std::vector<int> got(5);
  for (int i = 0; i < static_cast<int>(points.size()); i += 37) {
    std::vector<std::pair<double, int>> all;
    for (int j = 0; j < static_cast<int>(points.size()); ++j)
      if (j != i) all.emplace_back((points[j] - points[i]).squaredNorm(), j);
    std::sort(all.begin(), all.end());
    ASSERT_EQ(grid.nearest(i, 5, got), 5);
    for (int r = 0; r < 5; ++r) EXPECT_EQ(got[r], all[r].second) << "point " << i << " rank " << r;
  }
}

TEST(Graph, KNearestAndDiskMatchBruteForce) {
  const auto points = random_points(1500, 11, 20.0);
  Scenario s;
  for (const auto& p : points) s.poses.push_back({p.x(), p.y(), 0.0});
  s.graph.kind = GraphKind::k_nearest;
  s.graph.k = 4;
  const CommunicationGraph knn(s);
  s.graph.kind = GraphKind::disk;
  s.graph.radius = 1.5;
  const CommunicationGraph disk(s);
  for (int i = 0; i < static_cast<int>(points.size()); i += 13) {
    std::vector<std::pair<double, int>> all;
    std::vector<int> within;
    for (int j = 0; j < static_cast<int>(points.size()); ++j) {
      if (j == i) continue;
      const double d2 = (points[j] - points[i]).squaredNorm();
      all.emplace_back(d2, j);
      if (d2 <= 1.5 * 1.5) within.push_back(j);
    }
    std::sort(all.begin(), all.end());
    const std::vector<int> expected_knn{all[0].second, all[1].second, all[2].second, all[3].second};
    EXPECT_EQ(row(knn, i), expected_knn);
    EXPECT_EQ(row(disk, i), within);
  }
  EXPECT_TRUE(knn.time_varying());
}

TEST(Graph, KNearestFollowsThePositions) {
  Scenario s = robots(4);  // on a line at x = 0, 1, 2, 3
  s.graph.kind = GraphKind::k_nearest;
  s.graph.k = 1;
  CommunicationGraph g(s);
  EXPECT_EQ(row(g, 3), std::vector<int>{2});
  std::vector<Eigen::Vector2d> moved{{0, 0}, {1, 0}, {2, 0}, {0.2, 0}};
  g.update(moved);
  EXPECT_EQ(row(g, 3), std::vector<int>{0});
}

// update() searches the grid only every few steps and in between picks each row from the robot's
// candidate list (all robots within its k-th distance + 4 skin when the list was made). Every
// row must still be the brute-force one, (distance, index) order, ties included: robots walking
// a little each step (lists reused), now and then one jumping far (lists rebuilt), a lattice
// (equal distances), and a tight cluster whose lists overflow (those rows search the grid), on
// the calling thread and split over a pool.
TEST(Graph, KNearestRowsFromCandidateListsMatchBruteForceOverManyUpdates) {
  std::mt19937_64 rng(21);
  std::vector<Eigen::Vector2d> start = random_points(1400, 3, 20.0);
  for (int x = 0; x < 10; ++x)  // a lattice: ties
    for (int y = 0; y < 10; ++y) start.emplace_back(30.0 + 0.5 * x, 0.5 * y);
  for (int c = 0; c < 60; ++c)  // a cluster of 60 within 0.05 m: more than 4 k + 8 in reach
    start.emplace_back(-30.0 + 0.05 * std::cos(c), 0.05 * std::sin(c * 1.7));
  const int n = static_cast<int>(start.size());
  for (const int threads : {1, 2}) {
    WorkerPool pool(threads);
    for (const int k : {1, 4, 7, 12}) {  // (12: more than the branchless selection takes)
      Scenario s;
      for (const auto& p : start) s.poses.push_back({p.x(), p.y(), 0.0});
      s.graph.kind = GraphKind::k_nearest;
      s.graph.k = k;
      CommunicationGraph g(s);
      g.use_pool(&pool);
      std::vector<Eigen::Vector2d> at = start;
      std::normal_distribution<double> walk(0.0, 0.01);
      for (int update = 0; update < 40; ++update) {
        for (Eigen::Vector2d& p : at) p += Eigen::Vector2d(walk(rng), walk(rng));
        if (update % 9 == 8) at[static_cast<std::size_t>(update) % 1400] += Eigen::Vector2d(3, -2);
        if (update == 20)  // the lattice returns to exact ties
          for (int q = 0; q < 100; ++q)
            at[1400 + static_cast<std::size_t>(q)] = {30.0 + 0.5 * (q / 10), 0.5 * (q % 10)};
        g.update(at);
        for (int i = 0; i < n; i += (update % 5 == 0 ? 1 : 17)) {
          std::vector<std::pair<double, int>> all;
          for (int j = 0; j < n; ++j)
            if (j != i) all.emplace_back((at[j] - at[i]).squaredNorm(), j);
          std::partial_sort(all.begin(), all.begin() + k, all.end());
          std::vector<int> expected;
          for (int r = 0; r < k; ++r) expected.push_back(all[static_cast<std::size_t>(r)].second);
          ASSERT_EQ(row(g, i), expected)
              << "robot " << i << " update " << update << " k " << k << " threads " << threads;
        }
      }
    }
  }
}

TEST(GraphFeasibility, WarnsWhenACompleteGraphOfFourMustHoldOneSpacing) {
  Scenario s = robots(4);
  s.graph.kind = GraphKind::complete;
  s.controller.set_law("formation");
  const auto warnings = feasibility_warnings(s, analyse_graph(s));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("complete graph of 4"), std::string::npos);
  s.graph.kind = GraphKind::ring;
  EXPECT_TRUE(feasibility_warnings(s, analyse_graph(s)).empty());
  s.graph.kind = GraphKind::complete;
  s.controller.set_law("rendezvous");  // a point needs no spacing
  EXPECT_TRUE(feasibility_warnings(s, analyse_graph(s)).empty());
}

}  // namespace
}  // namespace swarmbox
