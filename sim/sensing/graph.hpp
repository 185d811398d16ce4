// The communication graph of Section II-B with the paper's g_ij semantics: an edge (i, j) means
// robot i hears robot j. Stored as compressed rows (CSR): neighbours(i) lists whom i hears, with
// each edge's equilibrium squared distance c_ij. complete / ring / edges are static; k_nearest
// and disk are recomputed from positions every step (linear in n): disk through a SpatialGrid,
// k_nearest from each robot's candidate list, the grid searched only every few steps (update()).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/base/worker_pool.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox {

class CommunicationGraph {
 public:
  /// Throws InputError for edges naming robots that do not exist.
  explicit CommunicationGraph(const Scenario& scenario);

  bool time_varying() const { return kind_ == GraphKind::k_nearest || kind_ == GraphKind::disk; }

  /// Recomputes a time-varying graph for these positions; a no-op for static graphs.
  void update(std::span<const Eigen::Vector2d> positions);
  /// Splits update()'s k-nearest searches over `pool` (nullptr = the calling thread alone);
  /// every row is the same either way. The pool must outlive the graph's updates.
  void use_pool(WorkerPool* pool) { pool_ = pool; }

  int robot_count() const { return robot_count_; }
  std::span<const int> neighbours(int i) const {
    return {targets_.data() + offsets_[i], targets_.data() + offsets_[i + 1]};
  }
  /// Squared equilibrium distance of each edge of neighbours(i), m^2.
  std::span<const double> edge_c(int i) const {
    return {edge_c_.data() + offsets_[i], edge_c_.data() + offsets_[i + 1]};
  }
  /// Desired distance of each edge of neighbours(i), m: the edge's own spacing, else sqrt(c).
  std::span<const double> edge_spacing(int i) const {
    return {edge_spacing_.data() + offsets_[i], edge_spacing_.data() + offsets_[i + 1]};
  }
  /// The most neighbours a robot can ever have in this graph (also after update()).
  std::size_t most_neighbours() const { return most_neighbours_; }
  std::size_t edge_count() const { return targets_.size(); }
  /// Index of robot i's first edge in the graph's edge order (for per-edge data).
  std::size_t row_start(int i) const { return static_cast<std::size_t>(offsets_[i]); }

 private:
  void finish_rows();
  /// k_nearest: every row from the grid (hinted by the rows before), then each robot's
  /// candidate list for the steps to come (see update()).
  void rebuild_candidates(std::span<const Eigen::Vector2d> positions);

  GraphKind kind_;
  int robot_count_ = 0;
  int k_ = 0;
  double disk_radius_ = 0.0;
  double default_c_ = 0.0;
  double default_spacing_ = 0.0;  // sqrt(default_c_)
  std::size_t most_neighbours_ = 0;
  std::vector<int> offsets_;          // size n + 1
  std::vector<int> targets_;          // heard robots, row by row
  std::vector<double> edge_c_;        // per edge
  std::vector<double> edge_spacing_;  // per edge
  SpatialGrid grid_;
  std::vector<int> scratch_;
  WorkerPool* pool_ = nullptr;
  bool rows_filled_ = false;  // k_nearest: targets_ holds the rows of an earlier update
  // k_nearest candidate lists (update()): robot i's are candidates_[i * slots_ ...], count
  // candidate_count_[i] (-1: more than slots_, so it searches the grid), all robots within
  // its k-th distance + 4 skin_ at anchor_, the positions when they were made.
  std::vector<Eigen::Vector2d> anchor_;
  std::vector<int> candidates_;
  std::vector<int> candidate_count_;
  std::vector<double> kth_distance_;  // per robot, at the last rebuild
  // rebuild_candidates(): robot i's gathered robots wide_[i * 3 slots_ ...], count
  // wide_count_[i] (-1: too many), all within wide_reach_[i].
  std::vector<int> wide_;
  std::vector<int> wide_count_;
  std::vector<double> wide_reach_;
  std::size_t slots_ = 0;
  double skin_ = 0.0;
  bool candidates_ready_ = false;
  bool any_overflow_ = false;
};

/// Assumption 1 of the paper, as `check` reports it.
struct GraphReport {
  bool time_varying = false;
  std::size_t edges = 0;
  bool balanced = false;            ///< in-degree == out-degree at every vertex
  bool strongly_connected = false;  ///< every robot reaches every other along edges
  bool weakly_connected = false;
};

/// Analyses the graph as it is at the initial poses.
GraphReport analyse_graph(const Scenario& scenario);

/// Warnings `check` prints about a law asked for something it cannot do (docs/reproduction.md #4):
/// e.g. a complete graph of more than 3 robots asked to hold one spacing, or Assumption 1 broken.
std::vector<std::string> feasibility_warnings(const Scenario& scenario, const GraphReport& report);

}  // namespace swarmbox
