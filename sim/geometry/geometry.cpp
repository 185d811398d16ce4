#include "sim/geometry/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace swarmbox {

namespace {

using Eigen::Vector2d;

/// Turn at vertex b of a -> b -> c: > 0 left, < 0 right, 0 straight on.
double turn(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return cross(b - a, c - b);
}

bool segments_intersect(const Vector2d& p1, const Vector2d& p2, const Vector2d& q1,
                        const Vector2d& q2) {
  const double d1 = cross(q2 - q1, p1 - q1);
  const double d2 = cross(q2 - q1, p2 - q1);
  const double d3 = cross(p2 - p1, q1 - p1);
  const double d4 = cross(p2 - p1, q2 - p1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on_segment = [](const Vector2d& a, const Vector2d& b, const Vector2d& p) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
  };
  return (d1 == 0 && on_segment(q1, q2, p1)) || (d2 == 0 && on_segment(q1, q2, p2)) ||
         (d3 == 0 && on_segment(p1, p2, q1)) || (d4 == 0 && on_segment(p1, p2, q2));
}

bool point_in_triangle(const Vector2d& p, const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
}

/// Whether b lies within kFlatRatio * reach of the line through a and c (the collinear rule).
bool nearly_collinear(const Vector2d& a, const Vector2d& b, const Vector2d& c, double reach) {
  return std::abs(turn(a, b, c)) <= kFlatRatio * reach * (c - a).norm();
}

/// Ear clipping of a simple counter-clockwise polygon into triangles. An ear of less than
/// `min_area`, or whose new edge is shorter than `min_length`, is passed over (Box2D could not
/// build it); false when no ear is left.
bool ear_clip(const std::vector<Vector2d>& polygon, double min_area, double min_length,
              std::vector<std::vector<Vector2d>>& out) {
  const double min_turn = 2.0 * min_area;  // turn = twice the ear's area
  std::vector<int> ring(polygon.size());
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = static_cast<int>(i);
  while (ring.size() > 3) {
    const int n = static_cast<int>(ring.size());
    bool clipped = false;
    for (int k = 0; k < n && !clipped; ++k) {
      const Vector2d& a = polygon[ring[(k + n - 1) % n]];
      const Vector2d& b = polygon[ring[k]];
      const Vector2d& c = polygon[ring[(k + 1) % n]];
      if (turn(a, b, c) < min_turn) continue;     // reflex, flat or a sliver: not an ear
      if ((c - a).norm() < min_length) continue;  // Box2D would weld a and c
      bool empty = true;
      for (int m = 0; m < n && empty; ++m) {
        if (m == k || m == (k + n - 1) % n || m == (k + 1) % n) continue;
        const Vector2d& p = polygon[ring[m]];
        if (p != a && p != b && p != c && point_in_triangle(p, a, b, c)) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + k);
      clipped = true;
    }
    if (!clipped) return false;
  }
  const Vector2d& a = polygon[ring[0]];
  const Vector2d& b = polygon[ring[1]];
  const Vector2d& c = polygon[ring[2]];
  if (turn(a, b, c) < min_turn) return false;
  out.push_back({a, b, c});
  return true;
}

std::string metres_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

/// Signed distance from a point to a convex polygon piece (< 0 inside).
double point_polygon_distance(const Vector2d& p, const ConvexPiece& polygon) {
  double inside = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < polygon.vertex_count; ++i)
    inside = std::max(inside, polygon.normals[i].dot(p - polygon.vertices[i]));
  if (inside <= 0.0) return inside;
  double outside = std::numeric_limits<double>::infinity();
  for (int i = 0; i < polygon.vertex_count; ++i)
    outside = std::min(outside, segment_distance(p, polygon.vertices[i],
                                                 polygon.vertices[(i + 1) % polygon.vertex_count]));
  return outside;
}

/// Largest gap between `b` and the edge planes of `a` (the SAT separation along a's normals).
double face_separation(const ConvexPiece& a, const ConvexPiece& b) {
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < a.vertex_count; ++i) {
    double gap = std::numeric_limits<double>::infinity();
    for (int j = 0; j < b.vertex_count; ++j)
      gap = std::min(gap, a.normals[i].dot(b.vertices[j] - a.vertices[i]));
    best = std::max(best, gap);
  }
  return best;
}

}  // namespace

bool is_finite(const Vector2d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

double min_edge_length(double reach) {
  return std::max(kMinEdgeLength, kFlatRatio * reach);
}

double min_piece_area(double size) {
  return std::max(kMinPieceArea, kFlatRatio * size * size);
}

double polygon_area(std::span<const Vector2d> vertices) {
  double twice = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i)
    twice += cross(vertices[i], vertices[(i + 1) % vertices.size()]);
  return 0.5 * twice;
}

