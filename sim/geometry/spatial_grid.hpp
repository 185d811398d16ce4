// SpatialGrid: the one uniform bucket grid over points. It is filled in one of two ways:
// - build(points): all at once, O(n), the cell size following the point density; the robots'
//   positions every step (k_nearest and disk graphs, separation metrics, the ray sensor's
//   robots) and the start poses (start-overlap check). No allocation once capacity is warm.
//   The points are then also kept packed cell by cell (a counting sort), so that a query reads
//   each row of cells as one contiguous run instead of chasing a linked list through memory.
// - start(min, max, cell) then insert(p) one point at a time: robots.generate's rejection
//   sampling asks whether a candidate is clear of the robots placed so far.
// Points are kept in insertion order (index i = the i-th point); within a cell they are visited
// in index order and cells row by row, so every query visits its points in a fixed order.
// Queries are O(1) expected per point for radii of about the cell size.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace swarmbox {

class SpatialGrid {
 public:
  /// Rebuilds the grid over `points` (copied). `target_per_cell` sets the cell size from the
  /// point density (about that many points per cell on average).
  void build(std::span<const Eigen::Vector2d> points, double target_per_cell = 2.0);

  /// Empties the grid and lays cells over [min, max] for insert(): square cells of `cell` m, or
  /// larger when that would make more than about `max_cells` of them. Points outside [min, max]
  /// may be inserted and queried (they live in the border cells), but cost more to find.
  void start(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double cell,
             std::size_t max_cells);
  /// Adds a point; returns its index.
  int insert(const Eigen::Vector2d& point);

  int size() const { return static_cast<int>(points_.size()); }
  const Eigen::Vector2d& point(int index) const { return points_[static_cast<std::size_t>(index)]; }
  double cell_size() const { return cell_; }

  /// The k nearest other points of point `index`, nearest first; ties broken by lower index.
  /// Writes min(k, n - 1) indices into `out` (which must hold k) and returns how many.
  int nearest(int index, int k, std::span<int> out) const;
  /// The same k nearest, found from a guess: `hint` holds k distinct other points (e.g. the
  /// k nearest of a moment ago), whose farthest bounds the search to the cells within its
  /// distance; every point that near is tried, so the answer (ties included) is that of
  /// nearest(index, k, out). A hint of another size falls back to nearest(index, k, out).
  int nearest(int index, int k, std::span<int> out, std::span<const int> hint) const;

  /// out[i] = the nearest other point of every point i (ties: lower index), -1 with one point.
  void nearest_of_each(std::span<int> out) const;
  /// The same answer as build(points) then nearest_of_each(out), found the cheaper way: up to
  /// kDirectUpTo points by comparing every pair (a small team's grid costs more to build and
  /// search than its n (n - 1) / 2 distances; the grid is then left as it was), else through
  /// the grid.
  void nearest_of_each(std::span<const Eigen::Vector2d> points, std::span<int> out);
  static constexpr int kDirectUpTo = 16;

  /// Calls visit(j) for every other point j with ||p_j - p_index|| <= radius (in the fixed
  /// order above).
  template <class Visit>
  void for_each_within(int index, double radius, Visit&& visit) const {
    const Eigen::Vector2d& p = points_[static_cast<std::size_t>(index)];
    for_each_near(p, radius, [&](int j) {
      if (j != index) visit(j);
    });
  }

  /// Calls visit(j) for every point j with ||p_j - p|| <= radius, `p` anywhere.
  template <class Visit>
  void for_each_near(const Eigen::Vector2d& p, double radius, Visit&& visit) const {
    if (points_.empty()) return;
    const double radius2 = radius * radius;
    const int x0 = column_of(p.x() - radius), x1 = column_of(p.x() + radius);
    const int y0 = row_of(p.y() - radius), y1 = row_of(p.y() + radius);
    const double slack2 = radius2 * (1.0 + 1e-9) + 1e-300;
    for (int cy = y0; cy <= y1; ++cy) {
      const double half = row_half_width(p, slack2, cy);
      for_each_in_row(cy, std::max(x0, column_of(p.x() - half)),
                      std::min(x1, column_of(p.x() + half)), [&](int j, const Eigen::Vector2d& q) {
                        if ((q - p).squaredNorm() <= radius2) visit(j);
                      });
    }
  }

 private:
  /// The column / row holding coordinate v, clamped to the grid (NaN goes to 0).
  int column_of(double v) const { return clamped((v - origin_.x()) / cell_, columns_); }
  int row_of(double v) const { return clamped((v - origin_.y()) / cell_, rows_); }
  static int clamped(double index, int count) {
    return index >= 1.0 ? static_cast<int>(std::min(index, static_cast<double>(count - 1))) : 0;
  }
  /// A lower bound on the distance from p (in cell cx, cy) to every point outside the cells
  /// of rings 0..ring around that cell.
  double unexplored_distance(const Eigen::Vector2d& p, int cx, int cy, int ring) const;
  /// How far along x from p a point of row cy can lie and still be within sqrt(limit2) of p:
  /// the row's points are at least its distance dy from p along y (shrunk a little against
  /// rounding; the border rows also hold points beyond the grid, so there dy = 0).
  double row_half_width(const Eigen::Vector2d& p, double limit2, int cy) const {
    double dy = 0.0;
    if (cy > 0 && cy < rows_ - 1) {
      const double low = origin_.y() + cy * cell_;
      dy = std::max({0.0, low - p.y(), p.y() - (low + cell_)});
      dy = std::max(0.0, dy - 1e-9 * cell_);
    }
    return std::sqrt(std::max(0.0, limit2 - dy * dy));
  }
  void lay_cells(const Eigen::Vector2d& lo, const Eigen::Vector2d& extent, double cell);
  void link(int index);

  /// Calls visit(j, point j) for every point of the cells x0..x1 of row cy, cell by cell and
  /// within a cell in index order (packed: one contiguous run; else the linked lists).
  template <class Visit>
  void for_each_in_row(int cy, int x0, int x1, Visit&& visit) const {
    const std::size_t row = static_cast<std::size_t>(cy) * static_cast<std::size_t>(columns_);
    if (packed_) {
      const int end = cell_start_[row + static_cast<std::size_t>(x1) + 1];
      for (int s = cell_start_[row + static_cast<std::size_t>(x0)]; s < end; ++s)
        visit(packed_index_[static_cast<std::size_t>(s)],
              packed_points_[static_cast<std::size_t>(s)]);
      return;
    }
    for (int cx = x0; cx <= x1; ++cx)
      for (int j = head_[row + static_cast<std::size_t>(cx)]; j >= 0;
           j = next_[static_cast<std::size_t>(j)])
        visit(j, points_[static_cast<std::size_t>(j)]);
  }

  std::vector<Eigen::Vector2d> points_;
  Eigen::Vector2d origin_{0.0, 0.0};
  double cell_ = 1.0;
  int columns_ = 1;
  int rows_ = 1;
  std::vector<int> head_;  // per cell: its first point, -1 when empty
  std::vector<int> tail_;  // per cell: its last point
  std::vector<int> next_;  // per point: the next point of its cell, -1 after the last
  // build()'s packed layout: cell c holds packed_*[cell_start_[c] .. cell_start_[c + 1]).
  bool packed_ = false;
  std::vector<int> cell_start_;                 // per cell, and one past the last
  std::vector<int> packed_index_;               // the points' indices, cell by cell
  std::vector<Eigen::Vector2d> packed_points_;  // and their positions
  std::vector<int> cell_of_;                    // per point: its cell (build's scratch)
};

}  // namespace swarmbox
