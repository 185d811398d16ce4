#include "sim/geometry/spatial_grid.hpp"

#include <cassert>
#include <limits>

namespace swarmbox {

namespace {

/// Offers point j at squared distance d2 to the best-k list (best_d2, out)[0, found), kept
/// sorted by (distance^2, index): ties go to the lower index, so every search gives the same rows.
inline void keep_best(double* best_d2, std::span<int> out, int& found, int k, int j, double d2) {
  if (found == k && (d2 > best_d2[k - 1] || (d2 == best_d2[k - 1] && j > out[k - 1]))) return;
  int slot = found < k ? found++ : k - 1;
  while (slot > 0 && (best_d2[slot - 1] > d2 || (best_d2[slot - 1] == d2 && out[slot - 1] > j))) {
    best_d2[slot] = best_d2[slot - 1];
    out[slot] = out[slot - 1];
    --slot;
  }
  best_d2[slot] = d2;
  out[slot] = j;
}

}  // namespace

void SpatialGrid::lay_cells(const Eigen::Vector2d& lo, const Eigen::Vector2d& extent, double cell) {
  cell_ = cell;
  origin_ = lo;
  columns_ = static_cast<int>(extent.x() / cell_) + 1;
  rows_ = static_cast<int>(extent.y() / cell_) + 1;
  points_.clear();
  next_.clear();
}

void SpatialGrid::link(int index) {
  const Eigen::Vector2d& p = points_[static_cast<std::size_t>(index)];
  const std::size_t cell = static_cast<std::size_t>(row_of(p.y())) * columns_ + column_of(p.x());
  next_.push_back(-1);
  if (tail_[cell] < 0)
    head_[cell] = index;
  else
    next_[static_cast<std::size_t>(tail_[cell])] = index;
  tail_[cell] = index;
}

void SpatialGrid::build(std::span<const Eigen::Vector2d> points, double target_per_cell) {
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
  double cell = std::sqrt(area * target_per_cell / std::max(1, n));
  const double max_cells = 4.0 * n + 16.0;
  cell = std::max({cell, 1e-6, extent.x() / max_cells, extent.y() / max_cells});
  while ((std::floor(extent.x() / cell) + 1) * (std::floor(extent.y() / cell) + 1) > max_cells)
    cell *= 1.5;
  lay_cells(lo, extent, cell);
  points_.assign(points.begin(), points.end());
  // Packed cell by cell: count, prefix sums (cell_start_[c] = the end of cell c), then place
  // the points from the last down, so that each cell's run is in index order and
  // cell_start_[c] ends at its beginning.
  packed_ = true;
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cell_start_.assign(cells + 1, 0);
  cell_of_.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector2d& p = points_[i];
    const int c = row_of(p.y()) * columns_ + column_of(p.x());
    cell_of_[i] = c;
    ++cell_start_[static_cast<std::size_t>(c)];
  }
  for (std::size_t c = 1; c < cells; ++c) cell_start_[c] += cell_start_[c - 1];
  cell_start_[cells] = n;
  packed_index_.resize(points_.size());
  packed_points_.resize(points_.size());
  for (int i = n - 1; i >= 0; --i) {
    const auto slot =
        static_cast<std::size_t>(--cell_start_[static_cast<std::size_t>(cell_of_[i])]);
    packed_index_[slot] = i;
    packed_points_[slot] = points_[static_cast<std::size_t>(i)];
  }
}

void SpatialGrid::start(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double cell,
                        std::size_t max_cells) {
  assert(cell > 0.0 && max_cells > 0);
  const Eigen::Vector2d extent = (max - min).cwiseMax(1e-9);
  const double most = static_cast<double>(max_cells);
  cell = std::max({cell, extent.x() / most, extent.y() / most});
  while ((std::floor(extent.x() / cell) + 1) * (std::floor(extent.y() / cell) + 1) > most)
    cell *= 1.5;
  lay_cells(min, extent, cell);
  packed_ = false;
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  head_.assign(cells, -1);
  tail_.assign(cells, -1);
}

int SpatialGrid::insert(const Eigen::Vector2d& point) {
  assert(!packed_);  // (start() first)
  points_.push_back(point);
  const int index = static_cast<int>(points_.size()) - 1;
  link(index);
  return index;
}

double SpatialGrid::unexplored_distance(const Eigen::Vector2d& p, int cx, int cy, int ring) const {
  // A point of a column left of column c has x < origin + c cell (the border cells also hold
  // the points beyond the grid, which are farther still); rounding is covered by the slack.
  double reach = std::numeric_limits<double>::infinity();
  if (cx - ring > 0) reach = std::min(reach, p.x() - (origin_.x() + (cx - ring) * cell_));
  if (cx + ring < columns_ - 1)
    reach = std::min(reach, origin_.x() + (cx + ring + 1) * cell_ - p.x());
  if (cy - ring > 0) reach = std::min(reach, p.y() - (origin_.y() + (cy - ring) * cell_));
  if (cy + ring < rows_ - 1) reach = std::min(reach, origin_.y() + (cy + ring + 1) * cell_ - p.y());
  // Never less than the ring's own width (p may sit in a border cell but outside the grid).
  return std::max(reach - 1e-9 * cell_, ring * cell_);
}

