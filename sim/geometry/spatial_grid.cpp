#include "sim/geometry/spatial_grid.hpp"

#include <cmath>
#include <limits>

namespace swarmbox {

void SpatialGrid::build(std::span<const Eigen::Vector2d> points, double target_per_cell) {
  points_ = points;
  const int n = static_cast<int>(points.size());
  Eigen::Vector2d lo(std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (n == 0) lo = hi = Eigen::Vector2d::Zero();
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(1e-9);
  // Cell size from density, then capped so the grid never holds more than ~4n + 16 cells
  // (one far outlier must not make a huge grid).
  const double area = extent.x() * extent.y();
  cell_ = std::sqrt(area * target_per_cell / std::max(1, n));
  const double max_cells = 4.0 * n + 16.0;
  cell_ = std::max({cell_, 1e-6, extent.x() / max_cells, extent.y() / max_cells});
  while ((std::floor(extent.x() / cell_) + 1) * (std::floor(extent.y() / cell_) + 1) > max_cells)
    cell_ *= 1.5;
  origin_ = lo;
  columns_ = static_cast<int>(extent.x() / cell_) + 1;
  rows_ = static_cast<int>(extent.y() / cell_) + 1;
  const std::size_t cells = static_cast<std::size_t>(columns_) * rows_;

  cell_start_.assign(cells + 1, 0);
  point_cell_.resize(n);
  for (int i = 0; i < n; ++i) {
    int cx = 0, cy = 0;
    point_cell_[i] = static_cast<int>(cell_of(points[i], cx, cy));
    ++cell_start_[point_cell_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  sorted_.resize(n);
  for (int i = 0; i < n; ++i) sorted_[fill_[point_cell_[i]]++] = i;  // index order within a cell
}

std::int64_t SpatialGrid::cell_of(const Eigen::Vector2d& p, int& cx, int& cy) const {
  cx = std::clamp(static_cast<int>((p.x() - origin_.x()) / cell_), 0, columns_ - 1);
  cy = std::clamp(static_cast<int>((p.y() - origin_.y()) / cell_), 0, rows_ - 1);
  return static_cast<std::int64_t>(cy) * columns_ + cx;
}

int SpatialGrid::nearest(int index, int k, std::span<int> out) const {
  const int n = static_cast<int>(points_.size());
  k = std::min(k, n - 1);
  if (k <= 0) return 0;
  const Eigen::Vector2d& p = points_[index];
  int cx = 0, cy = 0;
  cell_of(p, cx, cy);
  // Best-k list sorted by (distance^2, index), kept by insertion.
  constexpr int kMaxK = 64;
  double best_d2[kMaxK];
  int found = 0;
  auto consider = [&](int j) {
    const double d2 = (points_[j] - p).squaredNorm();
    if (found == k && (d2 > best_d2[k - 1] || (d2 == best_d2[k - 1] && j > out[k - 1]))) return;
    int slot = found < k ? found++ : k - 1;
    while (slot > 0 && (best_d2[slot - 1] > d2 || (best_d2[slot - 1] == d2 && out[slot - 1] > j))) {
      best_d2[slot] = best_d2[slot - 1];
      out[slot] = out[slot - 1];
      --slot;
    }
    best_d2[slot] = d2;
    out[slot] = j;
  };
  const int max_ring = std::max(columns_, rows_);
  for (int ring = 0; ring <= max_ring; ++ring) {
    for (int y = cy - ring; y <= cy + ring; ++y) {
      if (y < 0 || y >= rows_) continue;
      const bool edge_row = (y == cy - ring || y == cy + ring);
      for (int x = cx - ring; x <= cx + ring; x += (edge_row || ring == 0) ? 1 : 2 * ring) {
        if (x < 0 || x >= columns_) continue;
        const int cell = y * columns_ + x;
        for (int s = cell_start_[cell]; s < cell_start_[cell + 1]; ++s)
          if (sorted_[s] != index) consider(sorted_[s]);
      }
    }
    // Every point outside rings 0..ring is at least ring * cell away from p.
    if (found == k) {
      const double reach = ring * cell_;
      if (best_d2[k - 1] <= reach * reach) break;
    }
  }
  return found;
}

void SpatialGrid::nearest_of_each(std::span<int> out) const {
  for (int i = 0; i < static_cast<int>(points_.size()); ++i)
    if (nearest(i, 1, out.subspan(static_cast<std::size_t>(i), 1)) == 0) out[i] = -1;
}

}  // namespace swarmbox
