// 2-D geometry in doubles, shared by the Box2D world (which turns each piece into a fixture)
// and the RaySensor (which casts rays against the pieces itself, without a b2World).
//
// Every obstacle and every arena wall becomes one or more convex pieces: a circle, or a convex
// polygon of at most 8 vertices (Box2D's limit). Convex polygons with more vertices are split
// into a fan of convex pieces; a simple non-convex polygon is decomposed into triangles by ear
// clipping; a self-intersecting or degenerate polygon is an InputError.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace swarmbox {

/// Axis-aligned bounding box, m.
struct Aabb {
  Eigen::Vector2d min{0.0, 0.0};
  Eigen::Vector2d max{0.0, 0.0};
  bool overlaps(const Aabb& other) const {
    return min.x() <= other.max.x() && other.min.x() <= max.x() && min.y() <= other.max.y() &&
           other.min.y() <= max.y();
  }
};

/// Box2D's b2_maxPolygonVertices.
inline constexpr int kMaxPieceVertices = 8;

/// Box2D's b2_linearSlop: vertices closer than this would be welded by b2PolygonShape::Set, m.
inline constexpr double kMinEdgeLength = 0.005;

bool is_finite(const Eigen::Vector2d& v);
/// Shoelace area, > 0 for counter-clockwise vertices, m^2.
double polygon_area(const std::vector<Eigen::Vector2d>& vertices);
/// The four corners (counter-clockwise) of a box of full `size` turned by `angle` about `center`.
std::vector<Eigen::Vector2d> box_corners(const Eigen::Vector2d& center, const Eigen::Vector2d& size,
                                         double angle);

/// Which wall of the arena a piece is (obstacle pieces are `none`).
enum class Wall { none, bottom, top, left, right };

/// One convex shape in world coordinates.
struct ConvexPiece {
  enum class Kind { circle, polygon };
  Kind kind = Kind::circle;
  Eigen::Vector2d center{0.0, 0.0};  ///< circle centre; polygon: vertex average, m
  double radius = 0.0;               ///< circle radius; polygon: bounding radius about center, m
  int vertex_count = 0;              ///< polygon only
  std::array<Eigen::Vector2d, kMaxPieceVertices> vertices;  ///< counter-clockwise, m
  std::array<Eigen::Vector2d, kMaxPieceVertices> normals;   ///< outward unit edge normals
  Aabb bounds;
  int obstacle = -1;  ///< index into Scenario::obstacles; -1 for a wall or a robot
  Wall wall = Wall::none;
};

/// A circle piece.
ConvexPiece make_circle_piece(const Eigen::Vector2d& center, double radius);
/// A convex polygon piece from 3..8 counter-clockwise, strictly convex vertices.
ConvexPiece make_polygon_piece(const std::vector<Eigen::Vector2d>& ccw_vertices);

/// Splits a simple polygon (either orientation) into convex pieces of at most 8 vertices: a
/// convex polygon into a fan, a non-convex one into ear-clipped triangles. Returns an error
/// text instead when the polygon is degenerate or self-intersecting.
struct PolygonSplit {
  std::vector<std::vector<Eigen::Vector2d>> pieces;  ///< each counter-clockwise and convex
  std::string error;                                 ///< empty on success
};
PolygonSplit split_polygon(std::vector<Eigen::Vector2d> vertices);

/// Distance along a ray (origin + t * unit direction, 0 <= t <= max_distance) to where it enters
/// the piece; nullopt if it misses or starts inside (as Box2D's RayCast does).
std::optional<double> ray_entry_distance(const ConvexPiece& piece, const Eigen::Vector2d& origin,
                                         const Eigen::Vector2d& direction, double max_distance);

/// The same for a circle given by centre and radius.
std::optional<double> ray_circle_entry(const Eigen::Vector2d& center, double radius,
                                       const Eigen::Vector2d& origin,
                                       const Eigen::Vector2d& direction, double max_distance);

/// Signed separation of two convex pieces: > 0 apart (the gap for circle pairs, a lower bound
/// otherwise), < 0 overlapping (a penetration depth estimate), m.
double separation(const ConvexPiece& a, const ConvexPiece& b);

/// A uniform grid over the pieces' bounding boxes, built once: which pieces might lie in a box.
class PieceGrid {
 public:
  PieceGrid() = default;
  /// `cell` is the preferred cell size, m; it grows when the pieces span too many cells.
  PieceGrid(const std::vector<ConvexPiece>& pieces, double cell);
  /// Appends to `out` the index of each piece whose bounding box overlaps `box`, each once,
  /// in increasing order.
  void query(const Aabb& box, std::vector<int>& out) const;
  bool empty() const { return cells_x_ == 0; }

 private:
  std::vector<Aabb> bounds_;  ///< copy of each piece's bounds
  Eigen::Vector2d origin_{0.0, 0.0};
  double cell_ = 1.0;
  int cells_x_ = 0;
  int cells_y_ = 0;
  std::vector<std::int32_t> cell_start_;  ///< CSR offsets, size cells_x_ * cells_y_ + 1
  std::vector<std::int32_t> cell_items_;
};

/// The static obstacles and walls, indexed for "is this footprint clear of them?" — what
/// robots.generate asks of each candidate placement.
class ObstacleIndex {
 public:
  /// `cell`: grid cell size, m (about the size of a footprint plus margin is good).
  explicit ObstacleIndex(std::vector<ConvexPiece> pieces, double cell = 2.0);
  /// True when the footprint keeps at least `margin` metres from every piece. Exact for circle
  /// footprints; for polygons near a polygon's corner it may err on the side of "blocked".
  bool is_clear(const ConvexPiece& footprint, double margin = 0.0) const;
  const std::vector<ConvexPiece>& pieces() const { return pieces_; }

 private:
  std::vector<ConvexPiece> pieces_;
  PieceGrid grid_;
};

}  // namespace swarmbox