int SpatialGrid::nearest(int index, int k, std::span<int> out) const {
  const int n = static_cast<int>(points_.size());
  k = std::min(k, n - 1);
  if (k <= 0) return 0;
  const Eigen::Vector2d& p = points_[static_cast<std::size_t>(index)];
  const int cx = column_of(p.x()), cy = row_of(p.y());
  // Best-k list sorted by (distance^2, index), kept by insertion.
  constexpr int kMaxK = 64;
  double best_d2[kMaxK];
  int found = 0;
  auto consider = [&](int j, const Eigen::Vector2d& q) {
    if (j == index) return;
    const double d2 = (q - p).squaredNorm();
    keep_best(best_d2, out, found, k, j, d2);
  };
  const int max_ring = std::max(columns_, rows_);
  for (int ring = 0; ring <= max_ring; ++ring) {
    for (int y = cy - ring; y <= cy + ring; ++y) {
      if (y < 0 || y >= rows_) continue;
      const bool edge_row = (y == cy - ring || y == cy + ring);
      if (edge_row || ring == 0) {
        const int x0 = std::max(0, cx - ring), x1 = std::min(columns_ - 1, cx + ring);
        if (x0 <= x1) for_each_in_row(y, x0, x1, consider);
        continue;
      }
      if (cx - ring >= 0) for_each_in_row(y, cx - ring, cx - ring, consider);
      if (cx + ring < columns_) for_each_in_row(y, cx + ring, cx + ring, consider);
    }
    // Every point outside rings 0..ring lies beyond one of the sides of the square they cover
    // that still has cells outside it (at least ring * cell away from p, often more).
    if (found == k) {
      const double reach = unexplored_distance(p, cx, cy, ring);
      if (best_d2[k - 1] <= reach * reach) break;
    }
  }
  return found;
}

int SpatialGrid::nearest(int index, int k, std::span<int> out, std::span<const int> hint) const {
  const int n = static_cast<int>(points_.size());
  constexpr int kMaxK = 64;
  if (k <= 0 || k > n - 1 || k > kMaxK || static_cast<int>(hint.size()) != k)
    return nearest(index, k, out);
  const Eigen::Vector2d& p = points_[static_cast<std::size_t>(index)];
  double reach2 = 0.0;
  for (const int j : hint) {
    if (j < 0 || j >= n || j == index) return nearest(index, k, out);
    reach2 = std::max(reach2, (points_[static_cast<std::size_t>(j)] - p).squaredNorm());
  }
  // Slack so that rounding in the cell and distance tests can drop no point the hint's
  // farthest ties with; points beyond it only cost a comparison.
  const double reach = std::sqrt(reach2) * (1.0 + 1e-9) + 1e-12;
  double best_d2[kMaxK];
  int found = 0;
  const double limit2 = reach * reach;
  const auto consider = [&](int j, const Eigen::Vector2d& q) {
    if (j == index) return;
    const double d2 = (q - p).squaredNorm();
    if (d2 > limit2) return;
    keep_best(best_d2, out, found, k, j, d2);
  };
  // Each row of cells only as wide as the disc of radius `reach` is there.
  const int y0 = row_of(p.y() - reach), y1 = row_of(p.y() + reach);
  for (int cy = y0; cy <= y1; ++cy) {
    const double half = row_half_width(p, limit2, cy);
    for_each_in_row(cy, column_of(p.x() - half), column_of(p.x() + half), consider);
  }
  if (found < k) return nearest(index, k, out);  // (cannot happen: the hint's points are near)
  return found;
}

void SpatialGrid::nearest_of_each(std::span<const Eigen::Vector2d> points, std::span<int> out) {
  const int n = static_cast<int>(points.size());
  if (n > kDirectUpTo) {
    build(points);
    nearest_of_each(out);
    return;
  }
  // Every pair once, (a, b) with a < b in order: each point meets its candidates in increasing
  // index, so keeping only a strictly nearer one breaks ties to the lower index as nearest()
  // does, and d2 is the grid's (q - p).squaredNorm() (the same for p - q: negation is exact).
  double best_d2[kDirectUpTo];
  const auto offer = [&](int i, int j, double d2) {
    int& best = out[static_cast<std::size_t>(i)];
    if (best < 0 || d2 < best_d2[i]) {
      best = j;
      best_d2[i] = d2;
    }
  };
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = -1;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const double d2 =
          (points[static_cast<std::size_t>(b)] - points[static_cast<std::size_t>(a)]).squaredNorm();
      offer(a, b, d2);
      offer(b, a, d2);
    }
}

void SpatialGrid::nearest_of_each(std::span<int> out) const {
  for (int i = 0; i < static_cast<int>(points_.size()); ++i)
    if (nearest(i, 1, out.subspan(static_cast<std::size_t>(i), 1)) == 0) out[i] = -1;
}

}  // namespace swarmbox
