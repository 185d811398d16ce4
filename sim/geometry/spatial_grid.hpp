// SpatialGrid: a uniform bucket grid over robot positions, rebuilt every step in O(n) (counting
// sort). It answers k-nearest and radius queries in O(1) expected per robot, which keeps the
// time-varying graphs (k_nearest, disk) and the separation metrics linear in the robot count.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace swarmbox {

class SpatialGrid {
 public:
  /// Rebuilds the grid over `points`. `target_per_cell` sets the cell size from the point
  /// density (about that many points per cell on average). No allocation once capacity is warm.
  void build(std::span<const Eigen::Vector2d> points, double target_per_cell = 2.0);

  /// The k nearest other points of point `index`, nearest first; ties broken by lower index.
  /// Writes min(k, n - 1) indices into `out` (which must hold k) and returns how many.
  int nearest(int index, int k, std::span<int> out) const;

  /// out[i] = the nearest other point of every point i (ties: lower index), -1 with one point.
  void nearest_of_each(std::span<int> out) const;

  /// Calls visit(j) for every other point j with ||p_j - p_index|| <= radius, in index order
  /// within a cell (deterministic).
  template <class Visit>
  void for_each_within(int index, double radius, Visit&& visit) const;

  double cell_size() const { return cell_; }

 private:
  std::int64_t cell_of(const Eigen::Vector2d& p, int& cx, int& cy) const;

  std::span<const Eigen::Vector2d> points_;
  Eigen::Vector2d origin_{0.0, 0.0};
  double cell_ = 1.0;
  int columns_ = 1;
  int rows_ = 1;
  std::vector<int> cell_start_;  // size columns*rows + 1
  std::vector<int> sorted_;      // point indices sorted by cell
  std::vector<int> point_cell_;  // cell index of each point
  std::vector<int> fill_;        // scratch for the counting sort
};

template <class Visit>
void SpatialGrid::for_each_within(int index, double radius, Visit&& visit) const {
  const Eigen::Vector2d& p = points_[index];
  const double radius2 = radius * radius;
  const int x0 = std::max(0, static_cast<int>((p.x() - radius - origin_.x()) / cell_));
  const int x1 = std::min(columns_ - 1, static_cast<int>((p.x() + radius - origin_.x()) / cell_));
  const int y0 = std::max(0, static_cast<int>((p.y() - radius - origin_.y()) / cell_));
  const int y1 = std::min(rows_ - 1, static_cast<int>((p.y() + radius - origin_.y()) / cell_));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const int cell = cy * columns_ + cx;
      for (int s = cell_start_[cell]; s < cell_start_[cell + 1]; ++s) {
        const int j = sorted_[s];
        if (j != index && (points_[j] - p).squaredNorm() <= radius2) visit(j);
      }
    }
  }
}

}  // namespace swarmbox
