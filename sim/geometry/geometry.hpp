// 2-D geometry in doubles, the one set of predicates of the project: the scenario loader
// validates obstacles and footprints with it, the Box2D world turns its convex pieces into
// fixtures, and the RaySensor casts rays against the same pieces (without a b2World).
//
// Every obstacle and every arena wall becomes one or more convex pieces: a circle, or a convex
// polygon of at most 8 vertices (Box2D's limit). Convex polygons with more vertices are split
// into a fan of convex pieces; a simple non-convex polygon is decomposed into triangles by ear
// clipping; a self-intersecting or degenerate polygon is refused with a reason.
//
// Tolerance policy (one for the loader and the world, since both call split_polygon):
// - Sign tests are exact: orientation (the sign of cross()), segment intersection and touching,
//   convexity, point in triangle and point in polygon compare the double result with 0, no
//   epsilon. They are not robust predicates (rounding can decide a nearly degenerate case), but
//   they decide it the same way everywhere, so what the loader accepts the world builds. An
//   epsilon would only move the line between "touching" and "apart" somewhere else.
// - Flatness and closeness are relative, with a floor, both Box2D's, which builds every fixture
//   in floats from the vertices' world coordinates (each rounded by about 6e-8 of its
//   magnitude). For a polygon of size s (the diagonal of its bounding box) and reach
//   r = max(s, its largest |coordinate|):
//   - the polygon, and each convex piece it is split into, needs an area of at least
//     max(kMinPieceArea, kFlatRatio s^2) = max(1e-6 m^2, 1e-6 s^2): below the floor
//     b2PolygonShape::Set aborts (it asserts an area above b2_epsilon = 1.2e-7 m^2), the relative
//     part makes "flat" unit-free;
//   - a vertex closer than kFlatRatio r to the line through its neighbours lies on it: it is
//     dropped (Box2D's hull would drop it, or loop on it and abort), and a piece has none;
//   - no two vertices of a convex piece, so no two consecutive vertices of the polygon, may be
//     closer than max(kMinEdgeLength, kFlatRatio r) = max(5 mm, 1e-6 r): Set welds vertices
//     closer than half of b2_linearSlop (5 mm), and aborts when fewer than 3 are left.
//   Ear clipping passes over ears that would break these rules; a vertex (nearly) on another
//   edge leaves nothing else, so such a polygon is refused: this is what "nearly touching"
//   means here. Box sides and the arena's wall thickness follow the length rule too.
// Sanity limits on the input (coordinates <= 1e6 m, vertex counts) are the loader's
// (scenarios/README.md), not geometry.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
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

/// Smallest area of a polygon or of a convex piece, m^2: b2PolygonShape::Set asserts an area
/// above b2_epsilon (1.2e-7 m^2, computed in floats); this keeps a factor 8 from it.
inline constexpr double kMinPieceArea = 1e-6;
/// A polygon of size s, or one of its pieces, is flat when its area is under kFlatRatio s^2; a
/// vertex closer than kFlatRatio s to the line through its neighbours lies on that line.
inline constexpr double kFlatRatio = 1e-6;

/// The z component of a x b: > 0 when b is counter-clockwise of a.
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool is_finite(const Eigen::Vector2d& v);
/// Shortest edge (or distance between two vertices of a piece) of a shape of `reach` (the larger
/// of its size and its coordinates' magnitude): max(kMinEdgeLength, kFlatRatio reach), m.
double min_edge_length(double reach);
/// Smallest area of a polygon of `size`, or of one of its convex pieces: max(kMinPieceArea,
/// kFlatRatio size^2), m^2.
double min_piece_area(double size);
/// Shoelace area, > 0 for counter-clockwise vertices, m^2.
double polygon_area(std::span<const Eigen::Vector2d> vertices);
/// Even-odd test: is `point` inside the closed polygon (either orientation)?
bool polygon_contains(std::span<const Eigen::Vector2d> vertices, const Eigen::Vector2d& point);
/// Distance from `point` to the segment a-b (a point when a == b), m.
double segment_distance(const Eigen::Vector2d& point, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b);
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
/// convex polygon into a fan, a non-convex one into ear-clipped triangles. Instead, when the
/// polygon cannot be built (fewer than 3 or non-finite vertices, an edge shorter than 5 mm,
/// crossing or touching edges, flat, or only splittable into flat pieces), `error` says so in the
/// loader's words, "expected a <what> whose edges do not cross, got ...", with `what` naming
/// the polygon ("polygon", "footprint polygon").
struct PolygonSplit {
  std::vector<std::vector<Eigen::Vector2d>> pieces;  ///< each counter-clockwise and convex
  std::string error;                                 ///< empty on success
};
PolygonSplit split_polygon(std::vector<Eigen::Vector2d> vertices,
                           std::string_view what = "polygon");

/// Why `vertices` is not one convex piece as it stands (a robot footprint: Box2D takes it
/// vertex for vertex): split_polygon's error, or more than 8 vertices, a concave polygon, a
/// vertex on the line between its neighbours. Empty when it is one.
std::string convex_piece_problem(const std::vector<Eigen::Vector2d>& vertices,
                                 std::string_view what);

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

}  // namespace swarmbox