bool polygon_contains(std::span<const Vector2d> vertices, const Vector2d& point) {
  bool inside = false;
  const std::size_t n = vertices.size();
  for (std::size_t k = 0, previous = n - 1; k < n; previous = k++) {
    const Vector2d& a = vertices[k];
    const Vector2d& b = vertices[previous];
    if ((a.y() > point.y()) != (b.y() > point.y()) &&
        point.x() < (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double segment_distance(const Vector2d& point, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t =
      length_squared > 0.0 ? std::clamp((point - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (point - (a + t * ab)).norm();
}

std::vector<Vector2d> box_corners(const Vector2d& center, const Vector2d& size, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
  std::vector<Vector2d> corners;
  for (const Vector2d& local :
       {Vector2d(-hx, -hy), Vector2d(hx, -hy), Vector2d(hx, hy), Vector2d(-hx, hy)})
    corners.push_back(center +
                      Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y()));
  return corners;
}

ConvexPiece make_circle_piece(const Vector2d& center, double radius) {
  ConvexPiece piece;
  piece.kind = ConvexPiece::Kind::circle;
  piece.center = center;
  piece.radius = radius;
  piece.bounds = {center - Vector2d(radius, radius), center + Vector2d(radius, radius)};
  return piece;
}

ConvexPiece make_polygon_piece(const std::vector<Vector2d>& ccw_vertices) {
  const int n = static_cast<int>(ccw_vertices.size());
  ConvexPiece piece;
  piece.kind = ConvexPiece::Kind::polygon;
  piece.vertex_count = n;
  Vector2d sum(0.0, 0.0);
  piece.bounds = {ccw_vertices[0], ccw_vertices[0]};
  for (int i = 0; i < n; ++i) {
    piece.vertices[i] = ccw_vertices[i];
    const Vector2d edge = ccw_vertices[(i + 1) % n] - ccw_vertices[i];
    piece.normals[i] = Vector2d(edge.y(), -edge.x()).normalized();
    sum += ccw_vertices[i];
    piece.bounds.min = piece.bounds.min.cwiseMin(ccw_vertices[i]);
    piece.bounds.max = piece.bounds.max.cwiseMax(ccw_vertices[i]);
  }
  piece.center = sum / n;
  for (int i = 0; i < n; ++i)
    piece.radius = std::max(piece.radius, (ccw_vertices[i] - piece.center).norm());
  return piece;
}

PolygonSplit split_polygon(std::vector<Vector2d> v, std::string_view what) {
  PolygonSplit split;
  const std::string a_polygon = "expected a " + std::string(what);
  if (v.size() < 3) {
    split.error = a_polygon + " with at least 3 vertices, got " + std::to_string(v.size());
    return split;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!is_finite(v[i])) {
      split.error =
          a_polygon + " with finite vertices, got vertex " + std::to_string(i) + " not finite";
      return split;
    }
  }
  Vector2d lo = v[0], hi = v[0];
  for (const Vector2d& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double scale = (hi - lo).norm();
  const double reach = std::max({scale, lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()});
  const double min_length = min_edge_length(reach);
  const double min_area = min_piece_area(scale);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t next = (i + 1) % v.size();
    if ((v[next] - v[i]).norm() < min_length) {
      split.error = a_polygon + " with no edge shorter than " + metres_text(min_length) +
                    " m (Box2D welds closer vertices), got vertices " + std::to_string(i) +
                    " and " + std::to_string(next) + " " + metres_text((v[next] - v[i]).norm()) +
                    " m apart";
      return split;
    }
  }
  // Self-intersection: any two non-adjacent edges that touch.
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;
      if (segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) {
        split.error = a_polygon +
                      " whose edges do not cross, got a self-intersecting polygon: edges " +
                      std::to_string(i) + " and " + std::to_string(j) +
                      " cross (list the vertices in order around the boundary)";
        return split;
      }
    }
  const double area = polygon_area(v);
  if (std::abs(area) < min_area) {
    split.error =
        a_polygon + " with a non-zero area, got " +
        (area == 0.0 ? std::string("area 0 (are the vertices collinear?)")
                     : "only " + metres_text(std::abs(area)) + " m^2 for a polygon " +
                           metres_text(scale) + " m across (at least " + metres_text(min_area) +
                           " m^2: Box2D's floats cannot tell thinner from flat)");
    return split;
  }
  if (area < 0) std::reverse(v.begin(), v.end());
  // Drop vertices on a straight line between their neighbours (Box2D's hull drops them too).
  std::vector<Vector2d> clean;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d& a = v[(i + n - 1) % n];
    const Vector2d& c = v[(i + 1) % n];
    if (!nearly_collinear(a, v[i], c, reach)) clean.push_back(v[i]);
  }
  v = std::move(clean);
  if (v.size() < 3) {
    split.error = a_polygon + " with corners Box2D's floats can tell apart, got only " +
                  std::to_string(v.size()) + " off the lines of their neighbours by more than " +
                  metres_text(kFlatRatio * reach) + " m (are the vertices nearly collinear?)";
    return split;
  }
  bool convex = true;
  for (std::size_t i = 0; i < v.size() && convex; ++i)
    convex = turn(v[(i + v.size() - 1) % v.size()], v[i], v[(i + 1) % v.size()]) > 0;
  if (convex) {
    if (v.size() <= static_cast<std::size_t>(kMaxPieceVertices)) {
      split.pieces.push_back(v);
    } else {
      // Fan from vertex 0: each piece is v0 plus up to 7 consecutive vertices.
      for (std::size_t start = 1; start + 1 < v.size();) {
        const std::size_t end = std::min(start + kMaxPieceVertices - 2, v.size() - 1);
        std::vector<Vector2d> piece{v[0]};
        for (std::size_t k = start; k <= end; ++k) piece.push_back(v[k]);
        split.pieces.push_back(std::move(piece));
        start = end;
      }
    }
  } else if (!ear_clip(v, min_area, min_length, split.pieces)) {
    split.pieces.clear();
    split.error = a_polygon + " that splits into convex pieces of at least " +
                  metres_text(min_area) +
                  " m^2, got one whose every split has a thinner sliver (is a vertex nearly on "
                  "another edge?)";
    return split;
  }
  for (const auto& piece : split.pieces) {
    const std::size_t m = piece.size();
    for (std::size_t k = 0; k < m; ++k)
      if (nearly_collinear(piece[(k + m - 1) % m], piece[k], piece[(k + 1) % m], reach)) {
        split.error = a_polygon +
                      " that splits into convex pieces Box2D's floats can tell from flat, got a "
                      "corner at [" +
                      metres_text(piece[k].x()) + ", " + metres_text(piece[k].y()) +
                      "] nearly on the line of its neighbours";
        split.pieces.clear();
        return split;
      }
    for (std::size_t a = 0; a < piece.size(); ++a)
      for (std::size_t b = a + 1; b < piece.size(); ++b)
        if ((piece[b] - piece[a]).norm() < min_length) {
          split.error = a_polygon + " whose convex pieces have no two vertices closer than " +
                        metres_text(min_length) + " m (Box2D welds them), got two " +
                        metres_text((piece[b] - piece[a]).norm()) + " m apart, at [" +
                        metres_text(piece[a].x()) + ", " + metres_text(piece[a].y()) +
                        "] (do two corners nearly meet?)";
          split.pieces.clear();
          return split;
        }
    const double piece_area = polygon_area(piece);
    if (piece_area < min_area) {
      split.error = a_polygon + " that splits into convex pieces of at least " +
                    metres_text(min_area) + " m^2, got a piece of " + metres_text(piece_area) +
                    " m^2 (are some vertices nearly collinear?)";
      split.pieces.clear();
      return split;
    }
  }
  return split;
}

std::string convex_piece_problem(const std::vector<Vector2d>& vertices, std::string_view what) {
  const PolygonSplit split = split_polygon(vertices, what);
  if (!split.error.empty()) return split.error;
  const std::string a_polygon = "expected a convex " + std::string(what);
  if (vertices.size() > static_cast<std::size_t>(kMaxPieceVertices))
    return a_polygon + " with at most 8 vertices (Box2D's limit), got " +
           std::to_string(vertices.size());
  if (split.pieces.size() != 1) return a_polygon + ", got a concave one";
  if (split.pieces[0].size() != vertices.size())
    return a_polygon + " without collinear vertices (Box2D drops them), got " +
           std::to_string(vertices.size()) + " vertices of which " +
           std::to_string(split.pieces[0].size()) + " are corners";
  return {};
}

std::optional<double> ray_circle_entry(const Vector2d& center, double radius,
                                       const Vector2d& origin, const Vector2d& direction,
                                       double max_distance) {
  // Box2D's b2CircleShape::RayCast in doubles: a ray starting inside never hits.
  const Vector2d s = origin - center;
  const double b = s.squaredNorm() - radius * radius;
  const double c = s.dot(direction);
  const double sigma = c * c - b;
  if (sigma < 0.0) return std::nullopt;
  const double t = -(c + std::sqrt(sigma));
  if (t >= 0.0 && t <= max_distance) return t;
  return std::nullopt;
}

std::optional<double> ray_entry_distance(const ConvexPiece& piece, const Vector2d& origin,
                                         const Vector2d& direction, double max_distance) {
  if (piece.kind == ConvexPiece::Kind::circle)
    return ray_circle_entry(piece.center, piece.radius, origin, direction, max_distance);
  // Clip the ray against every edge's half-plane (Box2D's b2PolygonShape::RayCast, in doubles).
  double lower = 0.0, upper = max_distance;
  int entering = -1;
  for (int i = 0; i < piece.vertex_count; ++i) {
    const double numerator = piece.normals[i].dot(piece.vertices[i] - origin);
    const double denominator = piece.normals[i].dot(direction);
    if (denominator == 0.0) {
      if (numerator < 0.0) return std::nullopt;
    } else if (denominator < 0.0 && numerator < lower * denominator) {
      lower = numerator / denominator;
      entering = i;
    } else if (denominator > 0.0 && numerator < upper * denominator) {
      upper = numerator / denominator;
    }
    if (upper < lower) return std::nullopt;
  }
  if (entering < 0) return std::nullopt;
  return lower;
}

double separation(const ConvexPiece& a, const ConvexPiece& b) {
  using Kind = ConvexPiece::Kind;
  if (a.kind == Kind::circle && b.kind == Kind::circle)
    return (a.center - b.center).norm() - a.radius - b.radius;
  if (a.kind == Kind::circle) return point_polygon_distance(a.center, b) - a.radius;
  if (b.kind == Kind::circle) return point_polygon_distance(b.center, a) - b.radius;
  return std::max(face_separation(a, b), face_separation(b, a));
}

PieceGrid::PieceGrid(const std::vector<ConvexPiece>& pieces, double cell) {
  if (pieces.empty()) return;
  Aabb all = pieces[0].bounds;
  for (const ConvexPiece& piece : pieces) {
    all.min = all.min.cwiseMin(piece.bounds.min);
    all.max = all.max.cwiseMax(piece.bounds.max);
    bounds_.push_back(piece.bounds);
  }
  const Vector2d extent = all.max - all.min;
  cell_ = std::max(cell, 1e-3);
  // Keep the grid to a few million cells, however far apart the obstacles are.
  constexpr double kMaxCells = 1 << 22;
  while ((std::floor(extent.x() / cell_) + 1) * (std::floor(extent.y() / cell_) + 1) > kMaxCells)
    cell_ *= 2.0;
  origin_ = all.min;
  cells_x_ = static_cast<int>(std::floor(extent.x() / cell_)) + 1;
  cells_y_ = static_cast<int>(std::floor(extent.y() / cell_)) + 1;
  cell_start_.assign(static_cast<std::size_t>(cells_x_) * cells_y_ + 1, 0);
  auto for_each_cell = [&](const Aabb& box, auto&& visit) {
    const int x0 = std::clamp(static_cast<int>(std::floor((box.min.x() - origin_.x()) / cell_)), 0,
                              cells_x_ - 1);
    const int x1 = std::clamp(static_cast<int>(std::floor((box.max.x() - origin_.x()) / cell_)), 0,
                              cells_x_ - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor((box.min.y() - origin_.y()) / cell_)), 0,
                              cells_y_ - 1);
    const int y1 = std::clamp(static_cast<int>(std::floor((box.max.y() - origin_.y()) / cell_)), 0,
                              cells_y_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) visit(static_cast<std::size_t>(y) * cells_x_ + x);
  };
  for (const Aabb& box : bounds_) for_each_cell(box, [&](std::size_t c) { ++cell_start_[c + 1]; });
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.resize(static_cast<std::size_t>(cell_start_.back()));
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < bounds_.size(); ++i)
    for_each_cell(bounds_[i],
                  [&](std::size_t c) { cell_items_[fill[c]++] = static_cast<std::int32_t>(i); });
}

void PieceGrid::query(const Aabb& box, std::vector<int>& out) const {
  if (cells_x_ == 0) return;
  const double fx0 = std::floor((box.min.x() - origin_.x()) / cell_);
  const double fx1 = std::floor((box.max.x() - origin_.x()) / cell_);
  const double fy0 = std::floor((box.min.y() - origin_.y()) / cell_);
  const double fy1 = std::floor((box.max.y() - origin_.y()) / cell_);
  if (fx1 < 0 || fy1 < 0 || fx0 >= cells_x_ || fy0 >= cells_y_) return;
  const int x0 = std::max(0, static_cast<int>(fx0)),
            x1 = std::min(cells_x_ - 1, static_cast<int>(fx1));
  const int y0 = std::max(0, static_cast<int>(fy0)),
            y1 = std::min(cells_y_ - 1, static_cast<int>(fy1));
  const std::size_t first = out.size();
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * cells_x_ + x;
      for (std::int32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
        if (bounds_[static_cast<std::size_t>(cell_items_[k])].overlaps(box))
          out.push_back(cell_items_[k]);
    }
  if (out.size() - first > 1) {
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
    out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
  }
}

}  // namespace swarmbox
