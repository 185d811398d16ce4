#include "sim/scenario/obstacle_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmbox {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t =
      length_squared > 0.0 ? std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// -1, 0 or +1: which side of line ab the point c is on, with a tolerance relative to the sizes.
int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double value = cross(b - a, c - a);
  const double scale = (b - a).norm() * (c - a).norm();
  if (std::abs(value) <= 1e-12 * scale) return 0;
  return value > 0.0 ? 1 : -1;
}

bool on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) &&
         p.y() >= std::min(a.y(), b.y()) && p.y() <= std::max(a.y(), b.y());
}

bool segments_intersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                        const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
  const int o1 = orientation(p1, p2, q1);
  const int o2 = orientation(p1, p2, q2);
  const int o3 = orientation(q1, q2, p1);
  const int o4 = orientation(q1, q2, p2);
  if (o1 != o2 && o3 != o4 && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return true;
  if (o1 == 0 && on_segment(p1, p2, q1)) return true;
  if (o2 == 0 && on_segment(p1, p2, q2)) return true;
  if (o3 == 0 && on_segment(q1, q2, p1)) return true;
  if (o4 == 0 && on_segment(q1, q2, p2)) return true;
  return false;
}

}  // namespace

double polygon_signed_area(std::span<const Eigen::Vector2d> vertices) {
  double twice_area = 0.0;
  for (std::size_t k = 0; k < vertices.size(); ++k)
    twice_area += cross(vertices[k], vertices[(k + 1) % vertices.size()]);
  return 0.5 * twice_area;
}

bool polygon_is_simple(std::span<const Eigen::Vector2d> vertices) {
  const std::size_t n = vertices.size();
  if (n < 3) return false;
  for (std::size_t a = 0; a < n; ++a) {
    const Eigen::Vector2d& a1 = vertices[a];
    const Eigen::Vector2d& a2 = vertices[(a + 1) % n];
    if (a1 == a2) return false;  // a repeated vertex: zero-length edge
    for (std::size_t b = a + 1; b < n; ++b) {
      const bool neighbours = b == a + 1 || (a == 0 && b == n - 1);
      const Eigen::Vector2d& b1 = vertices[b];
      const Eigen::Vector2d& b2 = vertices[(b + 1) % n];
      if (neighbours) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Eigen::Vector2d shared = b == a + 1 ? a2 : a1;
        const Eigen::Vector2d other_a = b == a + 1 ? a1 : a2;
        const Eigen::Vector2d other_b = b == a + 1 ? b2 : b1;
        if (orientation(shared, other_a, other_b) == 0 &&
            (other_a - shared).dot(other_b - shared) > 0.0)
          return false;
        continue;
      }
      if (segments_intersect(a1, a2, b1, b2)) return false;
    }
  }
  return true;
}

bool polygon_is_convex(std::span<const Eigen::Vector2d> vertices) {
  const std::size_t n = vertices.size();
  int turn = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int o = orientation(vertices[k], vertices[(k + 1) % n], vertices[(k + 2) % n]);
    if (o == 0) continue;
    if (turn != 0 && o != turn) return false;
    turn = o;
  }
  return true;
}

bool polygon_contains(std::span<const Eigen::Vector2d> vertices, const Eigen::Vector2d& point) {
  bool inside = false;
  const std::size_t n = vertices.size();
  for (std::size_t k = 0, previous = n - 1; k < n; previous = k++) {
    const Eigen::Vector2d& a = vertices[k];
    const Eigen::Vector2d& b = vertices[previous];
    if ((a.y() > point.y()) != (b.y() > point.y()) &&
        point.x() < (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double signed_distance(const Obstacle& obstacle, const Eigen::Vector2d& point) {
  switch (obstacle.shape) {
    case ObstacleShape::circle:
      return (point - obstacle.center).norm() - obstacle.radius;
    case ObstacleShape::box: {
      // Into the box frame, then the usual box distance.
      const double c = std::cos(obstacle.angle);
      const double s = std::sin(obstacle.angle);
      const Eigen::Vector2d d = point - obstacle.center;
      const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      const Eigen::Vector2d q = local.cwiseAbs() - 0.5 * obstacle.size;
      const double outside = q.cwiseMax(0.0).norm();
      const double inside = std::min(std::max(q.x(), q.y()), 0.0);
      return outside + inside;
    }
    case ObstacleShape::polygon: {
      const auto& v = obstacle.vertices;
      if (v.empty()) return std::numeric_limits<double>::infinity();
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < v.size(); ++k)
        nearest = std::min(nearest, distance_to_segment(point, v[k], v[(k + 1) % v.size()]));
      return polygon_contains(v, point) ? -nearest : nearest;
    }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace swarmbox
